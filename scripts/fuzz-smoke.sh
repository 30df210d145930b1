#!/usr/bin/env bash
# A fuzz smoke by hand, in the campaign tree: builds the libFuzzer targets with clang (preset
# `fuzz`, build/fuzz, full coverage instrumentation) and runs each for WVBI_FUZZ_SECONDS (25 s by
# default) from its seed corpus. Exit 77 with a message where clang or its libFuzzer is missing
# (scripts/install-deps.sh installs the Debian `clang`). The CI does not call this: its
# sanitizer stage (scripts/test.sh, preset ci-asan) builds the fuzz targets in the same tree as
# the sanitized unit tests and runs them for 10 s each.
set -euo pipefail
cd "$(dirname "$0")/.."
probe_dir=$(mktemp -d)
trap 'rm -rf "$probe_dir"' EXIT
cat >"$probe_dir/probe.cpp" <<'CPP'
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
CPP
if ! command -v clang++ >/dev/null ||
   ! clang++ -fsanitize=fuzzer,address,undefined "$probe_dir/probe.cpp" -o "$probe_dir/probe" \
       >"$probe_dir/log" 2>&1; then
  echo "SKIPPED: clang++ with libFuzzer is not available (install the Debian package clang):"
  cat "$probe_dir/log" 2>/dev/null | head -5 || true
  exit 77
fi
export CCACHE_BASEDIR="$PWD"
jobs=${WVBI_FUZZ_JOBS:-$(nproc)}
cmake --preset fuzz -DWVBI_FUZZ_BUDGET="${WVBI_FUZZ_SECONDS:-25}s" >/dev/null
cmake --build --preset fuzz -j "$jobs" --target wvbi_fuzz_targets
status=0
ctest --preset fuzz || status=$?
# The figures of each run (executions, coverage) from the test log.
grep -h ': [0-9]* executions' build/fuzz/Testing/Temporary/LastTest.log || true
exit $status
