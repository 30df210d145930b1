#pragma once
// The typed configuration of the `vbi` stage (`wvbi vbi CONFIG.yaml -o run.h5`, pipeline
// `kind: vbi`), read from one YAML mapping. Keys: docs/vbi.md, "Configuration keys".

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "meshio/diagnostics.hpp"
#include "wvbi/aero/deck_coefficients.hpp"
#include "meshio/input_ref.hpp"
#include "wvbi/wind/turbsim_bts.hpp"

namespace wvbi::vbi {

// An input given as {from: FILE_OR_STEP}: a file (resolved path) or a pipeline step's output.
using InputRef = config::InputRef;  // meshio/input_ref.hpp

struct LaneConfig {
  std::string name;
  std::string deck_set;          // node set of the girder the lane runs on
  double eccentricity_m = 0;     // y_lane − y_centroid, + towards +y
  InputRef road;                 // road.h5 with the two wheel lines; absent: smooth road
};

struct VehicleConfig {
  InputRef vehicle;              // vehicle.h5
  std::string lane;
  double speed_kmh = 0;          // signed: > 0 towards +x
  double entry_time_s = 0;
};

struct VbiConfig {
  InputRef modes, wind, aero;
  // Where a TurbSim .bts `wind` file lies on the deck (`bts:` block; docs/interop.md).
  std::optional<wind::BtsPlacement> bts;
  std::optional<aero::DeckCoefficients> coefficients;
  std::string deck_set;          // the deck wind's node line (required with wind)
  bool deck_wind = true;         // deck wind forces of `buffeting` (Eq. 18-20) on the bridge
  bool vehicle_wind = true;      // wind forces on the vehicles (Eq. 1-4)
  double air_density_kg_m3 = 1.225, force_scale = 1.0, ramp_s = 0.0;
  bool self_excited = true;
  std::vector<double> damping_ratio{0.01};  // one value, or one per mode
  double dt_s = 0.01;
  std::string scheme = "coupled";  // coupled | staggered
  std::optional<double> end_time_s;
  double approach_length_m = 0;
  std::string bridge_start = "static";  // static | rest
  double mu_c = 0.7;
  std::vector<LaneConfig> lanes;
  std::vector<VehicleConfig> vehicles;
  std::vector<std::int64_t> monitor_nodes;
};

VbiConfig parse_vbi_config(const YAML::Node& node, const std::string& file, const std::filesystem::path& base_dir,
                           Diagnostics& diag);
YAML::Node canonical_yaml(const VbiConfig& c);

}  // namespace wvbi::vbi
