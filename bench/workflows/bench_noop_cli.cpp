// The no-op `wvbi run` as a user sees it (issue 10: ≤ 0.2 s for 1,000 tasks, ≤ 5 s for
// 100,000): the real `wvbi` executable, started as a child process (process start, dynamic
// linking, the huge-page re-exec, YAML load, validation, store checks, lock check included).
// A family of pipelines of small wind tasks is run once (WVBI_FSYNC=0, all cores), then the
// no-op re-run is timed REPEAT times; wall time from the parent, CPU time (user + sys) from
// wait4(2). The worst case of the family is the figure (docs/performance.md).
// Usage: bench_noop_cli [--smoke] [--tasks N] [--repeat R] [--case NAME] [--wvbi PATH]
//   cases: records (one wind step over N records), grid (10 beta x N/10 records),
//          modal (a modal basis and N-1 wind tasks that read their points from it)
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <random>
#include <string>
#include <vector>

#include "spawn_process.hpp"

#ifndef WVBI_EXE
#define WVBI_EXE "wvbi"
#endif
#ifndef WVBI_SOURCE_DIR
#define WVBI_SOURCE_DIR "."
#endif


namespace fs = std::filesystem;
using wvbi::test::run_timed;
using wvbi::test::Timing;

namespace {

// A tiny field: 2 points, 64 time steps. The no-op cost does not depend on the field's size.
constexpr const char* kWind =
    "    kind: wind\n"
    "    profile: {model: log, z0_m: 0.05, reference_speed_mps: 20, reference_height_m: lowest}\n"
    "    dt_s: 0.25\n    duration_s: 16\n";

std::string pipeline_text(const std::string& which, std::size_t n) {
  std::string s = fmt::format("pipeline: noop-{}\nseed: 1\nmatrix:\n", which);
  if (which == "records") {
    s += fmt::format("  record: {{range: [0, {}]}}\nsteps:\n  wind:\n{}", n - 1, kWind);
    s += "    points: [[0, 10], [20, 10]]\n    beta_deg: 90\n    record: $record\n";
  } else if (which == "grid") {
    s += fmt::format("  beta_deg: [10, 20, 30, 40, 50, 60, 70, 80, 90, 100]\n"
                     "  record: {{range: [0, {}]}}\nsteps:\n  wind:\n{}",
                     std::max<std::size_t>(n / 10, 1) - 1, kWind);
    s += "    points: [[0, 10], [20, 10]]\n    beta_deg: $beta_deg\n    record: $record\n";
  } else {  // modal: one modal basis, n - 1 wind tasks reading it (an input file and an input)
    s += fmt::format("  record: {{range: [0, {}]}}\nsteps:\n  bridge:\n    kind: modal\n"
                     "    model: {}/examples/beam/simply_supported.inp\n    modes: 2\n  wind:\n{}",
                     n - 2, WVBI_SOURCE_DIR, kWind);
    s += "    points: {from: bridge, set: BEAM_NODES, ground_z_m: -10}\n    beta_deg: 90\n    record: $record\n";
  }
  return s;
}

// The summary's last row, "total TASKS RAN CACHED FAILED SKIPPED ...": a no-op runs nothing.
bool all_cached(const std::string& summary, std::size_t n) {
  const auto at = summary.rfind("\ntotal ");
  if (at == std::string::npos) return false;
  std::istringstream row(summary.substr(at + 7));
  std::size_t tasks = 0, ran = 1, cached = 0;
  row >> tasks >> ran >> cached;
  return row && tasks == n && ran == 0 && cached == n;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1000;
  int repeat = 5;
  std::string exe = WVBI_EXE;
  std::vector<std::string> cases = {"records", "grid", "modal"};
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    const bool has_value = a + 1 < argc;
    if (arg == "--smoke") {
      n = 100;
      repeat = 2;
    } else if (arg == "--tasks" && has_value) {
      n = std::max<std::size_t>(std::stoul(argv[++a]), 10);
    } else if (arg == "--repeat" && has_value) {
      repeat = std::max(std::stoi(argv[++a]), 1);
    } else if (arg == "--case" && has_value) {
      cases = {argv[++a]};
    } else if (arg == "--wvbi" && has_value) {
      exe = argv[++a];
    } else {
      fmt::print(stderr, "usage: bench_noop_cli [--smoke] [--tasks N] [--repeat R] "
                         "[--case records|grid|modal] [--wvbi PATH]\n");
      return 2;
    }
  }
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / fmt::format("wvbi-bench-noop-{}", rd());
  fs::create_directories(dir);
  fmt::print("no-op `wvbi run` through the CLI, {} tasks ({}), median and worst of {} runs\n", n,
             exe, repeat);
  double worst_median = 0, worst_cpu = 0;
  std::string worst_case;
  int failures = 0;
  for (const auto& c : cases) {
    const fs::path file = dir / (c + ".yaml");
    std::ofstream(file) << pipeline_text(c, n);
    const fs::path log = dir / (c + ".log");
    const Timing first = run_timed({exe, "-q", "run", file.string()}, {"WVBI_FSYNC=0"}, log.string());
    if (first.status != 0) {
      std::ifstream in(log);
      const std::string out((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      fmt::print(stderr, "bench: the first run of '{}' failed (exit {}):\n{}\n", c, first.status,
                 out.substr(out.size() > 3000 ? out.size() - 3000 : 0));
      ++failures;
      continue;
    }
    std::vector<Timing> t;
    for (int r = 0; r < repeat; ++r) {
      t.push_back(run_timed({exe, "-q", "run", file.string()}, {}, log.string()));
      std::ifstream in(log);
      const std::string out((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (t.back().status != 0 || !all_cached(out, n)) {
        fmt::print(stderr, "bench: re-run {} of '{}' was not a clean no-op (exit {}):\n{}\n", r, c,
                   t.back().status, out.substr(0, 2000));
        ++failures;
        break;
      }
    }
    if (t.size() != static_cast<std::size_t>(repeat)) continue;
    std::sort(t.begin(), t.end(), [](const Timing& a, const Timing& b) { return a.wall < b.wall; });
    const Timing& med = t[t.size() / 2];
    double max_cpu = 0;
    for (const auto& x : t) max_cpu = std::max(max_cpu, x.cpu);
    fmt::print("  {:<8} first run {:7.2f} s; no-op median {:.3f} s wall, {:.3f} s CPU; "
               "worst {:.3f} s wall, {:.3f} s CPU\n",
               c, first.wall, med.wall, med.cpu, t.back().wall, max_cpu);
    if (med.wall > worst_median) {
      worst_median = med.wall;
      worst_case = c;
    }
    worst_cpu = std::max(worst_cpu, med.cpu);
  }
  fmt::print("worst case '{}': {:.3f} s wall (median), {:.3f} s CPU, {} tasks (targets: 0.2 s for "
             "1,000 tasks, 5 s for 100,000)\n",
             worst_case, worst_median, worst_cpu, n);
  fs::remove_all(dir);
  return failures ? 1 : 0;
}
