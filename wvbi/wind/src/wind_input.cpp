#include "wvbi/wind/wind_input.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace wvbi::wind {

std::optional<BtsPlacement> parse_bts_placement(config::ConfigReader& r) {
  if (!r.has("bts")) return std::nullopt;
  config::ConfigReader b = r.child("bts");
  BtsPlacement p;
  p.x_center_m = b.number("x_center_m");
  p.z_offset_m = b.number("z_offset_m", 0.0);
  if (const auto beta = b.optional_number("beta_deg", {0.0, 180.0, false, false})) p.beta_deg = *beta;
  b.finish();
  return p;
}

YAML::Node bts_placement_yaml(const BtsPlacement& p) {
  YAML::Node n(YAML::NodeType::Map);
  n["x_center_m"] = p.x_center_m;
  n["z_offset_m"] = p.z_offset_m;
  if (p.beta_deg) n["beta_deg"] = *p.beta_deg;
  return n;
}

WindFile read_wind_input(const std::string& path, const std::optional<BtsPlacement>& placement) {
  if (!looks_like_bts(path)) return read_wind_file(path);
  if (!placement)
    throw std::runtime_error(fmt::format(
        "'{}' is a TurbSim .bts file: give its placement on the bridge, bts: {{x_center_m: X}} "
        "(the deck x of the grid's lateral centre; optional beta_deg, z_offset_m), "
        "docs/interop.md", path));
  return bts_to_wind(read_bts(path), *placement, path);
}

}  // namespace wvbi::wind
