#!/usr/bin/env bash
# One fuzz smoke run (the CTest tests fuzz_<target> of the presets `fuzz` and `ci-asan`):
#   scripts/fuzz-run.sh FUZZ_EXE BUDGET CORPUS_DIR SEED_FILE...
# BUDGET is `Ns` (fuzz for N seconds from a random libFuzzer seed: a campaign explores anew
# each time) or `N` runs (exactly N executions from the fixed libFuzzer seed 20261215: the same
# inputs on every machine and every run, so that the CI's smoke is reproducible and fails only
# when a change makes one of those inputs fail, never because a faster machine explored further).
# Starts from a fresh copy of the seeds in CORPUS_DIR, fuzzes under ASan + UBSan,
# prints the executions and the coverage reached, and fails on any finding (crash, sanitizer
# report, leak, timeout > 10 s per input, > 2 GB RSS); libFuzzer keeps the input that caused it
# as CORPUS_DIR/../<target>-crash-* (copy it to tests/data/fuzz/<target>/ once fixed).
# For a long campaign, give BUDGET e.g. 3600s or run the executable by hand (docs/reliability.md).
set -euo pipefail
exe=$1 budget=$2 corpus=$3
shift 3
case $budget in
  *s) limit=(-max_total_time="${budget%s}") what="${budget%s} s" ;;
  *[!0-9]* | '') echo "fuzz-run.sh: BUDGET must be Ns (seconds) or N (runs), not '$budget'" >&2; exit 2 ;;
  *) limit=(-runs="$budget" -seed=20261215) what="$budget runs" ;;
esac
name=$(basename "$exe")
rm -rf "$corpus"
mkdir -p "$corpus"
for f in "$@"; do
  # Flattened names: seeds from different folders may share a file name.
  cp "$f" "$corpus/$(echo "${f#/}" | tr '/' '_')"
done
artifacts="$(dirname "$corpus")/${name}-"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
log="$(dirname "$corpus")/${name}.log"
set +e
start=$(date +%s.%N)
"$exe" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts" "$corpus" >"$log" 2>&1
rc=$?
set -e
elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')
execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$log")
cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
echo "$name: ${execs:-?} executions ($what) in ${elapsed} s, coverage ${cov:-?} edges, corpus $(ls "$corpus" | wc -l) inputs, exit $rc"
if [[ $rc -ne 0 ]]; then
  echo "$name: FINDING (log: $log)"
  # -a: an input echoed into the log may hold any bytes.
  grep -aE 'FINDING|ERROR: |SUMMARY|runtime error|Test unit written' "$log" | head -20
  grep -aE -A30 '^==[0-9]+== ?ERROR' "$log" | head -45 || true
  exit 1
fi
