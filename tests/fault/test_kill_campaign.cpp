// Kill campaign (issue 10): `wvbi run` of a small sweep (a modal basis, then 8 wind records
// reading it) is killed with SIGKILL at 20 seeded random moments, and resumed each time. While
// it runs, the store is watched: every entry visible in objects/ must be complete (its manifest
// present, its output of the recorded size). After each kill `wvbi verify` must be clean and
// every stored output must have the bytes (SHA-256) of an uninterrupted run. At the end the
// resumed run completes with exactly the uninterrupted run's lock entries, and after `wvbi gc`
// no temporary of wvbi is left anywhere. WVBI_KILL_SEED=N picks other moments (the default is
// fixed, so a failure can be replayed).
#include <boost/test/unit_test.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <thread>

#include "lock_file_view.hpp"
#include "run_command.hpp"
#include "spawn_process.hpp"

using namespace wvbi::test;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string pipeline() {
  return std::string("pipeline: kills\nseed: 13\nmatrix:\n  record: {range: [0, 7]}\nsteps:\n") +
         "  bridge:\n    kind: modal\n    model: " + WVBI_SOURCE_DIR +
         "/examples/beam/simply_supported.inp\n    fmax_hz: 20.0\n"
         "  wind:\n    kind: wind\n    points: {from: bridge, set: BEAM_NODES, ground_z_m: -30}\n"
         "    beta_deg: 60\n    record: $record\n"
         "    profile: {model: log, z0_m: 0.05, reference_speed_mps: 20, reference_height_m: lowest}\n"
         "    turbulence: {intensity: log-law, ratios: [1.0, 0.75, 0.5]}\n"
         "    length_scales: {model: explicit, values_m: [139, 34.75, 13.9]}\n"
         "    spectrum: {model: kaimal, A: [6.8, 9.4, 9.4]}\n"
         "    coherence: {Cx: [10, 6.5, 6.5], Cz: [10, 6.5, 3]}\n"
         "    dt_s: 0.1\n    duration_s: 60\n    lags: exact\n";
}

pid_t spawn_run(const fs::path& file, const fs::path& log) {
  return spawn_logged({WVBI_EXE, "-q", "run", file.string(), "-j", "2"}, log.string());
}

// Every entry visible in objects/: key -> output SHA-256 from its manifest. An entry without a
// manifest, or whose output is missing or not of the recorded size, is partial: counted in
// `partial` (it must never happen, whatever the moment).
std::map<std::string, std::string> visible_entries(const fs::path& store, std::size_t& partial,
                                                   std::string& what) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  for (const auto& fan : fs::directory_iterator(store / "objects", ec))
    for (const auto& e : fs::directory_iterator(fan.path(), ec)) {
      const fs::path m = e.path() / "manifest.yaml";
      try {
        const YAML::Node n = YAML::LoadFile(m.string());
        const fs::path output = e.path() / n["output"]["file"].as<std::string>();
        const auto bytes = n["output"]["bytes"].as<std::uintmax_t>();
        if (fs::file_size(output) != bytes) throw std::runtime_error("output size differs");
        out[e.path().filename().string()] = n["output"]["sha256"].as<std::string>();
      } catch (const std::exception& x) {
        ++partial;
        what = e.path().string() + ": " + x.what();
      }
    }
  return out;
}

// Files and directories of wvbi's own temporaries (`.wvbi-tmp.` names) under `root`.
std::vector<fs::path> temporaries(const fs::path& root) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().filename().string().find(".wvbi-tmp.") != std::string::npos)
      out.push_back(e.path());
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(kill_campaign)

