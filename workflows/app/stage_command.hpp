#pragma once
// The one stand-alone runner of a Stage: `wvbi <kind> ...` outside a pipeline. Every stage's
// subcommand goes through it, generated ones (Stage::Command::generic, add_stage_commands) and
// custom ones (e.g. cmd_modal.cpp) alike, so that they behave the same: the stage's parse() and
// run() as in a pipeline; the output (and every extra file) checked before any work starts
// (meshio/output_target.hpp) and published atomically only on success (meshio/atomic_file.hpp).

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "workflows/stage.hpp"

namespace wvbi::app {

struct StandaloneRun {
  std::filesystem::path output;
  int threads = 0;                       // 0: every core; more than the cores are clamped
  bool force = false;                    // --force: replace read-only outputs
  // Other files the command will write after the run (--csv, plots): checked up front too.
  std::vector<std::filesystem::path> extra_outputs;
  // Files the command read besides params.input_files (the configuration): never overwritten.
  std::vector<std::filesystem::path> read_files;
  std::optional<std::uint64_t> seed;     // the pipeline seed a stand-alone run stands in for
  // The files standing in for the outputs of the steps the parameters refer to ({from: STEP}).
  std::map<std::string, std::filesystem::path> inputs;
};

// Runs `stage` on already parsed parameters; throws (leaving nothing at run.output) on failure.
void run_stage_standalone(const workflows::Stage& stage, const workflows::ParsedParams& params,
                          const StandaloneRun& run);

// Adds `wvbi <kind> CONFIG.yaml -o OUT [-j N] [--seed S] [--input STEP=FILE]...` for every stage
// of set.stages whose command() is generic, with the stage's help() as its description.
void add_stage_commands(CLI::App& app, CommandSet& set);

}  // namespace wvbi::app
