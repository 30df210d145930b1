// `wvbi <kind> CONFIG.yaml -o OUT`: the subcommand generated from a Stage, and the stand-alone
// runner every stage subcommand shares (stage_command.hpp).
#include "stage_command.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "meshio/atomic_file.hpp"
#include "meshio/build_info.hpp"
#include "meshio/config_reader.hpp"
#include "meshio/output_target.hpp"
#include "workflows/pipeline/stage_registry.hpp"

namespace wvbi::app {

void run_stage_standalone(const workflows::Stage& stage, const workflows::ParsedParams& params,
                          const StandaloneRun& run) {
  workflows::StageContext ctx;
  for (const auto& step : params.references) {
    const auto it = run.inputs.find(step);
    if (it == run.inputs.end())
      throw std::runtime_error(fmt::format(
          "{}: the parameters read the output of step '{}': run it in a pipeline, or pass "
          "--input {}=FILE",
          stage.kind(), step, step));
    ctx.inputs[step] = it->second;
  }
  // Nothing the command reads may be written over, and no two outputs may be the same file.
  std::vector<std::filesystem::path> read = params.input_files;
  read.insert(read.end(), run.read_files.begin(), run.read_files.end());
  for (const auto& [step, file] : ctx.inputs) read.push_back(file);
  check_output_target(run.output, read, run.force);
  for (const auto& extra : run.extra_outputs) {
    check_output_target(extra, read, run.force);
    if (std::filesystem::absolute(extra) == std::filesystem::absolute(run.output))
      throw std::runtime_error(
          fmt::format("'{}' is named both as the output and as an extra output", extra.string()));
  }
  AtomicFile out(run.output);  // the previous file stays whole until the new one is complete
  out.write_by_name();
  ctx.output = out.temp_path();
  ctx.seed = run.seed.value_or(0);
  // More threads than cores never helps (and each costs a workspace): clamp to the cores.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ctx.threads = run.threads > 0 ? std::min(run.threads, cores) : cores;
  ctx.provenance = {build_info().version, build_info().git_revision, {}};
  stage.run(params, ctx);
  out.commit();
}

namespace {

struct GenericOptions {
  std::string config;
  std::string output;
  int threads = 0;
  long long seed = -1;
  std::vector<std::string> inputs;  // STEP=FILE
  bool force = false;
  workflows::Stage::Extras extras;
};

int run_generic(const workflows::Stage& stage, const GenericOptions& o) {
  const std::string kind = stage.kind();
  YAML::Node doc = config::load_yaml_file(o.config);
  // The file is the block itself, or a mapping with a single `<kind>:` block.
  if (doc.IsMap() && doc.size() == 1 && doc[kind] && doc[kind].IsMap()) doc = doc[kind];
  Diagnostics diag;
  const std::filesystem::path base = std::filesystem::absolute(o.config).parent_path();
  const workflows::ParsedParams params = stage.parse(doc, o.config, base, diag);
  const bool own_seed = doc.IsMap() && doc["seed"];
  if (stage.uses_seed() && o.seed < 0 && !own_seed)
    diag.error({o.config, 0, 0},
               fmt::format("{}: no seed: set 'seed:' in the configuration or pass --seed", kind));
  StandaloneRun run;
  for (const auto& spec : o.inputs) {
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size()) {
      diag.error({"<command line>", 0, 0},
                 fmt::format("--input '{}': expected STEP=FILE", spec));
      continue;
    }
    run.inputs[spec.substr(0, eq)] = spec.substr(eq + 1);
  }
  diag.log_warnings();
  diag.throw_if_errors();

  if (o.seed >= 0 && own_seed)
    spdlog::warn("{}: --seed ignored: the configuration sets its own 'seed'", o.config);
  run.output = o.output;
  run.threads = o.threads;
  run.force = o.force;
  run.read_files.emplace_back(o.config);
  run.extra_outputs = stage.extra_outputs(o.output, o.extras);
  if (o.seed >= 0) run.seed = static_cast<std::uint64_t>(o.seed);
  run_stage_standalone(stage, params, run);
  spdlog::info("{}: wrote {}", kind, o.output);
  stage.after_standalone(run.output, o.extras);
  return 0;
}

void add_generic_command(CLI::App& app, CommandSet& set, const workflows::Stage& stage) {
  auto opts = std::make_shared<GenericOptions>();
  CLI::App* cmd = app.add_subcommand(stage.kind(), stage.help());
  cmd->add_option("config", opts->config,
                  fmt::format("Configuration (YAML): the {0} block, or a file with one '{0}:' "
                              "block",
                              stage.kind()))
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", opts->output,
                  fmt::format("Output file ({})", stage.output_extension()))
      ->required();
  cmd->add_option("-j,--threads", opts->threads,
                  "Threads (default and maximum: all cores); the result does not depend on it")
      ->check(CLI::Range(0, 1 << 20));
  if (!stage.csv_help().empty()) cmd->add_option("--csv", opts->extras.csv, stage.csv_help());
  if (!stage.plot_help().empty()) cmd->add_flag("--plot", opts->extras.plot, stage.plot_help());
  cmd->add_flag("--force", opts->force, "Replace output files even if they are read-only");
  if (stage.uses_seed())
    cmd->add_option("--seed", opts->seed, "Seed when the configuration has no 'seed' key")
        ->check(CLI::NonNegativeNumber);
  cmd->add_option("--input", opts->inputs,
                  "STEP=FILE: the file to read where the configuration refers to the output of "
                  "a pipeline step ({from: STEP}); repeatable");
  const workflows::Stage* s = &stage;
  cmd->callback([&set, opts, s] { set.selected = [opts, s] { return run_generic(*s, *opts); }; });
}

}  // namespace

void add_stage_commands(CLI::App& app, CommandSet& set) {
  for (const workflows::Stage* stage : set.stages->stages())
    if (stage->command() == workflows::Stage::Command::generic)
      add_generic_command(app, set, *stage);
}

}  // namespace wvbi::app
