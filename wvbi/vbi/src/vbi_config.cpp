// Parsing of the `vbi` stage's YAML block (keys in docs/vbi.md).
#include "wvbi/vbi/vbi_config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "meshio/config_reader.hpp"
#include "meshio/input_ref.hpp"
#include "wvbi/aero/aero_config.hpp"
#include "wvbi/buffeting/buffeting_config.hpp"  // parse_modal_damping
#include "wvbi/wind/wind_input.hpp"

namespace wvbi::vbi {

namespace {

using config::ConfigReader;



}  // namespace

VbiConfig parse_vbi_config(const YAML::Node& node, const std::string& file, const std::filesystem::path& base_dir,
                           Diagnostics& diag) {
  VbiConfig c;
  ConfigReader r(node, file, diag, "vbi");
  config::parse_input_ref(r, "modes", base_dir, c.modes, true);
  config::parse_input_ref(r, "wind", base_dir, c.wind, false);
  c.bts = wind::parse_bts_placement(r);
  wind::check_bts_placement(r, c.wind, c.bts);
  c.deck_wind = r.boolean("deck_wind", true);
  c.vehicle_wind = r.boolean("vehicle_wind", true);
  const bool has_aero = r.has("aero"), has_coeff = r.has("coefficients");
  if (has_aero && has_coeff) r.error("coefficients", "give either aero: {from: ...} or coefficients: {...}, not both");
  if (has_aero) config::parse_input_ref(r, "aero", base_dir, c.aero, true);
  if (has_coeff) {
    c.coefficients = aero::parse_constant_coefficients(r);
  }
  c.deck_set = r.string("deck_set", "");
  if (c.wind.given() && c.deck_wind) {
    if (!has_aero && !has_coeff)
      r.error("", "deck_wind needs the deck coefficients: give aero: {from: AERO_STEP_OR_FILE} or coefficients: "
                  "{B_m, D_m, CD, CL, CM, dCD_per_rad, dCL_per_rad, dCM_per_rad} (or deck_wind: false)");
    if (c.deck_set.empty()) r.error("deck_set", "deck_wind needs deck_set: the node set the deck wind acts on");
  }
  c.air_density_kg_m3 = r.number("air_density_kg_m3", 1.225, config::positive());
  c.force_scale = r.number("force_scale", 1.0, config::non_negative());
  c.ramp_s = r.number("ramp_s", 0.0, config::non_negative());
  c.self_excited = r.boolean("self_excited", true);
  c.damping_ratio = buffeting::parse_modal_damping(r, 0.01);
  c.dt_s = r.number("dt_s", 0.01, config::positive());
  c.scheme = r.choice("scheme", {"coupled", "staggered"}, "coupled");
  c.end_time_s = r.optional_number("end_time_s", config::positive());
  c.approach_length_m = r.number("approach_length_m", 0.0, config::non_negative());
  c.bridge_start = r.choice("bridge_start", {"static", "rest"}, "static");
  c.mu_c = r.number("mu_c", 0.7, config::positive());

  std::set<std::string> lane_names;
  if (!r.has("lanes")) r.error("lanes", "missing: give lanes: [{name, deck_set, eccentricity_m, road: {from}}]");
  else {
    const YAML::Node lanes = r.raw("lanes");
    if (!lanes.IsSequence() || lanes.size() == 0) r.error("lanes", "expected a non-empty list of lanes");
    else
      for (const YAML::Node& ln : lanes) {
        ConfigReader l(ln, file, diag, "lane");
        LaneConfig lc;
        lc.name = l.string("name");
        lc.deck_set = l.string("deck_set");
        lc.eccentricity_m = l.number("eccentricity_m", 0.0);
        config::parse_input_ref(l, "road", base_dir, lc.road, false);
        l.finish();
        if (!lane_names.insert(lc.name).second) l.error("name", fmt::format("lane '{}' is defined twice", lc.name));
        c.lanes.push_back(lc);
      }
  }
  if (!r.has("vehicles")) r.error("vehicles", "missing: give vehicles: [{vehicle: {from}, lane, speed_kmh}]");
  else {
    const YAML::Node vs = r.raw("vehicles");
    if (!vs.IsSequence() || vs.size() == 0) r.error("vehicles", "expected a non-empty list of vehicles");
    else
      for (const YAML::Node& vn : vs) {
        ConfigReader v(vn, file, diag, "vehicle");
        VehicleConfig vc;
        config::parse_input_ref(v, "vehicle", base_dir, vc.vehicle, true);
        vc.lane = v.string("lane");
        vc.speed_kmh = v.number("speed_kmh");
        if (vc.speed_kmh == 0) v.error("speed_kmh", "a vehicle needs a non-zero speed (signed: > 0 towards +x)");
        vc.entry_time_s = v.number("entry_time_s", 0.0, config::non_negative());
        if (!vc.lane.empty() && !lane_names.count(vc.lane))
          v.error("lane", fmt::format("no lane named '{}'", vc.lane));
        v.finish();
        c.vehicles.push_back(vc);
      }
  }
  if (r.has("monitor_nodes"))
    for (long long id : r.integers("monitor_nodes")) c.monitor_nodes.push_back(id);
  r.finish();
  return c;
}

YAML::Node canonical_yaml(const VbiConfig& c) {
  YAML::Node n(YAML::NodeType::Map);
  n["modes"] = config::input_ref_yaml(c.modes);
  if (c.wind.given()) n["wind"] = config::input_ref_yaml(c.wind);
  if (c.bts) n["bts"] = wind::bts_placement_yaml(*c.bts);
  if (c.aero.given()) n["aero"] = config::input_ref_yaml(c.aero);
  if (c.coefficients) {
    n["coefficients"] = aero::constant_coefficients_yaml(*c.coefficients);
  }
  n["air_density_kg_m3"] = c.air_density_kg_m3;
  n["approach_length_m"] = c.approach_length_m;
  n["bridge_start"] = c.bridge_start;
  if (c.damping_ratio.size() == 1)
    n["damping_ratio"] = c.damping_ratio[0];
  else
    n["damping_ratio"] = c.damping_ratio;
  n["deck_set"] = c.deck_set;
  n["deck_wind"] = c.deck_wind;
  n["dt_s"] = c.dt_s;
  if (c.end_time_s) n["end_time_s"] = *c.end_time_s;
  n["force_scale"] = c.force_scale;
  YAML::Node lanes(YAML::NodeType::Sequence);
  for (const LaneConfig& l : c.lanes) {
    YAML::Node m(YAML::NodeType::Map);
    m["deck_set"] = l.deck_set;
    m["eccentricity_m"] = l.eccentricity_m;
    m["name"] = l.name;
    if (l.road.given()) m["road"] = config::input_ref_yaml(l.road);
    lanes.push_back(m);
  }
  n["lanes"] = lanes;
  YAML::Node mon(YAML::NodeType::Sequence);
  for (auto id : c.monitor_nodes) mon.push_back(id);
  n["monitor_nodes"] = mon;
  n["mu_c"] = c.mu_c;
  n["ramp_s"] = c.ramp_s;
  n["scheme"] = c.scheme;
  n["self_excited"] = c.self_excited;
  YAML::Node vs(YAML::NodeType::Sequence);
  for (const VehicleConfig& v : c.vehicles) {
    YAML::Node m(YAML::NodeType::Map);
    m["entry_time_s"] = v.entry_time_s;
    m["lane"] = v.lane;
    m["speed_kmh"] = v.speed_kmh;
    m["vehicle"] = config::input_ref_yaml(v.vehicle);
    vs.push_back(m);
  }
  n["vehicles"] = vs;
  n["vehicle_wind"] = c.vehicle_wind;
  return n;
}

}  // namespace wvbi::vbi
