#pragma once
// The typed configuration of the `buffeting` stage (bridge response to a skew wind field without
// vehicles, paper Sect. 4 and 5.3), read from one YAML mapping by `wvbi buffeting` and by a
// pipeline step `kind: buffeting`. Keys: docs/buffeting.md.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "meshio/config_reader.hpp"
#include "meshio/diagnostics.hpp"
#include "wvbi/aero/deck_coefficients.hpp"
#include "wvbi/buffeting/deck_wind_loads.hpp"
#include "meshio/input_ref.hpp"
#include "wvbi/wind/turbsim_bts.hpp"

namespace wvbi::buffeting {

// An input given as {from: FILE_OR_STEP}: a file (resolved path) or a pipeline step's output.
using InputRef = config::InputRef;  // meshio/input_ref.hpp

struct BuffetingConfig {
  InputRef modes, wind, aero;  // aero.from empty: constant `coefficients` given inline
  // Where a TurbSim .bts `wind` file lies on the deck (`bts:` block; docs/interop.md).
  std::optional<wind::BtsPlacement> bts;
  std::optional<aero::DeckCoefficients> coefficients;
  std::string deck_set;        // node set of the modal basis the wind acts on
  std::vector<double> damping_ratio{0.01};  // one value, or one per mode
  DeckForceOptions forces;     // density, scale, ramp, self-excited (buffeting from `response`)
  std::string response = "dynamic";  // "dynamic" | "quasi-static" (mean forces, static solve)
  std::vector<std::string> monitor_sets;
  std::vector<std::int64_t> monitor_nodes;
  std::string envelope_set;    // default: deck_set
  std::optional<double> statistics_from_s;  // default: the end of the ramp
  // Where keys checked only against the inputs at run time were written ("deck_set",
  // "damping_ratio", "monitor", "envelope_set", "statistics_from_s"; "" = the block), so that
  // those errors are located too.
  std::map<std::string, SourceLocation> where;
  SourceLocation located(const std::string& key) const {
    const auto it = where.find(key);
    return it != where.end() ? it->second : (where.count("") ? where.at("") : SourceLocation{});
  }
};

// Every problem goes to `diag` with file:line:col; nothing is thrown. Relative paths resolve
// against `base_dir`.
BuffetingConfig parse_buffeting_config(const YAML::Node& node, const std::string& file,
                                       const std::filesystem::path& base_dir, Diagnostics& diag);

// Canonical YAML (defaults filled in, keys sorted): hashed by the pipeline, stored in the output.
YAML::Node canonical_yaml(const BuffetingConfig& c);

// `damping_ratio`: one modal damping ratio for every mode, or a list with one per mode, each in
// [0, 1). Absent: {fallback}. Errors go to the reader's diagnostics.
std::vector<double> parse_modal_damping(config::ConfigReader& r, double fallback);

// The ratio of each of `modes` modes from what parse_modal_damping() gave; throws
// std::invalid_argument (the caller adds the key's location) if a list has another length.
Eigen::VectorXd modal_damping(const std::vector<double>& ratios, Eigen::Index modes);

}  // namespace wvbi::buffeting
