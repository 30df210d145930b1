// Scratch directory and findings of the fuzz harnesses (fuzz_harness.hpp).
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "fuzz_harness.hpp"

namespace wvbi::fuzz {
namespace fs = std::filesystem;

namespace {
fs::path g_scratch;
bool g_abort = false;
}

void abort_on_findings() { g_abort = true; }

void initialize() {
  if (!g_scratch.empty()) return;
  spdlog::set_level(spdlog::level::off);
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/wvbi-fuzz-XXXXXX";
  if (!::mkdtemp(pattern.data())) finding("harness: cannot create a scratch directory");
  g_scratch = pattern;
  fs::copy_file(fs::path(WVBI_SOURCE_DIR) / "examples/deck/three_span_deck.inp",
                g_scratch / "deck.inp");
  fs::copy_file(fs::path(WVBI_SOURCE_DIR) / "examples/pipeline/wind-defaults.yaml",
                g_scratch / "wind-defaults.yaml");
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(g_scratch, ec);
  });
}

const fs::path& scratch() { return g_scratch; }

void write_file(const fs::path& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) finding("harness: cannot write the scratch file " + path.string());
}

void finding(const std::string& what) {
  std::fprintf(stderr, "wvbi-fuzz: FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  if (g_abort) std::abort();  // libFuzzer records the input as a crash
  throw std::logic_error(what);
}

}  // namespace wvbi::fuzz
