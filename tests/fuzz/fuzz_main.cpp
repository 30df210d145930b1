// libFuzzer driver of one target: WVBI_FUZZ_ENTRY is its entry (fuzz_harness.hpp).
#include "fuzz_harness.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  wvbi::fuzz::abort_on_findings();
  wvbi::fuzz::initialize();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  wvbi::fuzz::WVBI_FUZZ_ENTRY(data, size);
  return 0;
}