BOOST_AUTO_TEST_CASE(sigkill_at_twenty_random_moments_then_resume_gives_identical_bytes) {
  std::uint64_t seed = 20261215;
  if (const char* s = std::getenv("WVBI_KILL_SEED")) seed = std::strtoull(s, nullptr, 10);
  std::random_device rd;
  const fs::path root = fs::temp_directory_path() / ("wvbi-kills-" + std::to_string(rd()));
  fs::create_directories(root / "ref");
  fs::create_directories(root / "run");
  std::ofstream(root / "ref" / "p.yaml") << pipeline();
  std::ofstream(root / "run" / "p.yaml") << pipeline();

  // The uninterrupted run: its outputs and its duration (the window the kills fall in).
  const auto t0 = Clock::now();
  const auto ref = shell(std::string(WVBI_EXE) + " -q run " + (root / "ref" / "p.yaml").string() +
                         " -j 2");
  const double run_s = std::chrono::duration<double>(Clock::now() - t0).count();
  BOOST_TEST_REQUIRE(ref.status == 0, ref.out);
  const auto reference = lock_outputs(root / "ref" / "p.lock");
  std::map<std::string, std::string> reference_sha;  // key -> output SHA-256
  for (const auto& [id, ko] : reference) reference_sha[ko.first] = ko.second;
  BOOST_TEST_MESSAGE("uninterrupted run: " << reference.size() << " tasks in " << run_s << " s");

  const fs::path file = root / "run" / "p.yaml";
  const fs::path store = root / "run" / ".wvbi";
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> moment(0.0, run_s);
  std::size_t kills = 0, finished_first = 0, partial = 0, polls = 0;
  std::string partial_what;
  std::vector<std::size_t> done_at_kill;
  for (int k = 0; kills < 20 && k < 60; ++k) {
    const double at_s = moment(rng);
    const pid_t pid = spawn_run(file, root / ("run-" + std::to_string(k) + ".log"));
    BOOST_TEST_REQUIRE(pid > 0);
    const auto start = Clock::now();
    bool exited = false;
    int st = 0;
    // Watch the store until the moment comes; an entry must be complete whenever it is seen.
    while (std::chrono::duration<double>(Clock::now() - start).count() < at_s) {
      (void)visible_entries(store, partial, partial_what);
      ++polls;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));  // leave the CPU to the run
      if (waitpid(pid, &st, WNOHANG) == pid) {
        exited = true;
        break;
      }
    }
    if (!exited) {
      kill(pid, SIGKILL);
      waitpid(pid, &st, 0);
      exited = !WIFSIGNALED(st);  // it ended just before the signal
    }
    std::size_t partial_now = 0;
    const auto entries = visible_entries(store, partial_now, partial_what);
    partial += partial_now;
    BOOST_TEST_CONTEXT("attempt " << k << ", kill at " << at_s << " s") {
      // Whatever is in the store has the bytes of the uninterrupted run.
      for (const auto& [key, sha] : entries) {
        BOOST_TEST(reference_sha.count(key) == 1u, "unexpected entry " << key);
        if (reference_sha.count(key)) BOOST_TEST(reference_sha.at(key) == sha, key);
      }
      const auto verify = shell(std::string(WVBI_EXE) + " -q verify " + file.string());
      BOOST_TEST(verify.status == 0, verify.out);
    }
    if (exited) {
      // The run completed before the moment: check it, then start the sweep over so that the
      // remaining kills still fall into work.
      BOOST_TEST(WIFEXITED(st));
      BOOST_TEST(WEXITSTATUS(st) == 0);
      BOOST_TEST((lock_outputs(root / "run" / "p.lock") == reference));
      ++finished_first;
      fs::remove_all(store);
      fs::remove(root / "run" / "p.lock");
      continue;
    }
    ++kills;
    done_at_kill.push_back(entries.size());
  }
  BOOST_TEST(kills == 20u);
  BOOST_TEST(partial == 0u, partial_what);

  // Resume to the end: the uninterrupted run's lock entries, a clean store, no temporaries.
  const auto resume = shell(std::string(WVBI_EXE) + " -q run " + file.string() + " -j 2");
  BOOST_TEST(resume.status == 0, resume.out);
  BOOST_TEST((lock_outputs(root / "run" / "p.lock") == reference));
  const auto verify = shell(std::string(WVBI_EXE) + " -q verify " + file.string());
  BOOST_TEST(verify.status == 0, verify.out);
  const auto gc = shell(std::string(WVBI_EXE) + " -q gc " + file.string());
  BOOST_TEST(gc.status == 0, gc.out);
  const auto left = temporaries(root / "run");
  BOOST_TEST(left.empty(), (left.empty() ? "" : left.front().string()));
  std::size_t staging = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(store / "tmp")) ++staging;
  BOOST_TEST(staging == 0u);

  std::string hist;
  for (const auto n : done_at_kill) hist += std::to_string(n) + " ";
  BOOST_TEST_MESSAGE("kill campaign (seed " << seed << "): " << kills << " SIGKILLs, "
                     << finished_first << " runs finished before their moment, " << polls
                     << " store scans while running, " << partial
                     << " partial entries seen; entries complete at each kill: " << hist);
  std::error_code ec;
  fs::remove_all(root, ec);
}

BOOST_AUTO_TEST_SUITE_END()
