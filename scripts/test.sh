#!/usr/bin/env bash
# The whole test suite: C++ (ctest: doctest units, allocation counting, consumer package, examples)
# and Python (pytest against the in-tree module). Idempotent; CI runs exactly this.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_system_packages
ensure_build_tools
# The fuzz build needs only clang and CMake: it starts now, next to pip (scripts/fuzz.sh, run by the
# sanitizer step below, waits for it and finds it done).
if [ "${HEXAPOD_SKIP_SANITIZE:-0}" != 1 ] && [ "${HEXAPOD_FUZZ_SCALE:-1}" != 0 ]; then
  echo "== fuzz build in the background ($FUZZ_BUILD, log $FUZZ_BUILD.log)"
  setsid bash -c "source '$ROOT/scripts/common.sh'; build_fuzz_targets" &
  fuzz_build_pid=$!
  trap '[ -n "${fuzz_build_pid:-}" ] && kill -- -"$fuzz_build_pid" 2>/dev/null; true' EXIT
fi
ensure_venv
build_tree
# Reliability: C++ and Python tests under ASan + UBSan, and short seeded fuzz runs (docs/reliability.md).
# HEXAPOD_SKIP_SANITIZE=1 skips it for a quick local run. It starts now, next to the dev tests
# (pytest is one process: a core would idle), in its own session so that a failed dev test stops
# all of it; its output is shown once the dev tests are done.
if [ "${HEXAPOD_SKIP_SANITIZE:-0}" != 1 ]; then
  sanitize_log="$BUILD/sanitize.log"
  echo "== sanitizers and fuzzing in the background (log $sanitize_log)"
  setsid bash "$ROOT/scripts/sanitize.sh" >"$sanitize_log" 2>&1 &
  sanitize_pid=$!
  # (|| true: the trap runs under set -e, and a step that already ended cannot be killed)
  trap 'for pid in ${sanitize_pid:-} ${fuzz_build_pid:-}; do kill -- -"$pid" 2>/dev/null || true; done' EXIT
  trap 'exit 143' TERM INT  # run the EXIT trap when stopped too
fi
echo "== ctest"
(cd "$BUILD" && ctest --output-on-failure -j "$(nproc)" -LE perf)  # perf: benchmarks, ctest -L perf
echo "== pytest"
cd "$ROOT"
PYTHONPATH="$ROOT/python" python -m pytest -q tests/python
if [ -n "${sanitize_pid:-}" ]; then
  echo "== sanitizers and fuzzing"
  tail -n +1 -f --pid="$sanitize_pid" "$sanitize_log"  # what it printed so far, then live
  sanitize_rc=0
  wait "$sanitize_pid" || sanitize_rc=$?
  sanitize_pid=""
  [ "$sanitize_rc" = 0 ] || { echo "sanitizer + fuzz step FAILED (log: $sanitize_log)"; exit 1; }
fi
