// `wvbi vehicle VEHICLE.yaml [-o vehicle.h5] [--csv PREFIX]`: a vehicle through the `vehicle`
// Stage, then its DOFs, modes on the suspension and static wheel loads on stdout.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "commands.hpp"
#include "stage_command.hpp"
#include "workflows/stage.hpp"
#include "meshio/config_reader.hpp"
#include "wvbi/vehicle/vehicle_config.hpp"
#include "wvbi/vehicle/vehicle_h5.hpp"
#include "wvbi/vehicle/vehicle_report.hpp"

namespace wvbi::app {

namespace {

struct VehicleOptions {
  std::string config;
  std::string preset;
  std::string output = "vehicle.h5";
  std::string csv;
  bool list = false;
  bool force = false;
};

int run_vehicle(const workflows::pipeline::StageRegistry& stages, const VehicleOptions& o) {
  if (o.list) {
    for (const auto& name : vehicle::preset_names()) std::printf("%s\n", name.c_str());
    return 0;
  }
  if (o.config.empty() == o.preset.empty())
    throw std::runtime_error("vehicle: give a vehicle file or --preset NAME (not both)");
  const workflows::Stage* stage = stages.find("vehicle");
  if (!stage) throw std::runtime_error("the vehicle stage is not registered");
  YAML::Node doc;
  std::string file = o.config;
  if (!o.preset.empty()) {
    doc = YAML::Node(YAML::NodeType::Map);
    doc["preset"] = o.preset;
    file = "--preset";
  } else {
    doc = config::load_yaml_file(o.config);
    // The file is the vehicle block itself, or a mapping with a single `vehicle:` block.
    if (doc.IsMap() && doc.size() == 1 && doc["vehicle"] && doc["vehicle"].IsMap()) doc = doc["vehicle"];
  }
  Diagnostics diag;
  const std::filesystem::path base =
      o.config.empty() ? std::filesystem::current_path() : std::filesystem::absolute(o.config).parent_path();
  workflows::ParsedParams params = stage->parse(doc, file, base, diag);
  diag.log_warnings();
  diag.throw_if_errors();

  StandaloneRun run;
  run.output = o.output;
  run.force = o.force;
  if (!o.config.empty()) run.read_files.emplace_back(o.config);
  if (!o.csv.empty())
    for (const auto& p : vehicle::vehicle_csv_paths(o.csv)) run.extra_outputs.emplace_back(p);
  run_stage_standalone(*stage, params, run);
  // The report is made from the file just written: what is printed is what was stored.
  const vehicle::VehicleFile v = vehicle::read_vehicle_file(o.output);
  vehicle::print_vehicle_report(stdout, v);
  std::fflush(stdout);
  spdlog::info("vehicle: wrote {}", o.output);
  if (!o.csv.empty()) {
    const auto [modes, wheels] = vehicle::write_vehicle_csv(v, o.csv);
    spdlog::info("vehicle: wrote {} and {}", modes, wheels);
  }
  return 0;
}

}  // namespace

void add_vehicle_command(CLI::App& app, CommandSet& set) {
  auto opts = std::make_shared<VehicleOptions>();
  CLI::App* cmd = app.add_subcommand(
      "vehicle",
      "Assemble a vehicle on its suspension (paper Sect. 5.4, Table 1) from its YAML description\n"
      "(rigid bodies, wheel masses, springs/dashpots at attachment points, tyres, aerodynamics;\n"
      "keys in docs/vehicle.md) or a bundled preset, and print its DOFs, natural frequencies,\n"
      "mode shapes and static wheel loads.\n"
      "Output: HDF5 with M, C, K, gravity load, wheel contacts, wind-load map, aerodynamic data and\n"
      "modes (docs/formats.md); --csv adds PREFIX_modes.csv and PREFIX_wheels.csv.\n"
      "Examples:\n"
      "  wvbi vehicle --preset truck-13dof -o truck.h5 --csv truck\n"
      "  wvbi vehicle wvbi/vehicle/presets/van-2axle.yaml -o van.h5\n"
      "  wvbi vehicle --list-presets");
  cmd->add_option("config", opts->config, "Vehicle description (YAML)")->check(CLI::ExistingFile);
  cmd->add_option("--preset", opts->preset, "A bundled preset instead of a file (see --list-presets)");
  cmd->add_option("-o,--output", opts->output, "Output HDF5 file (default vehicle.h5)");
  cmd->add_option("--csv", opts->csv, "Also write PREFIX_modes.csv and PREFIX_wheels.csv");
  cmd->add_flag("--list-presets", opts->list, "List the bundled presets and exit");
  cmd->add_flag("--force", opts->force, "Replace output files even if they are read-only");
  cmd->callback([&set, opts] {
    set.selected = [stages = set.stages, opts] { return run_vehicle(*stages, *opts); };
  });
}

}  // namespace wvbi::app
