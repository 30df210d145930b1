// Pipeline engine overheads with a trivial stage (docs/performance.md):
//   scheduling overhead per task: a first run of N tasks (-j 1 and -j all) whose stage only
//     writes a few bytes; everything else is the engine (staging, manifest, hashing, rename);
//   no-op re-run: load + validate + plan + lock rewrite of the same N tasks, all cached.
// Usage: bench_pipeline [--smoke] [--tasks N]     (N = 1000 by default, 100 with --smoke)
#include <fmt/format.h>

#include <sys/resource.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "workflows/pipeline/executor.hpp"
#include "meshio/config_reader.hpp"
#include "meshio/huge_pages.hpp"

using namespace wvbi;
using namespace wvbi::workflows;
using namespace wvbi::workflows::pipeline;
namespace fs = std::filesystem;

namespace {

// Writes its one parameter: the cheapest stage that still produces a real output file.
class TouchStage final : public Stage {
 public:
  std::string kind() const override { return "touch"; }
  std::string code_version() const override { return "1"; }
  std::string summary() const override { return "benchmark stage: writes one line"; }
  std::string output_extension() const override { return ".txt"; }
  ParsedParams parse(const YAML::Node& params, const std::string& file, const fs::path&,
                     Diagnostics& diag) const override {
    config::ConfigReader r(params, file, diag, "touch");
    ParsedParams out;
    const long long i = r.integer("i", {0, 1e9});
    if (r.has("inputs")) {
      for (const auto& in : r.raw("inputs")) out.references.push_back(in["from"].as<std::string>());
    }
    r.finish();
    out.canonical["i"] = i;
    out.config = i;
    return out;
  }
  void run(const ParsedParams& p, const StageContext& ctx) const override {
    std::ofstream(ctx.output) << std::any_cast<long long>(p.config) << '\n';
  }
};

double cpu_seconds() {
  rusage u {};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  wvbi::use_huge_page_malloc(argv);  // as wvbi itself does (meshio/huge_pages.hpp)
  std::size_t n = 1000;
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--smoke")) n = 100;
    if (!std::strcmp(argv[a], "--tasks") && a + 1 < argc) n = std::stoul(argv[++a]);
  }
  StageRegistry stages;
  stages.add(std::make_unique<TouchStage>());
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / fmt::format("wvbi-bench-pipeline-{}", rd());
  fs::create_directories(dir);
  // N tasks: a sweep of N/2 values, each with a dependent task (half the tasks have an input).
  const std::size_t half = n / 2;
  const fs::path file = dir / "bench.yaml";
  std::ofstream(file) << fmt::format(
      "pipeline: bench\nseed: 1\nmatrix:\n  i: {{range: [0, {}]}}\nsteps:\n"
      "  a: {{kind: touch, i: $i}}\n  b: {{kind: touch, i: $i, inputs: [{{from: a}}]}}\n",
      half - 1);

  fmt::print("pipeline engine, {} tasks of a trivial stage ({} cores)\n", 2 * half,
             std::thread::hardware_concurrency());
  // A large store is built once, on all cores (the no-op re-run is what is measured there).
  for (int jobs : n > 5000 ? std::vector<int>{0} : std::vector<int>{1, 0}) {
    fs::remove_all(dir / ".wvbi");
    fs::remove(dir / "bench.lock");
    const auto t0 = std::chrono::steady_clock::now();
    const Pipeline p = load_pipeline_or_throw(file, stages);
    const Store store(p.store_dir);
    const LockFile lock = read_lock(p.lock_file);
    const Plan plan = make_plan(p, store, lock, {});
    ExecOptions opt;
    opt.jobs = jobs;
    opt.progress = false;
    const RunReport r = execute_local(p, plan, store, opt);
    update_lock(p, plan, store, lock);
    store.save_index();
    const double total = seconds_since(t0);
    if (!r.ok() || r.count(Outcome::Ran) != p.tasks.size()) {
      fmt::print(stderr, "bench: the first run failed\n");
      return 1;
    }
    fmt::print("  first run, -j {:<3}: {:7.3f} s = {:6.3f} ms per task (engine + a 1-line stage)\n",
               jobs ? fmt::format("{}", jobs) : std::string("all"), total,
               1e3 * total / static_cast<double>(p.tasks.size()));
  }
  double best = 1e9, best_cpu = 1e9;
  for (int rep = 0; rep < 3; ++rep) {
    auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const Pipeline p = load_pipeline_or_throw(file, stages);
    const double t_load = seconds_since(t0);
    const Store store(p.store_dir);
    const LockFile lock = read_lock(p.lock_file);
    const double t_lock = seconds_since(t0) - t_load;
    const Plan plan = make_plan(p, store, lock, {});
    const double t_plan = seconds_since(t0) - t_load - t_lock;
    ExecOptions opt;
    opt.progress = false;
    const RunReport r = execute_local(p, plan, store, opt);
    update_lock(p, plan, store, lock);
    store.save_index();
    const double total = seconds_since(t0);
    if (r.count(Outcome::Cached) != p.tasks.size()) {
      fmt::print(stderr, "bench: the re-run was not a no-op\n");
      return 1;
    }
    const double cpu = cpu_seconds() - c0;
    best = std::min(best, total);
    best_cpu = std::min(best_cpu, cpu);
    fmt::print("  no-op re-run: {:6.3f} s wall, {:.3f} s CPU (load+validate {:.3f}, read lock {:.3f}, "
               "plan with store checks {:.3f}, lock check {:.3f})\n",
               total, cpu, t_load, t_lock, t_plan, total - t_load - t_lock - t_plan);
  }
  fmt::print("  best no-op re-run: {:.3f} s wall, {:.3f} s CPU (targets: 0.2 s for 1,000 tasks, "
             "5 s for 100,000)\n",
             best, best_cpu);
  fs::remove_all(dir);
  return 0;
}
