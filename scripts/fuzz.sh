#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/, docs/fuzzing.md) with clang under ASan + UBSan and runs
# each for SECONDS (default 30), starting from its seed corpus; prints executions per harness.
# A finding (crash, hang over 10 s, leak, sanitizer report, an exception other than voxplan::Error)
# stops that harness and is kept in BUILD/fuzz/findings/<harness>/; once fixed, copy the input to
# fuzz/regressions/<harness>/ so ctest replays it in the normal build. Exit 3 if any harness found
# something.
#   bash scripts/fuzz.sh [SECONDS] [HARNESS...]      (FUZZ_BUILD_DIR, default build-fuzz)
#   bash scripts/fuzz.sh --runs N [HARNESS...]       N executions each from the seeds alone, with
#                                                    a fixed seed: the same run every time (.ci/run)
# FUZZ_SANITIZERS (default address,undefined) is the -fsanitize= list; "undefined" alone runs the
# mesh harnesses several times faster for long campaigns (give it its own FUZZ_BUILD_DIR).
# FUZZ_OPTIONS: more libFuzzer options for every harness run (e.g. -max_len=2048).
set -euo pipefail
cd "$(dirname "$0")/.."
runs=""
if [ "${1:-}" = "--runs" ]; then
  runs=$2
  shift 2
  seconds=0
else
  seconds=${1:-30}
  shift || true
fi
build=${FUZZ_BUILD_DIR:-build-fuzz}
sanitizers=${FUZZ_SANITIZERS:-address,undefined}
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVOXPLAN_SANITIZERS="$sanitizers" \
  -DVOXPLAN_BUILD_FUZZERS=ON -DVOXPLAN_BUILD_TESTS=OFF -DVOXPLAN_BUILD_EXAMPLES=OFF \
  -DVOXPLAN_BUILD_BENCHMARKS=OFF -DVOXPLAN_BUILD_C_API=OFF -DVOXPLAN_BUILD_PYTHON=OFF >/dev/null
cmake --build "$build" --target fuzzers
if [ $# -gt 0 ]; then
  harnesses=("$@")
else
  harnesses=()
  for d in fuzz/corpus/*/; do harnesses+=("$(basename "$d")"); done
fi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
summary=()
for h in "${harnesses[@]}"; do
  work="$build/fuzz/work/$h" findings="$build/fuzz/findings/$h"
  options=(-timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings/")
  if [ -n "$runs" ]; then
    # Reproducible: the seeds only (a fresh working corpus), a fixed seed, a count of executions.
    rm -rf "$work"
    options+=(-runs="$runs" -seed=1)
  else
    options+=(-max_total_time="$seconds")
  fi
  # shellcheck disable=SC2206 # FUZZ_OPTIONS is a list of words
  options+=(${FUZZ_OPTIONS:-})
  mkdir -p "$work" "$findings"
  case $h in *json) options+=(-dict=fuzz/json.dict) ;; esac
  log="$build/fuzz/$h.log"
  if "$build/fuzz/fuzz_$h" "${options[@]}" "$work" "fuzz/corpus/$h" >"$log" 2>&1; then
    verdict="no finding"
  else
    verdict="FINDING: $(ls -t "$findings" | head -1) (log: $log)"
    status=3
  fi
  executed=$(sed -n "s/^stat::number_of_executed_units: *//p" "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  summary+=("$(printf '%-18s %12s executions %8s/s  %s' "$h" "${executed:-?}" "${rate:-?}" "$verdict")")
  echo "${summary[-1]}"
done
if [ -n "$runs" ]; then echo "== fuzzing, $runs executions per harness (seed 1) =="; else echo "== fuzzing, ${seconds} s per harness =="; fi
printf '%s\n' "${summary[@]}"
exit $status
