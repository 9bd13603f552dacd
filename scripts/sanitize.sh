#!/usr/bin/env bash
# Reliability step of CI (called at the end of scripts/test.sh; also runnable on its own):
#  1. the C++ tests (and the Python tests, against a sanitizer-built _core) under
#     AddressSanitizer + UndefinedBehaviorSanitizer (g++, build/asan), any report aborts;
#  2. scripts/fuzz.sh in the background: a short seeded run of every libFuzzer target (clang,
#     build/fuzz) from its committed corpus, and the atheris target.
# Knobs: HEXAPOD_FUZZ_SCALE (multiplies the fuzz budgets of fuzz/budget, default 1; 0 skips fuzzing), HEXAPOD_SANITIZE_PYTHON=0
# skips the Python part, HEXAPOD_JOBS sets the build (and fuzz) parallelism. See docs/reliability.md.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_system_packages
ensure_venv
ASAN_BUILD="${HEXAPOD_ASAN_BUILD_DIR:-$ROOT/build/asan}"
FUZZ_SCALE="${HEXAPOD_FUZZ_SCALE:-1}"
JOBS="${HEXAPOD_JOBS:-$(nproc)}"
export ASAN_OPTIONS="abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
start=$(date +%s)

if [ "$FUZZ_SCALE" != 0 ]; then
  # The fuzz build does not need the sanitizer build: it runs next to it (and to the dev tests and
  # the sanitized tests), so that no core idles while single-process steps run. The fuzz runs wait
  # until the sanitized tests are done: libFuzzer's budget is wall time, a target needs a whole core
  # (scripts/fuzz.sh). Own session, so that a failed test step stops all of it (cmake, ninja, targets).
  mkdir -p "$ASAN_BUILD"
  share="$ASAN_BUILD/.tests-running"
  touch "$share"
  fuzz_log="$ASAN_BUILD/fuzz-step.log"
  echo "== fuzz step in the background (scripts/fuzz.sh, log $fuzz_log)"
  # Its atheris targets use the sanitizer-built module staged below (ready before the runs start).
  [ "${HEXAPOD_SANITIZE_PYTHON:-1}" = 0 ] || export HEXAPOD_ATHERIS_STAGE="$ASAN_BUILD/python"
  HEXAPOD_FUZZ_AFTER="$share" HEXAPOD_FUZZ_BUILD_DIR="$FUZZ_BUILD" HEXAPOD_JOBS="$JOBS" \
    setsid bash "$ROOT/scripts/fuzz.sh" >"$fuzz_log" 2>&1 &
  fuzz_pid=$!
fi
# Waits for the background step whose pid is in the variable named $1 (cleared, so that the EXIT
# trap leaves it alone), shows its log $2, and fails naming it ($3) if it failed.
await_step() {
  local -n step_pid="$1"
  local rc=0
  wait "$step_pid" || rc=$?
  step_pid=""
  cat "$2"
  [ "$rc" = 0 ] || { echo "$3 FAILED (log: $2)"; exit 1; }
}
# A failed step stops what runs in the background.
trap '[ -n "${fuzz_pid:-}" ] && kill -- -"$fuzz_pid" 2>/dev/null; [ -n "${pytest_pid:-}" ] && kill -- -"$pytest_pid" 2>/dev/null; true' EXIT
trap 'exit 143' TERM INT  # run the EXIT trap when stopped too
echo "== sanitizer build (ASan + UBSan, $ASAN_BUILD)"
# The Python module is staged with a copy of the package, so the dev module in python/hexapod stays.
STAGE="$ASAN_BUILD/python"
# -O1 -g1: line tables for the reports, and a quarter of the compile time of -O2 -g. No benches,
# no NLopt comparators (not real-time, a system library we do not instrument), no examples (the dev
# ctest runs the C++ ones, the sanitized pytest the Python ones).
cmake -S "$ROOT" -B "$ASAN_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DHEXAPOD_SANITIZE=ON -DHEXAPOD_BUILD_BENCH=OFF -DHEXAPOD_BUILD_NLOPT=OFF -DHEXAPOD_BUILD_EXAMPLES=OFF -DHEXAPOD_BUILD_PYTHON=ON \
  -DPython_EXECUTABLE="$VENV/bin/python" -DHEXAPOD_PYTHON_OUTPUT_DIR="$STAGE/hexapod" >/dev/null
cmake --build "$ASAN_BUILD" -j "$JOBS"
# The sanitized pytest (one process) runs next to ctest: its output waits in a log, shown after.
if [ "${HEXAPOD_SANITIZE_PYTHON:-1}" != 0 ]; then
  mkdir -p "$STAGE/hexapod"
  # Refresh the pure-Python files and the stubs next to the staged _core (never the dev .so).
  (cd "$ROOT/python/hexapod" && find . \( -name '*.py' -o -name '*.pyi' -o -name py.typed \) -print0 |
     xargs -0 cp --parents -t "$STAGE/hexapod")
  # The interpreter is not instrumented: preload the runtimes; CPython's own allocations look like
  # leaks to LeakSanitizer, so leak checking is off here (the C++ tests above keep it on).
  # HEXAPOD_SANITIZED=1: the few heaviest tests use smaller batches (tests/python/conftest.py).
  preload="$(g++ -print-file-name=libasan.so):$(g++ -print-file-name=libubsan.so)"
  pytest_log="$ASAN_BUILD/pytest.log"
  echo "== pytest against the sanitizer-built module, in the background (log $pytest_log)"
  cd "$ROOT"
  LD_PRELOAD="$preload" ASAN_OPTIONS="abort_on_error=1:detect_leaks=0" HEXAPOD_SANITIZED=1 \
    HEXAPOD_HYPOTHESIS_PROFILE=ci PYTHONPATH="$STAGE" \
    setsid python -m pytest -q -p no:cacheprovider tests/python >"$pytest_log" 2>&1 &
  pytest_pid=$!
fi
echo "== ctest under ASan + UBSan"
(cd "$ASAN_BUILD" && ctest --output-on-failure -j "$JOBS" -LE perf)
if [ -n "${pytest_pid:-}" ]; then
  echo "== pytest against the sanitizer-built module"
  await_step pytest_pid "$pytest_log" "sanitized pytest"
fi

if [ "$FUZZ_SCALE" != 0 ]; then
  rm -f "$share"  # the fuzz runs may start
  echo "== waiting for the fuzz step"
  await_step fuzz_pid "$fuzz_log" "fuzz step"
fi
echo "== sanitizer + fuzz step took $(( $(date +%s) - start )) s"
