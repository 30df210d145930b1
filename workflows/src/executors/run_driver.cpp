// `wvbi validate`, `wvbi run` and `wvbi run-task`: load (validating everything first), plan,
// execute, write the lock file, summarise.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <thread>

#include "meshio/diagnostics.hpp"
#include "workflows/pipeline/canonical.hpp"
#include "workflows/pipeline/executor.hpp"
#include "workflows/pipeline/plan_cache.hpp"
#include "workflows/pipeline/run.hpp"

#ifdef WVBI_HAVE_MPI
#include <mpi.h>
#endif

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

namespace {

void check_steps_exist(const Pipeline& p, const std::set<std::string>& names, const char* option) {
  std::vector<std::string> all;
  for (const auto& s : p.steps) all.push_back(s.name);
  for (const auto& n : names)
    if (!p.step_index.count(n)) {
      const std::string near = closest_match(n, all);
      throw std::runtime_error(fmt::format("{} {}: the pipeline has no step '{}'{}", option, n, n,
                                           near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
    }
}

// A damaged entry is never used: say which task it belongs to and that it runs again.
void report_damaged(const Pipeline& p, const Plan& plan, const Store& store) {
  for (std::size_t i = 0; i < p.tasks.size(); ++i)
    if (plan.tasks[i].reason == Reason::Damaged)
      std::fprintf(stderr, "warning: %s: store entry %s is damaged: %s; it runs again\n",
                   p.tasks[i].id.c_str(), store.entry_dir(plan.tasks[i].key).string().c_str(),
                   plan.tasks[i].detail.c_str());
}

// MPI_Init only for --mpi, so that plain runs need no mpirun.
class MpiSession {
 public:
  MpiSession() {
#ifdef WVBI_HAVE_MPI
    MPI_Init(nullptr, nullptr);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
#else
    throw std::runtime_error("--mpi: this wvbi was built without MPI");
#endif
  }
  ~MpiSession() {
#ifdef WVBI_HAVE_MPI
    MPI_Finalize();
#endif
  }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }

 private:
  int rank_ = 0;
};

// The loaded pipeline of a run is not destroyed when the run ends but when the next run of this
// thread starts: freeing its yaml-cpp nodes one by one (~10^2 per task) took 18 % of a no-op
// `wvbi run` of 1,000 tasks, and the `wvbi` process exits right after its one run (compilers
// skip freeing their syntax trees for the same reason, clang's -disable-free). At most one
// pipeline per thread is kept, reachable, so tests that run many pipelines do not grow.
const Pipeline& load_kept(const std::filesystem::path& file, const StageRegistry& stages) {
  thread_local Pipeline* kept = nullptr;
  delete kept;
  kept = nullptr;
  kept = new Pipeline(load_pipeline_or_throw(file, stages));
  return *kept;
}

// A no-op run without loading the pipeline: the plan cache (plan_cache.hpp, valid only for the
// same pipeline bytes, program and input files), then the same store checks as make_plan's for
// every task and the same lock-file check as update_lock's. nullopt: do the full run.
std::optional<int> run_from_plan_cache(const RunRequest& req, const StageRegistry& stages) {
  if (req.mpi || req.dry_run || !req.force_steps.empty()) return std::nullopt;
  const auto store_dir = pipeline_store_dir(req.pipeline);
  if (!store_dir) return std::nullopt;
  std::error_code ec;
  if (!fs::is_directory(*store_dir, ec)) return std::nullopt;
  const Store store(*store_dir);
  const StoreRunLock live(store, StoreRunLock::Mode::Shared);
  const auto cached = load_plan_cache(req.pipeline, store, stages);
  if (!cached) return std::nullopt;
  std::string listing = cached->name + "\n";
  bool all_good = true;
  for (const auto& [id, key] : cached->tasks) {
    all_good = all_good && store.check(key).good();
    if (!all_good) break;
    listing += id + ' ' + key + '\n';
  }
  all_good = all_good && store.lock_is_current(cached->lock_file, sha256_hex(listing));
  store.save_index();
  if (!all_good) return std::nullopt;
  print_cached_summary(stdout, *cached);
  std::fflush(stdout);
  return 0;
}

int run_loaded(const RunRequest& req, const StageRegistry& stages, int rank) {
  if (const auto noop = run_from_plan_cache(req, stages)) return *noop;
  const Pipeline& p = load_kept(req.pipeline, stages);
  check_steps_exist(p, req.force_steps, "--force");
  const Store store(p.store_dir);
  const StoreRunLock live(store, StoreRunLock::Mode::Shared);  // tells `wvbi gc` a run is live
  const LockFile lock = read_lock(p.lock_file);
  const Plan plan = make_plan(p, store, lock, req.force_steps);
  if (rank == 0 && !req.mpi) save_plan_cache(p, plan, store, stages);
  if (rank == 0) report_damaged(p, plan, store);
  if (req.locked) {
    if (lock.tasks().empty())
      throw std::runtime_error(fmt::format("--locked: there is no lock file {} (run once without "
                                           "--locked to create it)",
                                           p.lock_file.string()));
    const auto bad = lock_mismatches(p, plan, lock);
    if (!bad.empty()) {
      std::string msg = fmt::format("--locked: {} task(s) differ from {}; nothing was run:",
                                    bad.size(), p.lock_file.string());
      for (const auto& b : bad) msg += "\n  " + b;
      throw std::runtime_error(msg);
    }
  }
  if (req.dry_run) {
    if (rank == 0) print_dry_run(stdout, p, plan);
    store.save_index();
    return 0;
  }
  ExecOptions opt;
  opt.jobs = req.jobs;
  opt.keep_going = req.keep_going;
  opt.progress = req.progress;
  const RunReport report = req.mpi ? execute_mpi(p, plan, store, opt)
                                   : execute_local(p, plan, store, opt);
  if (rank != 0) {
    store.save_index();
    return 0;
  }
  update_lock(p, plan, store, lock);
  store.save_index();
  print_summary(stdout, p, plan, report, store);
  std::fflush(stdout);
  return report.ok() ? 0 : 1;
}

}  // namespace

int validate_pipeline(const std::filesystem::path& file, const StageRegistry& stages) {
  Diagnostics diag;
  const Pipeline p = load_pipeline(file, stages, diag);
  for (const auto& d : diag.all()) std::fprintf(stderr, "%s\n", d.str().c_str());
  if (diag.has_errors()) {
    std::fprintf(stderr, "%s: %zu error(s)\n", file.string().c_str(), diag.error_count());
    return 1;
  }
  std::printf("%s: valid pipeline '%s': %zu steps, %zu tasks\n", file.string().c_str(),
              p.name.c_str(), p.steps.size(), p.tasks.size());
  for (const auto& s : p.steps)
    std::printf("  %-20s %-10s %5zu task(s)%s\n", s.name.c_str(), s.kind.c_str(), s.tasks.size(),
                s.variables.empty() ? ""
                                    : fmt::format("  over {}", fmt::join(s.variables, " x ")).c_str());
  return 0;
}

int run_pipeline(const RunRequest& req, const StageRegistry& stages) {
  if (!req.mpi) return run_loaded(req, stages, 0);
  MpiSession mpi;
  if (mpi.rank() == 0) return run_loaded(req, stages, 0);
  try {  // workers stay quiet: rank 0 reports every problem once
    RunRequest quiet = req;
    quiet.progress = false;
    return run_loaded(quiet, stages, mpi.rank());
  } catch (const std::exception&) {
    return 1;
  }
}

int run_single_task(const std::filesystem::path& file, const std::string& step_name,
                    std::size_t index, const StageRegistry& stages) {
  const Pipeline p = load_pipeline_or_throw(file, stages);
  check_steps_exist(p, {step_name}, "--stage");
  const Step& step = p.steps[p.step_index.at(step_name)];
  if (index >= step.tasks.size())
    throw std::runtime_error(fmt::format("--index {}: step '{}' has {} task(s) (0 ... {})", index,
                                         step_name, step.tasks.size(), step.tasks.size() - 1));
  const Store store(p.store_dir);
  const StoreRunLock live(store, StoreRunLock::Mode::Shared);
  const Plan plan = make_plan(p, store, read_lock(p.lock_file), {});
  const std::size_t ti = step.tasks[index];
  const Task& t = p.tasks[ti];
  if (!plan.tasks[ti].runs()) {
    store.save_index();
    std::printf("%s: cached (%s)\n", t.id.c_str(), plan.tasks[ti].key.substr(0, 12).c_str());
    return 0;
  }
  if (plan.tasks[ti].reason == Reason::Damaged)
    std::fprintf(stderr, "warning: %s: store entry %s is damaged: %s; it runs again\n",
                 t.id.c_str(), store.entry_dir(plan.tasks[ti].key).string().c_str(),
                 plan.tasks[ti].detail.c_str());
  for (std::size_t d : t.deps)
    if (!store.has(plan.tasks[d].key))
      throw std::runtime_error(fmt::format("{}: its input {} has not been computed yet", t.id,
                                           p.tasks[d].id));
  int threads = static_cast<int>(std::thread::hardware_concurrency());
  if (const char* c = std::getenv("SLURM_CPUS_PER_TASK")) threads = std::max(1, std::atoi(c));
  const TaskOutcome o = execute_task(p, plan, ti, store, threads);
  store.save_index();
  if (o.status == Outcome::Failed) {
    std::fprintf(stderr, "error: task %s failed: %s\n  log: %s\n", t.id.c_str(), o.error.c_str(),
                 store.log_file(plan.tasks[ti].key).string().c_str());
    return 1;
  }
  std::printf("%s: ran in %.3f s (%s)\n", t.id.c_str(), o.wall_s,
              plan.tasks[ti].key.substr(0, 12).c_str());
  return 0;
}

}  // namespace wvbi::workflows::pipeline
