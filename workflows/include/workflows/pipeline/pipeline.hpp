#pragma once
// A pipeline file, read, validated and expanded into tasks (docs/pipeline.md).
// load_pipeline() checks the whole file before any work is done and reports every problem as
// `file:line:col: error: ...`: unknown keys (did you mean), types and ranges (through each
// stage's parse()), unknown kinds, missing references, cycles, undefined matrix variables.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "meshio/diagnostics.hpp"
#include "workflows/pipeline/matrix.hpp"
#include "workflows/pipeline/stage_registry.hpp"
#include "workflows/stage.hpp"

namespace wvbi::workflows::pipeline {

struct Step {
  std::string name;
  std::string kind;
  const Stage* stage = nullptr;
  std::string file;                // the file the step was written in (pipeline or fragment)
  std::filesystem::path base_dir;  // relative paths in its parameters resolve against this
  SourceLocation where;
  YAML::Node params;               // defaults merged in, `kind` removed, $vars not substituted
  std::vector<std::string> references;    // steps named by {from: STEP} (sorted, unique)
  std::set<std::string> direct_variables;  // $vars written in its own parameters
  std::set<std::string> variables;         // direct ones and those of the steps it references
  std::vector<std::size_t> axes;           // matrix axes it is expanded over (sorted)
  // Fan-in references {from: STEP, over: [VARS]}: referenced step -> the axes it gathers over.
  std::map<std::string, std::set<std::size_t>> fan_in;
  std::vector<std::size_t> tasks;          // indices into Pipeline::tasks, in expansion order
};

struct Task {
  std::string id;      // "wind[beta_deg=20,record=0]", or the step name for a single task
  std::size_t step = 0;
  std::size_t index = 0;  // position within its step (the Slurm array index)
  std::vector<std::size_t> axis_index;  // per matrix axis; only the step's axes are meaningful
  std::map<std::string, std::string> assignment;  // variable -> value label
  YAML::Node params;   // after substitution (what the stage's parse() saw)
  ParsedParams parsed;
  std::map<std::string, std::size_t> inputs;  // referenced step -> its task this one reads
  std::map<std::string, std::vector<std::size_t>> input_sets;  // fan-in step -> its tasks read
  std::vector<std::size_t> deps;              // the same task indices, sorted
};

struct Pipeline {
  std::string name;
  std::filesystem::path file;       // absolute path of the pipeline file
  std::uint64_t seed = 0;
  std::filesystem::path store_dir;  // absolute
  std::filesystem::path lock_file;  // <pipeline stem>.lock beside the pipeline
  Matrix matrix;
  std::vector<Step> steps;          // in dependency order (a step after what it references)
  std::vector<Task> tasks;          // grouped by step, in step order
  std::map<std::string, std::size_t> step_index;
  // Every file it was read from (includes, then the file itself): absolute path, SHA-256 of the
  // bytes parsed.
  std::vector<std::pair<std::filesystem::path, std::string>> sources;

  const Step& step_of(const Task& t) const { return steps[t.step]; }
};

// The most tasks a pipeline may expand to. Within it, the expansion also refuses, before it
// allocates them, more tasks than the memory available can hold (each task keeps its own
// parameters: about 50 KB for a crossing of the skew study).
inline constexpr std::size_t kMaxPipelineTasks = 1000000;

// Reads and validates `file`; every error and warning goes into `diag`. The returned pipeline is
// only meaningful when !diag.has_errors(). `max_tasks` lowers the task limit (the fuzz harness
// keeps each input's work bounded with it).
Pipeline load_pipeline(const std::filesystem::path& file, const StageRegistry& stages,
                       Diagnostics& diag, std::size_t max_tasks = kMaxPipelineTasks);

// load_pipeline + throw SourceError if there were errors; warnings are logged.
Pipeline load_pipeline_or_throw(const std::filesystem::path& file, const StageRegistry& stages);

}  // namespace wvbi::workflows::pipeline
