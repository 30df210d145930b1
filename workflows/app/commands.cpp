#include "commands.hpp"
#include "stage_command.hpp"

namespace wvbi::app {

void add_import_command(CLI::App&, CommandSet&);
void add_validate_command(CLI::App&, CommandSet&);
void add_run_command(CLI::App&, CommandSet&);
void add_dag_command(CLI::App&, CommandSet&);
void add_status_command(CLI::App&, CommandSet&);
void add_gc_command(CLI::App&, CommandSet&);
void add_verify_command(CLI::App&, CommandSet&);
void add_run_task_command(CLI::App&, CommandSet&);
void add_submit_command(CLI::App&, CommandSet&);
void add_wind_check_command(CLI::App&, CommandSet&);
void add_modal_command(CLI::App&, CommandSet&);
void add_vehicle_command(CLI::App&, CommandSet&);
void add_vehicle_wind_command(CLI::App&, CommandSet&);
void add_regress_command(CLI::App&, CommandSet&);
void add_export_command(CLI::App&, CommandSet&);

// Only subcommands that really work are listed.
const std::vector<CommandAdder>& command_adders() {
  static const std::vector<CommandAdder> adders = {
      add_import_command,
      add_validate_command,
      add_run_command,
      add_dag_command,
      add_status_command,
      add_gc_command,
      add_verify_command,
      add_run_task_command,
      add_submit_command,
      add_stage_commands,  // `wvbi <kind>` for every generic stage (stage_command.cpp)
      add_wind_check_command,
      add_modal_command,
      add_vehicle_command,
      add_vehicle_wind_command,
      add_regress_command,
      add_export_command,
  };
  return adders;
}

}  // namespace wvbi::app
