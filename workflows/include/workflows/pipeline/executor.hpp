#pragma once
// Running the tasks of a plan: one task (execute_task, shared by every executor and by
// `wvbi run-task`), all of them on local threads (execute_local) or over MPI ranks
// (execute_mpi). Results never depend on the executor or the number of workers: each task's
// output depends only on its key's ingredients.

#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "workflows/pipeline/plan.hpp"

namespace wvbi::workflows::pipeline {

enum class Outcome { Cached, Ran, Failed, Skipped, NotRun };
// Skipped: an upstream task failed. NotRun: the run stopped after a failure (no --keep-going).
const char* outcome_name(Outcome o);

struct TaskOutcome {
  Outcome status = Outcome::NotRun;
  double wall_s = 0;
  std::string error;
};

struct RunReport {
  std::vector<TaskOutcome> tasks;  // parallel to Pipeline::tasks
  double elapsed_s = 0;
  std::size_t count(Outcome o) const;
  bool ok() const { return count(Outcome::Failed) == 0 && count(Outcome::Skipped) == 0 &&
                           count(Outcome::NotRun) == 0; }
};

struct ExecOptions {
  int jobs = 0;            // workers; 0 = every core
  bool keep_going = false;  // after a failure, still run the tasks that do not depend on it
  bool progress = true;
};

// Runs task `i` of `plan` into `store` with `threads` threads. Never throws: a failure is
// returned with its message, and written to the task's log in the store.
TaskOutcome execute_task(const Pipeline& p, const Plan& plan, std::size_t i, const Store& store,
                         int threads);

RunReport execute_local(const Pipeline& p, const Plan& plan, const Store& store,
                        const ExecOptions& opt);

// MPI: rank 0 schedules, the other ranks run tasks. Every rank calls it with the same plan; the
// report is complete on rank 0. Throws if wvbi was built without MPI.
RunReport execute_mpi(const Pipeline& p, const Plan& plan, const Store& store,
                      const ExecOptions& opt);
bool built_with_mpi();

// Rewrites the lock file from the store for every task whose output is there.
void update_lock(const Pipeline& p, const Plan& plan, const Store& store, const LockFile& old);

void print_dry_run(std::FILE* out, const Pipeline& p, const Plan& plan);
void print_summary(std::FILE* out, const Pipeline& p, const Plan& plan, const RunReport& report,
                   const Store& store);
// The same table for a no-op run served from the plan cache (every task cached).
struct CachedPlan;
void print_cached_summary(std::FILE* out, const CachedPlan& plan);

}  // namespace wvbi::workflows::pipeline
