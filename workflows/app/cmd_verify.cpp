#include "commands.hpp"
#include "workflows/pipeline/run.hpp"

namespace wvbi::app {

void add_verify_command(CLI::App& app, CommandSet& set) {
  auto* cmd = app.add_subcommand(
      "verify",
      "Re-hash every entry of a pipeline's store against its manifest (like `git fsck`) and check\n"
      "that the lock file records the outputs the store holds. Lists every damaged entry with the\n"
      "tasks it belongs to; exit status 1 if there is any. `wvbi run` recomputes damaged entries.\n"
      "Example: wvbi verify study.yaml");
  auto file = std::make_shared<std::string>();
  auto jobs = std::make_shared<int>(0);
  cmd->add_option("pipeline", *file, "The pipeline YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_option("-j,--jobs", *jobs, "Files hashed at once (default: every core)")
      ->check(CLI::Range(1, 4096));
  cmd->callback([&set, file, jobs] {
    set.selected = [stages = set.stages, file, jobs] {
      return workflows::pipeline::verify_store(*file, *stages, *jobs);
    };
  });
}

}  // namespace wvbi::app
