#!/usr/bin/env bash
# One command for a fresh machine: system packages, .venv, the package installed into it, the main job.
# Idempotent: re-running skips what is already there (pip reinstalls the package from the tree).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_system_packages
ensure_venv
echo "== installing hexapod into $VENV"
python -m pip install -q --no-build-isolation "$ROOT"
echo "== main job"
cd "$ROOT"
hexapod reproduce --quick --out "$ROOT/reports/quick"
echo "== report: $ROOT/reports/quick/report.html (Markdown: report.md); full study: hexapod reproduce"
