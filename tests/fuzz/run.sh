#!/usr/bin/env bash
# Runs the fuzz targets (issue 18) on their committed corpora, JOBS at a time:
#   tests/fuzz/run.sh [--build DIR] [--seconds S | --runs N] [--jobs J] [TARGET...]
# defaults: build-fuzz, 30 s per target, 2 jobs, every target; --seconds and --runs together stop at whichever comes
# first. New inputs go to DIR/fuzz-corpus/TARGET (not
# committed); an input that fails is kept as DIR/fuzz-findings/TARGET-*. Prints one line per target and exits
# non-zero when any target found something. Configure the build with
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DHYDROBEM_FUZZ=ON -DHYDROBEM_BUILD_TESTS=OFF -DHYDROBEM_BUILD_BENCH=OFF
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build-fuzz seconds=30 runs= jobs=2 targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --seconds) seconds=$2; seconds_given=1; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    -*) echo "usage: tests/fuzz/run.sh [--build DIR] [--seconds S | --runs N] [--jobs J] [TARGET...]" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
limit=()
[ -n "$runs" ] && limit+=(-runs="$runs")
[ -z "$runs" ] || [ -n "${seconds_given:-}" ] && limit+=(-max_total_time="$seconds")
[ ${#targets[@]} -eq 0 ] && targets=($(ls tests/fuzz/corpus))
mkdir -p "$build/fuzz-corpus" "$build/fuzz-findings" "$build/fuzz-logs"

run_one() {
  local t=$1 bin="$build/bin/fuzz_$1" log="$build/fuzz-logs/$1.log"
  mkdir -p "$build/fuzz-corpus/$t"
  local start=$SECONDS status=ok
  # -timeout: a hang is an input taking 10 s; -rss_limit_mb: a reader's memory is bounded.
  "$bin" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$build/fuzz-findings/$t-" "$build/fuzz-corpus/$t" "tests/fuzz/corpus/$t" >"$log" 2>&1 || status=FOUND
  local runs rate
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  printf '%-20s %-5s %10s executions %7s/s %5d s  %s\n' "$t" "$status" "${runs:-?}" "${rate:-?}" $((SECONDS - start)) "$log"
  [ "$status" = ok ]
}
export -f run_one
export build
export limit_args="${limit[*]}"
failed=0
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'limit=($limit_args); run_one "$@"' _ {} || failed=1
exit $failed
