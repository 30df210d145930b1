#include "commands.hpp"
#include "workflows/pipeline/run.hpp"

namespace wvbi::app {

void add_run_task_command(CLI::App& app, CommandSet& set) {
  auto* cmd = app.add_subcommand(
      "run-task",
      "Run one task of a pipeline into its store (what each Slurm array element runs).\n"
      "The task is the INDEX-th expansion of STEP (0-based, in the order `wvbi status` lists\n"
      "them). Idempotent and atomic: a cached task returns at once, and several processes may\n"
      "run tasks of the same store concurrently. Its inputs must already be in the store.\n"
      "Does not write the lock file (`wvbi run` does, in a no-op pass).\n"
      "Example: wvbi run-task study.yaml --stage wind --index $SLURM_ARRAY_TASK_ID");
  auto file = std::make_shared<std::string>();
  auto step = std::make_shared<std::string>();
  auto index = std::make_shared<long long>(0);
  cmd->add_option("pipeline", *file, "The pipeline YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--stage", *step, "The step whose task to run")->required();
  // Signed, so that -1 is refused rather than wrapped to 2^64 - 1.
  cmd->add_option("--index", *index, "Index of the task within the step (0-based)")
      ->required()
      ->check(CLI::Range(0LL, 1LL << 40));
  cmd->callback([&set, file, step, index] {
    set.selected = [stages = set.stages, file, step, index] {
      return workflows::pipeline::run_single_task(*file, *step, static_cast<std::size_t>(*index),
                                                  *stages);
    };
  });
}

}  // namespace wvbi::app
