#pragma once
// Internal stages of load_pipeline (loader.cpp reads, expand.cpp orders and expands).
#include "substitute.hpp"
#include "workflows/pipeline/pipeline.hpp"
#include "meshio/config_reader.hpp"

namespace wvbi::workflows::pipeline::detail {

// Parameters a step took from a `defaults:` block written in another file than the step:
// step name -> (parameter, that file). Diagnostics about them must name that file.
using ForeignKeys = std::map<std::string, std::vector<std::pair<std::string, std::string>>>;
// The origins of the top-level keys of `params` (with everything under them) that `foreign`
// lists; empty when the step's parameters are all written in the step's own file.
config::NodeOrigins origins_of(const YAML::Node& params,
                               const std::vector<std::pair<std::string, std::string>>& foreign);

// Resolves references and matrix variables, rejects cycles, and stores the steps in `p` in
// dependency order.
void order_steps(std::vector<Step>& steps, Pipeline& p, Diagnostics& diag, NodeArena& arena,
                 const ForeignKeys& foreign);
// Expands every step over its matrix axes and runs the stage's parse() on each task.
void expand_tasks(Pipeline& p, Diagnostics& diag, NodeArena& arena, const ForeignKeys& foreign,
                  std::size_t max_tasks);

}  // namespace wvbi::workflows::pipeline::detail
