#!/usr/bin/env bash
# The whole test suite: C++ (ctest: doctest units, allocation counting, consumer package, examples)
# and Python (pytest against the in-tree module). Idempotent; CI runs exactly this.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_system_packages
ensure_venv
build_tree
echo "== ctest"
(cd "$BUILD" && ctest --output-on-failure -j "$(nproc)")
echo "== pytest"
cd "$ROOT"
PYTHONPATH="$ROOT/python" python -m pytest -q tests/python
# Reliability: C++ and Python tests under ASan + UBSan, then short seeded fuzz runs (docs/reliability.md).
# HEXAPOD_SKIP_SANITIZE=1 skips it for a quick local run.
if [ "${HEXAPOD_SKIP_SANITIZE:-0}" != 1 ]; then
  echo "== sanitizers and fuzzing"
  bash "$ROOT/scripts/sanitize.sh"
fi
