#pragma once
// The plan cache (`STORE/plans/<hash of the pipeline's path>`, docs/pipeline.md): what a run
// planned -- each task's id and key, the steps, the input files and their SHA-256 -- so that a
// no-op `wvbi run` need not load, expand and parse the pipeline again (~10^2 yaml-cpp nodes and
// one stage parse() per task: most of a no-op run).
//
// Nothing in it is trusted unchecked. A cached plan is used only when
//   - every file the pipeline was read from (the file and its includes) still has the SHA-256 of
//     the bytes that were parsed,
//   - the program is the same: the stamps (size, mtime, inode) of the executable and of every
//     shared library loaded, and every registered stage kind's code_version(),
//   - every input file the tasks read still hashes (through the store's stat cache) as recorded,
// and then the run still does every store check a full plan does: each task's entry checked
// against its manifest, the lock file matched against the task id/key list. Anything else --
// a change, a damaged or missing entry, a lock file that differs -- falls back to the full
// load. The cache's own text is checksummed; an unreadable cache is ignored, never an error.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "workflows/pipeline/plan.hpp"
#include "workflows/pipeline/stage_registry.hpp"

namespace wvbi::workflows::pipeline {

struct CachedPlan {
  struct StepRow {
    std::string name, kind;
    std::size_t tasks = 0;
  };
  std::string name;                    // the pipeline's name
  std::filesystem::path store_dir, lock_file;
  std::vector<StepRow> steps;          // in the order of Pipeline::steps
  std::vector<std::pair<std::string, std::string>> tasks;  // (id, key), in task order
};

// The fingerprint of the running program: executable and loaded shared objects (their stamps),
// every stage kind of `stages` with its code version.
std::string program_fingerprint(const StageRegistry& stages);

// Writes the cache of the plan of `p` (warnings only on failure: it only saves time).
void save_plan_cache(const Pipeline& p, const Plan& plan, const Store& store,
                     const StageRegistry& stages);

// The cached plan of the pipeline file `file`, if it is there and still valid (see above; the
// store checks of the tasks are the caller's). `store` must be the pipeline's store.
std::optional<CachedPlan> load_plan_cache(const std::filesystem::path& file, const Store& store,
                                          const StageRegistry& stages);

// The store directory a pipeline file names (its top-level `store:`, default .wvbi beside it),
// read without loading the pipeline; nullopt if the file cannot be read that simply.
std::optional<std::filesystem::path> pipeline_store_dir(const std::filesystem::path& file);

}  // namespace wvbi::workflows::pipeline
