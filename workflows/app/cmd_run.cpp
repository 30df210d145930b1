#include "commands.hpp"
#include "meshio/logging.hpp"
#include "workflows/pipeline/run.hpp"

namespace wvbi::app {

void add_run_command(CLI::App& app, CommandSet& set) {
  auto* cmd = app.add_subcommand(
      "run",
      "Run a pipeline: validate it, then run every task whose result is not in the store.\n"
      "Tasks are cached by a hash of their kind, code version, parameters, input files and\n"
      "inputs; a re-run only runs what changed, and an interrupted run (even kill -9) resumes\n"
      "with the unfinished tasks. Outputs go to the store (default .wvbi/ beside the file);\n"
      "PIPELINE.lock beside the file records what produced each of them.\n"
      "Examples:\n"
      "  wvbi run study.yaml                 all cores\n"
      "  wvbi run study.yaml --dry-run       what would run and why\n"
      "  wvbi run study.yaml -j 4 --keep-going --force wind\n"
      "  wvbi run study.yaml --locked        refuse anything that differs from study.lock\n"
      "  mpirun -np 8 wvbi run study.yaml --mpi");
  auto req = std::make_shared<workflows::pipeline::RunRequest>();
  auto file = std::make_shared<std::string>();
  auto force = std::make_shared<std::vector<std::string>>();
  cmd->add_option("pipeline", *file, "The pipeline YAML file (docs/pipeline.md)")
      ->required()
      ->check(CLI::ExistingFile);
  // More workers than tasks or than 4096 never helps; the executor also clamps to the tasks.
  cmd->add_option("-j,--jobs", req->jobs, "Tasks run at once (default: every core; 1 ... 4096)")
      ->check(CLI::Range(0, 4096));
  cmd->add_flag("-k,--keep-going", req->keep_going,
                "After a failure, still run the tasks that do not depend on it");
  cmd->add_flag("-n,--dry-run", req->dry_run,
                "Only say what would run and why (new, changed parameter/code/input, cached)");
  cmd->add_option("--force", *force, "Re-run every task of STEP even if cached (repeatable)");
  cmd->add_flag("--locked", req->locked,
                "Refuse to run if any task's key differs from the lock file");
  cmd->add_flag("--mpi", req->mpi,
                "Distribute tasks over MPI ranks (start with mpirun; rank 0 schedules)");
  cmd->callback([&set, req, file, force] {
    set.selected = [stages = set.stages, req, file, force] {
      req->pipeline = *file;
      req->force_steps = {force->begin(), force->end()};
      req->progress = logging::chatty();
      return workflows::pipeline::run_pipeline(*req, *stages);
    };
  });
}

}  // namespace wvbi::app
