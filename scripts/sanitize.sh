#!/usr/bin/env bash
# Reliability step of CI (called at the end of scripts/test.sh; also runnable on its own):
#  1. the C++ tests (and the Python tests, against a sanitizer-built _core) under
#     AddressSanitizer + UndefinedBehaviorSanitizer (g++, build/asan), any report aborts;
#  2. a short seeded run of every libFuzzer target (clang, build/fuzz) from its committed corpus.
# Knobs: HEXAPOD_FUZZ_SECONDS (per target, default 5; 0 skips fuzzing), HEXAPOD_SANITIZE_PYTHON=0
# skips the Python part, HEXAPOD_JOBS sets the build parallelism. See docs/reliability.md.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_system_packages
ensure_venv
ASAN_BUILD="${HEXAPOD_ASAN_BUILD_DIR:-$ROOT/build/asan}"
FUZZ_BUILD="${HEXAPOD_FUZZ_BUILD_DIR:-$ROOT/build/fuzz}"
FUZZ_SECONDS="${HEXAPOD_FUZZ_SECONDS:-5}"
JOBS="${HEXAPOD_JOBS:-$(nproc)}"
export ASAN_OPTIONS="abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
start=$(date +%s)

echo "== sanitizer build (ASan + UBSan, $ASAN_BUILD)"
# The Python module is staged with a copy of the package, so the dev module in python/hexapod stays.
STAGE="$ASAN_BUILD/python"
# -O1 -g1: line tables for the reports, and a quarter of the compile time of -O2 -g. No benches,
# no NLopt comparators (not real-time, a system library we do not instrument).
cmake -S "$ROOT" -B "$ASAN_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DHEXAPOD_SANITIZE=ON -DHEXAPOD_BUILD_BENCH=OFF -DHEXAPOD_BUILD_NLOPT=OFF -DHEXAPOD_BUILD_PYTHON=ON \
  -DPython_EXECUTABLE="$VENV/bin/python" -DHEXAPOD_PYTHON_OUTPUT_DIR="$STAGE/hexapod" >/dev/null
cmake --build "$ASAN_BUILD" -j "$JOBS"
if [ "$FUZZ_SECONDS" != 0 ]; then
  # The fuzz build runs next to the sanitized tests: they leave a core idle most of the time.
  echo "== fuzz build in the background (clang + libFuzzer, $FUZZ_BUILD, log $FUZZ_BUILD.log)"
  mkdir -p "$FUZZ_BUILD"
  (cmake -S "$ROOT" -B "$FUZZ_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
     -DCMAKE_CXX_COMPILER=clang++ \
     -DHEXAPOD_BUILD_FUZZ=ON -DHEXAPOD_BUILD_TESTS=OFF -DHEXAPOD_BUILD_BENCH=OFF -DHEXAPOD_BUILD_PYTHON=OFF \
     -DHEXAPOD_BUILD_NLOPT=OFF -DHEXAPOD_BUILD_EXAMPLES=OFF && cmake --build "$FUZZ_BUILD" -j "$JOBS") \
    >"$FUZZ_BUILD.log" 2>&1 &
  fuzz_build_pid=$!
  trap 'kill "$fuzz_build_pid" 2>/dev/null || true' EXIT  # a failed test step stops it too
fi
echo "== ctest under ASan + UBSan"
(cd "$ASAN_BUILD" && ctest --output-on-failure -j "$JOBS")

if [ "${HEXAPOD_SANITIZE_PYTHON:-1}" != 0 ]; then
  echo "== pytest against the sanitizer-built module"
  mkdir -p "$STAGE/hexapod"
  # Refresh the pure-Python files next to the staged _core (never the dev .so).
  (cd "$ROOT/python/hexapod" && find . -name '*.py' -print0 | xargs -0 cp --parents -t "$STAGE/hexapod")
  # The interpreter is not instrumented: preload the runtimes; CPython's own allocations look like
  # leaks to LeakSanitizer, so leak checking is off here (the C++ tests above keep it on).
  preload="$(g++ -print-file-name=libasan.so):$(g++ -print-file-name=libubsan.so)"
  (cd "$ROOT" && LD_PRELOAD="$preload" ASAN_OPTIONS="abort_on_error=1:detect_leaks=0" \
     HEXAPOD_HYPOTHESIS_PROFILE=ci PYTHONPATH="$STAGE" python -m pytest -q -p no:cacheprovider tests/python)
fi

if [ "$FUZZ_SECONDS" != 0 ]; then
  echo "== waiting for the fuzz build"
  if ! wait "$fuzz_build_pid"; then
    tail -40 "$FUZZ_BUILD.log"
    echo "fuzz build FAILED (log: $FUZZ_BUILD.log)"
    exit 1
  fi
  trap - EXIT
  echo "== short fuzz runs (${FUZZ_SECONDS}s per target, seed 1)"
  for target in "$FUZZ_BUILD"/fuzz/fuzz_*; do
    name="$(basename "$target")"
    name="${name#fuzz_}"
    work="$FUZZ_BUILD/corpus/$name"  # new inputs go here; the committed seeds are only read
    mkdir -p "$work"
    log="$FUZZ_BUILD/$name.log"
    if ! "$target" -seed=1 -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
         -artifact_prefix="$FUZZ_BUILD/crash-$name-" "$work" "$ROOT/fuzz/corpus/$name" >"$log" 2>&1; then
      tail -40 "$log"
      echo "fuzz target $name FAILED (reproduce: $target $FUZZ_BUILD/crash-$name-*)"
      exit 1
    fi
    echo "fuzz_$name: $(grep -o 'number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*') inputs, no failure"
  done
fi
# --- begin: Python fuzz target (atheris) for the geometry-file loader (docs/reliability.md) ---
# Runs against the dev module in python/hexapod (scripts/test.sh builds it first); skipped with a
# message when atheris (requirements-dev.txt, Linux x86_64 wheels) or the module is missing.
if [ "$FUZZ_SECONDS" != 0 ]; then
  if ! python -c "import atheris" >/dev/null 2>&1; then
    echo "fuzz_geometry_file skipped: atheris is not importable (pip install atheris)"
  elif ! ls "$ROOT"/python/hexapod/_core*.so >/dev/null 2>&1; then
    echo "fuzz_geometry_file skipped: no dev module in python/hexapod (run scripts/test.sh or the dev build first)"
  else
    work="$FUZZ_BUILD/corpus/geometry_file"
    mkdir -p "$work"
    log="$FUZZ_BUILD/geometry_file.log"
    if ! (cd "$ROOT" && PYTHONPATH="$ROOT/python" python fuzz/python/fuzz_geometry_file.py -seed=1 \
          -max_total_time="$FUZZ_SECONDS" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
          -artifact_prefix="$FUZZ_BUILD/crash-geometry_file-" "$work" "$ROOT/fuzz/corpus/geometry_file") >"$log" 2>&1; then
      tail -40 "$log"
      echo "fuzz target geometry_file FAILED (reproduce: PYTHONPATH=python python fuzz/python/fuzz_geometry_file.py $FUZZ_BUILD/crash-geometry_file-*)"
      exit 1
    fi
    echo "fuzz_geometry_file (atheris): $(grep -o 'number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*') inputs, no failure"
  fi
fi
# --- end: Python fuzz target ---
echo "== sanitizer + fuzz step took $(( $(date +%s) - start )) s"
