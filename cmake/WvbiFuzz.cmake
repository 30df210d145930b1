# -DWVBI_FUZZ=ON (preset `fuzz`): the libFuzzer targets of tests/fuzz. Every wvbi library is then
# compiled with coverage instrumentation for libFuzzer (-fsanitize=fuzzer-no-link) and with
# AddressSanitizer + UndefinedBehaviorSanitizer, so a finding anywhere in the readers is seen.
# Needs clang (Debian package `clang`: libFuzzer ships with it); GCC has no libFuzzer.
option(WVBI_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; instruments every target)" OFF)
set(WVBI_FUZZ_SECONDS 25 CACHE STRING "Seconds each fuzz_<target> CTest test runs")
if(WVBI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WVBI_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "use the preset `fuzz` (apt-get install clang)")
  endif()
  if(WVBI_SANITIZE)
    message(FATAL_ERROR "WVBI_FUZZ=ON already builds with ASan + UBSan: leave WVBI_SANITIZE off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
