#!/usr/bin/env bash
# Short seeded fuzz runs (the second half of scripts/sanitize.sh; also runnable on its own):
# builds the libFuzzer targets (clang + ASan + UBSan, build/fuzz), then runs every target with
# -seed=1 over its committed corpus plus a fixed number of new inputs (fuzz/budget, times
# HEXAPOD_FUZZ_SCALE, default 1; 0 skips), and the atheris targets the same way, against the
# sanitizer-built module if staged, else the dev module. See docs/reliability.md. HEXAPOD_JOBS targets at a time (default: the
# core count), and none while the file HEXAPOD_FUZZ_AFTER exists (sanitize.sh keeps it while its
# sanitizer build and tests run: the fuzz build goes next to them, the runs after).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
ensure_system_packages
ensure_venv
FUZZ_SCALE="${HEXAPOD_FUZZ_SCALE:-1}"
# A safety cap only (a run that reaches it is no longer deterministic, and says so): the budgets
# take about 5 s each.
FUZZ_CAP_SECONDS=120
JOBS="${HEXAPOD_JOBS:-$(nproc)}"
export ASAN_OPTIONS="abort_on_error=1:halt_on_error=1:detect_leaks=1:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"

echo "== fuzz build (clang + libFuzzer, $FUZZ_BUILD, log $FUZZ_BUILD.log)"
if ! build_fuzz_targets "$JOBS"; then
  tail -40 "$FUZZ_BUILD.log"
  echo "fuzz build FAILED (log: $FUZZ_BUILD.log)"
  exit 1
fi

# One target: its own log and result file; new inputs go to build/fuzz/corpus/<name>, the committed
# seeds in fuzz/corpus/<name> are only read. Arguments: name, then the command to run.
fuzz_one() {
  local name="$1"
  shift
  local work="$FUZZ_BUILD/corpus/$name" log="$FUZZ_BUILD/$name.log"
  # A fresh work corpus each run: the inputs depend only on the commit (and the CPU's lane ISA),
  # so a local run repeats CI's.
  rm -rf "$work"
  mkdir -p "$work"
  local mutations seeds runs
  mutations="$(awk -v t="$name" '$1 == t { print $2 }' "$ROOT/fuzz/budget")"
  mutations="$(awk -v m="${mutations:-1000}" -v f="$FUZZ_SCALE" 'BEGIN { printf "%d", m * f }')"
  seeds="$(find "$work" "$ROOT/fuzz/corpus/$name" -type f 2>/dev/null | wc -l)"
  runs=$((seeds + mutations))
  if ! (cd "$ROOT" && "$@" -seed=1 -runs="$runs" -reload=0 -max_total_time="$FUZZ_CAP_SECONDS" -timeout=10 -rss_limit_mb=2048 \
          -print_final_stats=1 -artifact_prefix="$FUZZ_BUILD/crash-$name-" "$work" "$ROOT/fuzz/corpus/$name") \
       >"$log" 2>&1; then
    tail -40 "$log"
    echo "fuzz target $name FAILED (log: $log; reproduce: $* $FUZZ_BUILD/crash-$name-*)"
    return 1
  fi
  local executed
  executed="$(grep -o 'number_of_executed_units: [0-9]*' "$log" | grep -o '[0-9]*')"
  echo "fuzz_$name: $executed inputs ($seeds seeds + $mutations new), no failure"
  # libFuzzer counts the seed replay; fewer than asked means the wall-time cap stopped it.
  [ "${executed:-0}" -ge "$runs" ] || echo "  note: stopped by the ${FUZZ_CAP_SECONDS} s cap before $runs inputs (this run is not deterministic)"
}

