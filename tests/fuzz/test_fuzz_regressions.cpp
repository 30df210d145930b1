// Replays every kept fuzz input (tests/data/fuzz/<target>/: the crashes libFuzzer found, each
// fixed, and hand-written hostile seeds) through the same entry points as the fuzz executables,
// with the ordinary compiler and no libFuzzer: a fixed crash that comes back fails here, in the
// unit tests, on every build.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz_harness.hpp"

namespace fs = std::filesystem;

namespace {
struct Target {
  const char* name;
  void (*run)(const std::uint8_t*, std::size_t);
};
const Target targets[] = {
    {"inp", wvbi::fuzz::fuzz_inp},           {"frd", wvbi::fuzz::fuzz_frd},
    {"csv_modes", wvbi::fuzz::fuzz_csv_modes}, {"aero_csv", wvbi::fuzz::fuzz_aero_csv},
    {"openfoam", wvbi::fuzz::fuzz_openfoam}, {"pipeline", wvbi::fuzz::fuzz_pipeline},
};
}  // namespace

BOOST_AUTO_TEST_CASE(every_kept_input_is_read_or_refused_cleanly) {
  wvbi::fuzz::initialize();
  const fs::path root = fs::path(WVBI_TEST_DATA) / "fuzz";
  std::size_t replayed = 0;
  for (const auto& target : targets) {
    const fs::path dir = root / target.name;
    BOOST_TEST_REQUIRE(fs::is_directory(dir), "no kept inputs for fuzz target " << target.name);
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      std::ifstream in(f, std::ios::binary);
      const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
      BOOST_TEST_CONTEXT(target.name << " " << f.lexically_relative(root).string()) {
        BOOST_CHECK_NO_THROW(target.run(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                        bytes.size()));
      }
      ++replayed;
    }
    BOOST_TEST_MESSAGE("fuzz target " << target.name << ": " << files.size() << " kept inputs");
  }
  BOOST_TEST(replayed > 0u);
}
