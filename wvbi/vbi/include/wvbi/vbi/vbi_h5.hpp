#pragma once
// run.h5 of the `vbi` stage (docs/formats.md, "VBI run (HDF5)") and its CSV summary: one writer,
// one reader; the schema version is checked on read; nothing non-finite is written.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "meshio/h5io.hpp"
#include "wvbi/vbi/risk.hpp"
#include "wvbi/vbi/vbi_result.hpp"

namespace wvbi::vbi {

inline const h5::Schema kVbiSchema{"wvbi.vbi", 1};  // root attributes schema, schema_version

struct VehicleInfo {
  std::string name, lane;
  double speed_mps = 0, entry_time_s = 0;
  std::vector<std::string> dof_names, wheel_names;
};

struct VbiOutput {
  RunResult run;
  std::vector<RiskHistory> risk;        // one per vehicle
  std::vector<VehicleInfo> vehicles;    // one per vehicle
  std::vector<std::int64_t> monitor_node_ids;
  std::string scheme = "coupled";
  double mu_c = 0.7;
  std::string config_yaml;              // the canonical configuration
  // Which wind field the run used (copied from the wind file's `beta_deg` and `record`), so that
  // a study can group its runs by angle and record (aggregate stage); absent without wind.
  std::optional<double> wind_beta_deg;
  std::optional<std::int64_t> wind_record;
};

// Throws std::runtime_error naming the file and dataset if a value is not finite or a write fails.
void write_vbi_file(const std::string& path, const VbiOutput& out, const h5::Provenance& provenance);
VbiOutput read_vbi_file(const std::string& path);

// One row per vehicle: peaks of η_o, η_s, η_y with their time and position, lift-off and
// accident flags (docs/formats.md, "VBI summary (CSV)").
std::string format_vbi_summary_csv(const VbiOutput& out);

// The table `wvbi vbi` prints: each vehicle's peak ratios while on the deck, with flags.
std::string format_vbi_peak_table(const VbiOutput& out);

}  // namespace wvbi::vbi
