# -DWVBI_FUZZ=ON: the libFuzzer targets of tests/fuzz, built with clang (Debian package `clang`:
# libFuzzer ships with it; GCC has none) under AddressSanitizer + UndefinedBehaviorSanitizer.
# Every wvbi library gets libFuzzer's coverage instrumentation, so that a finding anywhere in
# the readers is seen and guides the fuzzer. Two uses:
#  - preset `fuzz` (long campaigns): WVBI_FUZZ_COVERAGE=full, i.e. -fsanitize=fuzzer-no-link
#    (edge counters plus comparison and indirect-call tracing, what libFuzzer mutates best with);
#  - preset `ci-asan` (the CI's sanitizer stage, which runs the unit tests in the same tree and
#    then a short fuzz smoke, so that CI compiles the libraries once for both):
#    WVBI_FUZZ_COVERAGE=edges, only the cheap inline edge counters, because comparison tracing
#    calls into the runtime at every comparison and would slow every unit test of that stage.
option(WVBI_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; instruments every target)" OFF)
set(WVBI_FUZZ_BUDGET 25s CACHE STRING
    "Each fuzz_<target> CTest test: Ns (N seconds, random libFuzzer seed) or ci (the fixed run count per target of tests/fuzz/CMakeLists.txt from a fixed seed: reproducible)")
set(WVBI_FUZZ_COVERAGE full CACHE STRING
    "Coverage instrumentation of WVBI_FUZZ builds: full (fuzzer-no-link) or edges (counters only)")
set_property(CACHE WVBI_FUZZ_COVERAGE PROPERTY STRINGS full edges)
if(WVBI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WVBI_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "use the preset `fuzz` or `ci-asan` (apt-get install clang)")
  endif()
  if(WVBI_FUZZ_COVERAGE STREQUAL "full")
    add_compile_options(-fsanitize=fuzzer-no-link)
  elseif(WVBI_FUZZ_COVERAGE STREQUAL "edges")
    add_compile_options(-fsanitize-coverage=inline-8bit-counters,pc-table)
  else()
    message(FATAL_ERROR "WVBI_FUZZ_COVERAGE must be 'full' or 'edges', not '${WVBI_FUZZ_COVERAGE}'")
  endif()
  if(NOT WVBI_SANITIZE)  # the fuzzers always run under ASan + UBSan (WvbiWarnings adds them too)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
  endif()
endif()
