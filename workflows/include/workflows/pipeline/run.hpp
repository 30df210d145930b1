#pragma once
// What the pipeline subcommands do (workflows/app/cmd_*.cpp only parse options and call these).
// Each returns the process exit code and prints to stdout (tables) and stderr (progress, errors).

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "workflows/pipeline/stage_registry.hpp"

namespace wvbi::workflows::pipeline {

struct RunRequest {
  std::filesystem::path pipeline;
  int jobs = 0;
  bool keep_going = false;
  bool dry_run = false;
  bool locked = false;
  bool mpi = false;
  bool progress = true;
  std::set<std::string> force_steps;
};

// `wvbi validate`: 0 if the file is valid (warnings allowed).
int validate_pipeline(const std::filesystem::path& file, const StageRegistry& stages);
// `wvbi run`.
int run_pipeline(const RunRequest& req, const StageRegistry& stages);
// `wvbi run-task`: one task (by step and index within the step); idempotent and atomic.
int run_single_task(const std::filesystem::path& file, const std::string& step, std::size_t index,
                    const StageRegistry& stages);
// `wvbi status`.
// With `paths`, done tasks show their output file (hash-verified) instead of the key.
int print_status(const std::filesystem::path& file, const StageRegistry& stages,
                 bool paths = false);
// `wvbi gc`: removes store entries referenced neither by the pipeline nor by its lock file.
int collect_garbage(const std::filesystem::path& file, bool dry_run, const StageRegistry& stages);

// `wvbi verify`: re-hashes every store entry (like `git fsck`); 1 if any is damaged or the lock
// file disagrees with the store.
int verify_store(const std::filesystem::path& file, const StageRegistry& stages, int jobs = 0);

struct DagRequest {
  std::filesystem::path pipeline;
  bool tasks = false;    // one node per task instead of per step
  bool mermaid = false;  // for stdout
  std::vector<std::filesystem::path> outputs;  // .dot/.gv -> DOT, .mmd/.md -> Mermaid
};
int write_dag(const DagRequest& req, const StageRegistry& stages);

struct SubmitRequest {
  std::filesystem::path pipeline;
  std::vector<std::string> sbatch_args;  // passed to every sbatch
  std::filesystem::path wvbi_exe;        // what the jobs run
  bool dry_run = false;                  // print the sbatch commands only
};
int submit_slurm(const SubmitRequest& req, const StageRegistry& stages);

}  // namespace wvbi::workflows::pipeline
