#include "wvbi/wind/wind_input.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <stdexcept>

namespace wvbi::wind {

namespace {

std::string missing_placement(const std::string& path) {
  return fmt::format(
      "'{}' is a TurbSim .bts file: give its placement on the bridge, bts: {{x_center_m: X}} "
      "(the deck x of the grid's lateral centre; optional beta_deg, z_offset_m, z_m), "
      "docs/interop.md", path);
}
std::string needless_placement(const std::string& path) {
  return fmt::format("bts: places a TurbSim .bts wind file on the deck, but '{}' is not a .bts "
                     "file (a wind.h5 carries its own points): remove the bts: block", path);
}

}  // namespace

std::optional<BtsPlacement> parse_bts_placement(config::ConfigReader& r) {
  if (!r.has("bts")) return std::nullopt;
  config::ConfigReader b = r.child("bts");
  BtsPlacement p;
  p.x_center_m = b.number("x_center_m");
  p.z_offset_m = b.number("z_offset_m", 0.0);
  if (const auto beta = b.optional_number("beta_deg", {0.0, 180.0, false, false})) p.beta_deg = *beta;
  p.z_m = b.optional_number("z_m");
  b.finish();
  return p;
}

YAML::Node bts_placement_yaml(const BtsPlacement& p) {
  YAML::Node n(YAML::NodeType::Map);
  n["x_center_m"] = p.x_center_m;
  n["z_offset_m"] = p.z_offset_m;
  if (p.beta_deg) n["beta_deg"] = *p.beta_deg;
  if (p.z_m) n["z_m"] = *p.z_m;
  return n;
}

void check_bts_placement(config::ConfigReader& r, const config::InputRef& wind,
                         const std::optional<BtsPlacement>& placement) {
  if (placement && !wind.given()) {
    r.error("bts", "bts: places a TurbSim .bts wind file on the deck, but there is no wind: "
                   "{from: FILE.bts}");
    return;
  }
  if (wind.file.empty()) return;
  const bool bts = looks_like_bts(wind.file.string());
  if (bts && !placement) r.error("wind", missing_placement(wind.file.string()));
  if (!bts && placement) r.error("bts", needless_placement(wind.file.string()));
}

WindFile read_wind_input(const std::string& path, const std::optional<BtsPlacement>& placement) {
  if (!looks_like_bts(path)) {
    if (placement) throw std::runtime_error(needless_placement(path));
    return read_wind_file(path);
  }
  if (!placement) throw std::runtime_error(missing_placement(path));
  const BtsFile b = read_bts(path);
  BtsPlacement at = *placement;
  // The consumers take one line of points along the deck: a grid of several rows gives the row
  // at the hub height unless z_m says which.
  if (!at.z_m && b.nz > 1) at.z_m = b.hub_height_m + at.z_offset_m;
  WindFile w = bts_to_wind(b, at, path);
  spdlog::info("{}: TurbSim grid of {} x {} points, {} steps of {:g} s; deck wind line: {} points "
               "at z = {:g} m, x = {:g} ... {:g} m, beta = {:g} deg",
               path, b.ny, b.nz, b.steps(), b.dt_s, w.x.size(), w.z(0), w.x.minCoeff(),
               w.x.maxCoeff(), w.config.beta_deg);
  return w;
}

}  // namespace wvbi::wind
