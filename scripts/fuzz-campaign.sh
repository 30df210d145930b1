#!/usr/bin/env bash
# A long fuzz campaign (docs/reliability.md, "Campaigns"): every libFuzzer target of a built tree
# runs RUNS executions (default 10^6) from a random libFuzzer seed under its ASan + UBSan build,
# JOBS targets at a time, each starting from the corpus its CTest smoke left in
# BUILD_DIR/tests/fuzz/corpus/<target> (the seeds plus what the smoke found; run
# `ctest --preset ci-asan -L fuzz` or `ctest --preset fuzz` first). SECONDS > 0 caps each
# target's time (the line then says how many executions it reached). Prints one line per target
# and exits non-zero if any target had a finding (its input is kept as corpus/../<target>-crash-*).
#   scripts/fuzz-campaign.sh [BUILD_DIR] [RUNS] [SECONDS] [JOBS] [TARGET...]
#   scripts/fuzz-campaign.sh build/ci-asan 1000000 0 2            # all targets to 10^6
#   scripts/fuzz-campaign.sh build/ci-asan 1000000 1800 1 pipeline # one target, at most 30 min
# FUZZ_TIMEOUT (seconds, default 10) is libFuzzer's per-input limit. It counts wall time, so a
# campaign run at nice 19 beside other work needs more (60): a large *NSET GENERATE takes 2.3 s
# under ASan and was reported as a 14 s "timeout" while two benchmarks held both cores.
# ASAN_OPTIONS=...:malloc_context_size=4:quarantine_size_mb=32 made fuzz_pipeline 3x faster.
# FUZZ_FLAGS adds libFuzzer flags, e.g. -fork=2: one campaign in two worker processes, RUNS
# counted over both (libFuzzer's fork mode).
set -euo pipefail
build=${1:-build/ci-asan} runs=${2:-1000000} seconds=${3:-0} jobs=${4:-2}
shift $(($# < 4 ? $# : 4))
dir="$build/tests/fuzz"
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  for exe in "$dir"/fuzz_*; do
    [[ -x $exe && -f $exe ]] && targets+=("${exe##*/fuzz_}")
  done
fi
[[ ${#targets[@]} -gt 0 ]] || { echo "fuzz-campaign.sh: no fuzz_* executables in $dir (build with WVBI_FUZZ=ON)" >&2; exit 2; }

one() {
  local t=$1 exe="$dir/fuzz_$1" corpus="$dir/corpus/$1" log="$dir/campaign_$1.log"
  [[ -d $corpus ]] || { echo "fuzz_$t: no corpus at $corpus (run its CTest smoke first)"; return 1; }
  local limit=(-runs="$runs")
  [[ $seconds -gt 0 ]] && limit+=(-max_total_time="$seconds")
  local start rc=0
  start=$(date +%s.%N)
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    "$exe" "${limit[@]}" ${FUZZ_FLAGS:-} -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -malloc_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$dir/fuzz_$t-" "$corpus" >"$log" 2>&1 || rc=$?
  local elapsed execs cov
  elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.0f", b - a}')
  execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$log")
  # -fork=N (FUZZ_FLAGS) prints no final stats: its last "#N:" progress line has the total.
  [[ -n $execs ]] || execs=$(grep -aoE '^#[0-9]+:' "$log" | tail -1 | tr -d '#:')
  cov=$(grep -ao 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  echo "fuzz_$t: ${execs:-?} executions in ${elapsed} s, coverage ${cov:-?} edges, corpus $(ls "$corpus" | wc -l) inputs, exit $rc"
  if [[ $rc -ne 0 ]]; then
    echo "fuzz_$t: FINDING (log: $log)"
    grep -aE 'ERROR: |SUMMARY|runtime error|Test unit written' "$log" | head -10
    return 1
  fi
}
export -f one
export dir runs seconds FUZZ_TIMEOUT FUZZ_FLAGS
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'one "$@"' _ {}
