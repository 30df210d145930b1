#pragma once
// The one interface every stage kind (modal, wind, ...) implements. A stage's own subcommand
// (`wvbi modal`, `wvbi wind`) and the pipeline engine both go through it: there is no second
// code path. New kinds plug in by adding a Stage (workflows/src/stages/<kind>_stage.cpp) and one
// line in builtin_stages.cpp; `wvbi <kind> CONFIG.yaml -o OUT` is then generated from it
// (docs/architecture.md, "Adding a stage"). This header depends on meshio only, never on physics.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <any>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "meshio/diagnostics.hpp"
#include "meshio/h5io.hpp"
#include "meshio/input_ref.hpp"

namespace wvbi::workflows {

// What parse() makes of a step's parameters.
struct ParsedParams {
  // Parameters with every default filled in, in a canonical form (keys sorted, numbers as the
  // stage reads them). Hashed into the task key, written to the lock file.
  YAML::Node canonical;
  // Names of the steps whose outputs this step reads ({from: STEP, ...} references).
  std::vector<std::string> references;
  // Input files that are not step outputs (e.g. a model .inp and its *INCLUDEs): their contents
  // are hashed into the task key so that editing them re-runs the task.
  std::vector<std::filesystem::path> input_files;
  // The stage's own typed configuration, ready for run().
  std::any config;
};

struct StageContext {
  std::filesystem::path output;  // the file the stage writes; the caller makes it atomic
  std::map<std::string, std::filesystem::path> inputs;  // referenced step -> its output file
  // Fan-in references ({from: STEP, over: VAR}): every output of STEP across VAR, in STEP's
  // task order (added for the pipeline engine; empty for stages that do not aggregate).
  std::map<std::string, std::vector<std::filesystem::path>> input_sets;
  std::uint64_t seed = 0;        // the pipeline's seed (stages derive their streams from it)
  int threads = 1;               // threads the stage may use; results must not depend on it
  h5::Provenance provenance;     // written to the root of every HDF5 output
};

// The file a `{from: FILE_OR_STEP}` parameter names: the file itself, or the output of the step
// (ctx.inputs, filled by the engine or by `--input STEP=FILE`). Empty if the parameter is not
// given. Throws naming `kind` and `key` if the step's output is not there.
inline std::filesystem::path resolve_input(const config::InputRef& ref, const StageContext& ctx,
                                           const std::string& kind, const std::string& key) {
  if (!ref.given()) return {};
  if (!ref.from_step) return ref.file;
  const auto it = ctx.inputs.find(ref.from);
  if (it == ctx.inputs.end())
    throw std::runtime_error(kind + ": " + key + ".from '" + ref.from +
                             "' is neither a file nor a step of this pipeline");
  return it->second;
}

// What a `{from: FILE_OR_STEP}` parameter makes the task depend on, for parse(): the step as a
// reference (once, however many parameters name it), or the file as an input file (hashed).
inline void add_input_ref(ParsedParams& out, const config::InputRef& ref) {
  if (ref.from_step &&
      std::find(out.references.begin(), out.references.end(), ref.from) == out.references.end())
    out.references.push_back(ref.from);
  if (!ref.file.empty()) out.input_files.push_back(ref.file);
}

// Concurrency: the pipeline engine calls run() of one Stage object from several
// threads at once (one task per worker thread, `wvbi run -j N`). A stage must therefore keep no
// mutable state, and must guard non-thread-safe library calls (e.g. FFTW planning:
// fftw_plan_* / fftw_destroy_plan) with a process-wide mutex.
class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string kind() const = 0;
  // Bumped whenever the stage's results change for the same parameters (invalidates caches).
  virtual std::string code_version() const = 0;
  // One line: what the stage computes and writes (`wvbi --help`, `wvbi status`).
  virtual std::string summary() const = 0;
  // `wvbi <kind> --help`: what it computes (with the paper's section), the input keys (and
  // where they are documented), the output (docs/formats.md), and an example command line.
  virtual std::string help() const { return summary(); }
  // Validates `params` (a mapping; `file` for messages): every error into `diag`, none thrown.
  // Relative paths are resolved against `base_dir` (the directory of the file they came from).
  virtual ParsedParams parse(const YAML::Node& params, const std::string& file,
                             const std::filesystem::path& base_dir, Diagnostics& diag) const = 0;
  virtual void run(const ParsedParams& params, const StageContext& ctx) const = 0;

  // Added for the pipeline engine (defaults fit every HDF5-writing stage):
  // The extension of the file run() writes at ctx.output (the store names it output<ext>).
  virtual std::string output_extension() const { return ".h5"; }
  // Whether results depend on the pipeline seed; if not, changing the seed does not re-run it.
  virtual bool uses_seed() const { return true; }

  // How `wvbi <kind>` runs this stage outside a pipeline.
  enum class Command {
    // The shared runner (workflows/app/stage_command.cpp) generates
    // `wvbi <kind> CONFIG.yaml -o OUT [-j N] [--seed S] [--input STEP=FILE]...`.
    generic,
    // The stage has its own subcommand (workflows/app/cmd_<kind>.cpp) with options that do not
    // fit CONFIG.yaml (e.g. modal's --fmax); it still runs through parse() and run(), by
    // app::run_stage_standalone().
    custom,
    // Pipelines only (e.g. test kinds).
    none,
  };
  virtual Command command() const { return Command::generic; }

  // What a stand-alone run adds beside its output (only the command line calls these; a
  // pipeline keeps its outputs in the store): a summary on stdout, and on request CSV summaries
  // or SVG plots. The adapter calls the area's formatters and writes through meshio's
  // AtomicFile, like every writer.
  struct Extras {
    std::string csv;    // the --csv value (a file or a prefix, as csv_help() says); empty: none
    bool plot = false;  // --plot
  };
  // The help of `--csv` and `--plot`; empty (the default): the option is not offered.
  virtual std::string csv_help() const { return {}; }
  virtual std::string plot_help() const { return {}; }
  // The files after_standalone() will write beside `output` for `extras` (checked before the
  // run starts).
  virtual std::vector<std::filesystem::path> extra_outputs(const std::filesystem::path& /*output*/,
                                                           const Extras& /*extras*/) const {
    return {};
  }
  // Called after `output` is published; prints the summary, writes the extras.
  virtual void after_standalone(const std::filesystem::path& /*output*/,
                                const Extras& /*extras*/) const {}
};

}  // namespace wvbi::workflows
