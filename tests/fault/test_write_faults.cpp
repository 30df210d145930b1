// Write-fault campaign (issue 10): every write, fsync, rename and close of a `wvbi run` fails in
// turn (tests/fault/fault_shim.cpp, LD_PRELOAD). After each: no crash, the previous lock file
// intact or replaced by a complete one, `wvbi verify` clean, and a re-run completes with the same
// outputs as a run that never failed. WVBI_FAULT_SAMPLES=N tries N evenly spread failure points
// per kind of call (default 5); 0 tries every one (the full campaign of docs/reliability.md).
#include <boost/test/unit_test.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "lock_file_view.hpp"
#include "run_command.hpp"

using namespace wvbi::test;
namespace fs = std::filesystem;

namespace {

std::string pipeline(int records) {
  std::string r = "[0";
  for (int i = 1; i < records; ++i) r += ", " + std::to_string(i);
  r += "]";
  return "pipeline: faults\nseed: 11\nmatrix:\n  record: " + r +
         "\nsteps:\n  wind:\n    kind: wind\n    points: [[0, 30], [40, 32], [80, 30]]\n"
         "    beta_deg: 70\n    record: $record\n"
         "    profile: {model: log, z0_m: 0.05, reference_speed_mps: 20, reference_height_m: lowest}\n"
         "    turbulence: {intensity: log-law, ratios: [1.0, 0.75, 0.5]}\n"
         "    length_scales: {model: explicit, values_m: [139, 34.75, 13.9]}\n"
         "    spectrum: {model: kaimal, A: [6.8, 9.4, 9.4]}\n"
         "    coherence: {Cx: [10, 6.5, 6.5], Cz: [10, 6.5, 3]}\n"
         "    dt_s: 0.1\n    duration_s: 30\n    lags: exact\n";
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string wvbi_cmd(const std::string& env, const std::string& args) {
  return env + " " + WVBI_EXE + " -q " + args;
}

struct Campaign {
  fs::path root;
  fs::path reference_lock;
  Campaign() {
    std::random_device rd;
    root = fs::temp_directory_path() / ("wvbi-faults-" + std::to_string(rd()));
    fs::create_directories(root / "ref");
    std::ofstream(root / "ref" / "p.yaml") << pipeline(3);
    const auto r = shell(wvbi_cmd("", "run " + (root / "ref" / "p.yaml").string()));
    BOOST_TEST_REQUIRE(r.status == 0, r.out);
    reference_lock = root / "ref" / "p.lock";
    // The state every faulty run starts from: a finished run of a smaller sweep.
    fs::create_directories(root / "start");
    std::ofstream(root / "start" / "p.yaml") << pipeline(2);
    const auto s = shell(wvbi_cmd("", "run " + (root / "start" / "p.yaml").string()));
    BOOST_TEST_REQUIRE(s.status == 0, s.out);
  }
  ~Campaign() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  fs::path fresh_copy(const std::string& name) const {
    const fs::path d = root / name;
    fs::remove_all(d);
    fs::copy(root / "start", d, fs::copy_options::recursive);
    std::ofstream(d / "p.yaml", std::ios::trunc) << pipeline(3);
    return d;
  }
  static std::string shim_env(const std::string& op, long at, const fs::path& count = {}) {
    std::string e = "LD_PRELOAD=" + std::string(WVBI_FAULT_SHIM) + " WVBI_FAULT_OP=" + op +
                    " WVBI_FAULT_AT=" + std::to_string(at);
    if (!count.empty()) e += " WVBI_FAULT_COUNT=" + count.string();
    return e;
  }
  long count_calls(const std::string& op) const {
    const fs::path d = fresh_copy("count-" + op);
    const fs::path count = root / ("count-" + op + ".txt");
    const auto r = shell(wvbi_cmd(shim_env(op, 0, count), "run " + (d / "p.yaml").string()));
    BOOST_TEST_REQUIRE(r.status == 0, r.out);
    std::ifstream in(count);
    long n = 0;
    in >> n;
    return n;
  }
};

std::vector<long> sample(long total, long samples) {
  std::vector<long> out;
  if (samples <= 0 || samples >= total) {
    for (long n = 1; n <= total; ++n) out.push_back(n);
    return out;
  }
  for (long k = 0; k < samples; ++k)
    out.push_back(1 + (total - 1) * k / std::max<long>(1, samples - 1));
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(write_faults)

BOOST_AUTO_TEST_CASE(every_failing_write_fsync_rename_and_close_is_survived) {
  long samples = 5;
  if (const char* s = std::getenv("WVBI_FAULT_SAMPLES")) samples = std::atol(s);
  Campaign c;
  const auto reference = lock_outputs(c.reference_lock);
  const std::string start_lock = slurp(c.root / "start" / "p.lock");
  std::size_t tried = 0, failed_cleanly = 0;
  for (const std::string op : {"write", "fsync", "rename", "close"}) {
    const long total = c.count_calls(op);
    BOOST_TEST_MESSAGE(op << ": " << total << " calls on regular files in one run");
    BOOST_TEST(total > 0);
    for (const long n : sample(total, samples)) {
      BOOST_TEST_CONTEXT(op << " #" << n << " of " << total) {
        const fs::path d = c.fresh_copy("run");
        const std::string file = (d / "p.yaml").string();
        const auto faulty = shell(wvbi_cmd(Campaign::shim_env(op, n), "run " + file));
        ++tried;
        // No crash: a clean exit status, and an error that names a file and a reason.
        BOOST_TEST((faulty.status == 0 || faulty.status == 1), faulty.out);
        if (faulty.status == 1) {
          ++failed_cleanly;
          const bool names_reason =
              faulty.out.find("No space left on device") != std::string::npos ||
              faulty.out.find("Input/output error") != std::string::npos;
          BOOST_TEST(names_reason, faulty.out);
        }
        // The lock file is the previous one or a complete new one.
        const std::string lock_now = slurp(d / "p.lock");
        if (lock_now != start_lock) {
          const auto now = lock_outputs(d / "p.lock");
          for (const auto& [id, ko] : now) BOOST_TEST((reference.at(id) == ko), id);
        }
        // The store verifies clean: no partial or corrupt object was published.
        const auto verify = shell(wvbi_cmd("", "verify " + file));
        BOOST_TEST(verify.status == 0, verify.out);
        // A re-run completes and gives the outputs of a run that never failed.
        const auto rerun = shell(wvbi_cmd("", "run " + file));
        BOOST_TEST(rerun.status == 0, rerun.out);
        BOOST_TEST((lock_outputs(d / "p.lock") == reference));
        // Nothing of wvbi's temporaries is left beside the lock file.
        for (const auto& e : fs::directory_iterator(d))
          BOOST_TEST(e.path().filename().string().find(".wvbi-tmp.") == std::string::npos,
                     e.path());
      }
    }
  }
  BOOST_TEST_MESSAGE("write-fault campaign: " << tried << " injected failures, " << failed_cleanly
                                              << " reported as a clean error, the rest absorbed");
}

BOOST_AUTO_TEST_SUITE_END()
