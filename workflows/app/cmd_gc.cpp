#include "commands.hpp"
#include "workflows/pipeline/run.hpp"

namespace wvbi::app {

void add_gc_command(CLI::App& app, CommandSet& set) {
  auto* cmd = app.add_subcommand(
      "gc",
      "Remove store entries that neither the pipeline (as it is now) nor its lock file refer to,\n"
      "and the temporaries wvbi itself left behind when a run was interrupted (its own staging\n"
      "names only; other files are never touched). While a run of the same store is live, only\n"
      "the temporaries of processes of this host that have ended are removed.\n"
      "Example: wvbi gc study.yaml --dry-run");
  auto file = std::make_shared<std::string>();
  auto dry = std::make_shared<bool>(false);
  cmd->add_option("pipeline", *file, "The pipeline YAML file")->required()->check(CLI::ExistingFile);
  cmd->add_flag("-n,--dry-run", *dry, "Only list what would be removed, one path a line");
  cmd->callback([&set, file, dry] {
    set.selected = [stages = set.stages, file, dry] {
      return workflows::pipeline::collect_garbage(*file, *dry,
                                                  *stages);
    };
  });
}

}  // namespace wvbi::app
