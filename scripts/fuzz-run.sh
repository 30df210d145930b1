#!/usr/bin/env bash
# One fuzz smoke run (the CTest tests fuzz_<target> of the `fuzz` preset):
#   scripts/fuzz-run.sh FUZZ_EXE SECONDS CORPUS_DIR SEED_FILE...
# Starts from a fresh copy of the seeds in CORPUS_DIR, fuzzes for SECONDS under ASan + UBSan,
# prints the executions and the coverage reached, and fails on any finding (crash, sanitizer
# report, leak, timeout > 10 s per input, > 2 GB RSS); libFuzzer keeps the input that caused it
# as CORPUS_DIR/../<target>-crash-* (copy it to tests/data/fuzz/<target>/ once fixed).
# For a long campaign, set SECONDS to e.g. 3600 or run the executable by hand (docs/reliability.md).
set -euo pipefail
exe=$1 seconds=$2 corpus=$3
shift 3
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
"$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts" "$corpus" >"$log" 2>&1
rc=$?
set -e
execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$log")
cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
echo "$name: ${execs:-?} executions in ${seconds} s, coverage ${cov:-?} edges, corpus $(ls "$corpus" | wc -l) inputs, exit $rc"
if [[ $rc -ne 0 ]]; then
  echo "$name: FINDING (log: $log)"
  grep -E 'FINDING|ERROR: |SUMMARY|runtime error|Test unit written' "$log" | head -20
  grep -A25 '^==[0-9]*==ERROR' "$log" | head -40 || true
  exit 1
fi
