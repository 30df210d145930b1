#pragma once
// The wind field a consumer stage (buffeting, vbi) reads: a wind.h5 of the `wind` stage or a
// TurbSim .bts file, told apart by the file's content, both giving the same in-memory WindFile.
// A .bts needs its placement on the bridge, the `bts:` block of the consumer's configuration
// (docs/interop.md, docs/buffeting.md, docs/vbi.md).

#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "meshio/config_reader.hpp"
#include "meshio/input_ref.hpp"
#include "wvbi/wind/turbsim_bts.hpp"
#include "wvbi/wind/wind_h5.hpp"

namespace wvbi::wind {

// Reads the optional block `bts: {x_center_m, beta_deg, z_offset_m, z_m}` of `r` (x_center_m
// required in it; beta_deg absent: from the record's mean flow; z_m absent: the hub height).
// Errors go to r's diagnostics.
std::optional<BtsPlacement> parse_bts_placement(config::ConfigReader& r);
// Canonical form of the block (every default filled in), for the task key.
YAML::Node bts_placement_yaml(const BtsPlacement& p);
// For a `wind` that names a file (not a pipeline step): a .bts without `bts:`, or `bts:` with a
// file that is not a .bts, is an error located at the key (a step's file is checked when read).
void check_bts_placement(config::ConfigReader& r, const config::InputRef& wind,
                         const std::optional<BtsPlacement>& placement);

// wind.h5 (read_wind_file) or a .bts (read_bts + bts_to_wind with `placement`; without z_m, the
// grid row nearest to the file's hub height, TurbSim's reference height). Throws
// std::runtime_error naming the file if it is a .bts and no placement was given, or if a
// placement was given for a file that is not a .bts.
WindFile read_wind_input(const std::string& path, const std::optional<BtsPlacement>& placement);

}  // namespace wvbi::wind