declare -A running=()  # pid -> target name
failed=0
# Wait for any one target; print its whole report at once (the runs overlap, their reports do not).
reap() {
  local pid rc=0
  wait -n -p pid || rc=$?
  cat "$FUZZ_BUILD/${running[$pid]}.result"
  [ "$rc" = 0 ] || failed=1
  unset "running[$pid]"
}
launch() {  # name, command...
  while [ "${#running[@]}" -ge "$JOBS" ]; do reap; done
  [ "$failed" = 0 ] || return 0  # after a failure, start nothing new
  fuzz_one "$@" >"$FUZZ_BUILD/$1.result" 2>&1 &
  running[$!]="$1"
}

if [ -n "${HEXAPOD_FUZZ_AFTER:-}" ]; then
  echo "== fuzz build done; the runs wait for the sanitized tests"
  while [ -e "$HEXAPOD_FUZZ_AFTER" ]; do sleep 1; done
fi
echo "== short fuzz runs (seed 1, the seeds + fuzz/budget x $FUZZ_SCALE new inputs per target, up to $JOBS at a time)"
for target in "$FUZZ_BUILD"/fuzz/fuzz_*; do
  name="$(basename "$target")"
  launch "${name#fuzz_}" "$target"
done
# Python fuzz targets (atheris, fuzz/python/; docs/reliability.md): the geometry-file loader and the
# design families, their fuzz/budget counts like the C++ targets. Against the
# sanitizer-built module when sanitize.sh staged one (HEXAPOD_ATHERIS_STAGE, build/asan/python: it
# exists once the sanitizer build is done, before the runs may start), with g++'s libasan/libubsan
# preloaded as for the sanitized pytest and atheris' own libFuzzer preloaded before them: the
# runtimes define the coverage callbacks as empty weak functions, and a preloaded library that comes
# first wins, so that atheris' Python coverage reaches libFuzzer (the targets take atheris' built-in
# libFuzzer explicitly, the one preloaded); else (fuzz.sh on its own) against the dev module in
# python/hexapod. Skipped with a message when atheris (requirements-dev.txt) or the module is missing.
atheris_env=(env PYTHONPATH="$ROOT/python")
atheris_module="the dev module"
stage="${HEXAPOD_ATHERIS_STAGE:-}"
if ! python -c "import atheris" >/dev/null 2>&1; then
  atheris_env=()
  echo "atheris targets skipped: atheris is not importable (pip install atheris)"
elif [ -n "$stage" ] && ls "$stage"/hexapod/_core*.so >/dev/null 2>&1 &&
     atheris_core="$(python -c "import importlib.util as u; print(u.find_spec('atheris.core_with_libfuzzer').origin)")" &&
     [ -f "$atheris_core" ]; then
  atheris_env=(env PYTHONPATH="$stage" HEXAPOD_SANITIZED=1
               LD_PRELOAD="$atheris_core:$(g++ -print-file-name=libasan.so):$(g++ -print-file-name=libubsan.so)"
               ASAN_OPTIONS="abort_on_error=1:detect_leaks=0:verify_asan_link_order=0")
  atheris_module="the sanitizer-built module in $stage"
elif ! ls "$ROOT"/python/hexapod/_core*.so >/dev/null 2>&1; then
  [ -z "$stage" ] || echo "no sanitizer-built module in $stage"
  atheris_env=()
  echo "atheris targets skipped: no dev module in python/hexapod (run scripts/test.sh or the dev build first)"
fi
if [ "${#atheris_env[@]}" -gt 0 ]; then
  [ -z "$stage" ] || [ "$atheris_module" != "the dev module" ] ||
    echo "no sanitizer-built module in $stage (or no atheris.core_with_libfuzzer to preload)"
  echo "atheris targets against $atheris_module"
  launch geometry_file "${atheris_env[@]}" python fuzz/python/fuzz_geometry_file.py -detect_leaks=0
  launch design_family "${atheris_env[@]}" python fuzz/python/fuzz_design_family.py -detect_leaks=0
fi
while [ "${#running[@]}" -gt 0 ]; do reap; done
[ "$failed" = 0 ]
