#pragma once
// What a run would do: every task's key and why it runs or not. A task's key is the SHA-256 of
// the canonical text of its kind, the stage's code_version(), its canonical parameters, the seed
// (if the stage uses it), the SHA-256 of each of its input files, and the keys of the tasks it
// reads. A task whose key is in the store is cached; otherwise the lock file says what changed.

#include <set>
#include <string>
#include <vector>

#include "workflows/pipeline/lock.hpp"
#include "workflows/pipeline/pipeline.hpp"
#include "workflows/pipeline/store.hpp"

namespace wvbi::workflows::pipeline {

enum class Reason { Cached, New, ChangedParameters, ChangedCode, ChangedInputs, ChangedSeed,
                    Missing, Forced, Damaged };
// Damaged: an entry with this key is in the store but does not match its manifest (missing,
// truncated or altered output, lost manifest); it is replaced.
const char* reason_name(Reason r);  // "cached", "new", "changed parameter", ...

struct TaskPlan {
  std::string key;
  std::vector<std::string> input_file_hashes;  // SHA-256 of each of Task::parsed.input_files
  // The manifest without output and timing (kind, params, hashes, ...), for the tasks that do
  // not come from the store; a cached task has a null node (a no-op run builds no YAML):
  // task_record().
  YAML::Node record;
  Reason reason = Reason::New;
  std::string detail;  // e.g. "fmax_hz: 5 -> 6", "input file bridge.inp changed"
  bool runs() const { return reason != Reason::Cached; }
};

struct Plan {
  std::vector<TaskPlan> tasks;  // parallel to Pipeline::tasks
  std::size_t to_run() const;
};

Plan make_plan(const Pipeline& p, const Store& store, const LockFile& lock,
               const std::set<std::string>& force_steps);

// The record of task i (what TaskPlan::record holds for the tasks that run); needs the keys of
// the tasks it reads, so only after make_plan has planned those.
YAML::Node task_record(const Pipeline& p, const Plan& plan, std::size_t i);

// Tasks whose key differs from (or is missing in) the lock: "id: reason" lines; empty if none.
std::vector<std::string> lock_mismatches(const Pipeline& p, const Plan& plan, const LockFile& lock);

}  // namespace wvbi::workflows::pipeline
