#!/usr/bin/env bash
# The README's test command (and what .ci/run calls): installs what is missing, builds with
# warnings as errors, runs the whole CTest suite, then rebuilds with clang under
# AddressSanitizer + UndefinedBehaviorSanitizer and runs the unit tests again, plus a short
# fuzz smoke (each libFuzzer target of tests/fuzz 10 s) linked against the same sanitized
# libraries, so that the libraries are compiled once for both (docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# Object files are cached across builds and across clones of this repository on one machine.
export CCACHE_BASEDIR="$PWD"

scripts/install-deps.sh --cluster

echo "== build (ci preset: Release, -Werror)"
cmake --preset ci >/dev/null
cmake --build --preset ci -j "$jobs"
echo "== tests (all labels)"
ctest --preset ci -j "$jobs"

echo "== build (ci-asan preset: clang, ASan + UBSan), the unit tests and the fuzz targets"
cmake --preset ci-asan >/dev/null
mapfile -t unit_targets < <(ctest --preset ci-asan -N | awk '/Test +#[0-9]+:/ {print $3}')
cmake --build --preset ci-asan -j "$jobs" --target "${unit_targets[@]}"
echo "== unit tests under sanitizers, fuzz smoke"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --preset ci-asan -j "$jobs"
# The fuzz smoke's figures (executions, coverage per target) from the test log.
grep -h ': [0-9]* executions' build/ci-asan/Testing/Temporary/LastTest.log || true
