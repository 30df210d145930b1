// Parsing of the `buffeting` stage's YAML block (keys in docs/buffeting.md).
#include "wvbi/buffeting/buffeting_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "meshio/config_reader.hpp"
#include "meshio/input_ref.hpp"
#include "wvbi/aero/aero_config.hpp"
#include "wvbi/wind/wind_input.hpp"

namespace wvbi::buffeting {

using config::ConfigReader;

BuffetingConfig parse_buffeting_config(const YAML::Node& node, const std::string& file,
                                       const std::filesystem::path& base_dir, Diagnostics& diag) {
  BuffetingConfig c;
  ConfigReader r(node, file, diag, "buffeting");
  config::parse_input_ref(r, "modes", base_dir, c.modes, true);
  config::parse_input_ref(r, "wind", base_dir, c.wind, true);
  c.bts = wind::parse_bts_placement(r);
  wind::check_bts_placement(r, c.wind, c.bts);
  const bool has_aero = r.has("aero"), has_coeff = r.has("coefficients");
  if (has_aero && has_coeff)
    r.error("coefficients", "give either aero: {from: ...} or coefficients: {...}, not both");
  else if (!has_aero && !has_coeff)
    diag.error(r.where(), "buffeting: missing deck coefficients: give aero: {from: AERO_STEP_OR_FILE} "
                          "or constant coefficients: {B_m, D_m, CD, CL, CM, dCD_per_rad, "
                          "dCL_per_rad, dCM_per_rad}");
  if (has_aero) config::parse_input_ref(r, "aero", base_dir, c.aero, true);
  if (has_coeff) c.coefficients = aero::parse_constant_coefficients(r);
  c.deck_set = r.string("deck_set");

  c.damping_ratio = parse_modal_damping(r, 0.01);
  c.forces.air_density_kg_m3 = r.number("air_density_kg_m3", 1.225, config::positive());
  c.forces.force_scale = r.number("force_scale", 1.0, config::non_negative());
  c.forces.ramp_s = r.number("ramp_s", 10.0, config::non_negative());
  c.forces.self_excited = r.boolean("self_excited", true);
  c.response = r.choice("response", {"dynamic", "quasi-static"}, "dynamic");
  c.forces.buffeting = c.response == "dynamic";
  if (r.has("monitor")) {
    ConfigReader m = r.child("monitor");
    if (m.has("sets")) {
      const YAML::Node s = m.raw("sets");
      if (!s.IsSequence())
        m.error("sets", "expected a list of node set names");
      else
        for (const auto& e : s) c.monitor_sets.push_back(e.as<std::string>());
    }
    if (m.has("nodes"))
      for (long long id : m.integers("nodes")) c.monitor_nodes.push_back(id);
    m.finish();
  }
  c.envelope_set = r.string("envelope_set", c.deck_set);
  c.statistics_from_s = r.optional_number("statistics_from_s", config::non_negative());
  c.where[""] = r.where();
  for (const char* k : {"deck_set", "damping_ratio", "monitor", "envelope_set", "statistics_from_s"})
    if (r.has(k)) c.where[k] = r.where(k);
  if (!c.where.count("envelope_set") && c.where.count("deck_set")) c.where["envelope_set"] = c.where["deck_set"];
  r.finish();
  return c;
}

std::vector<double> parse_modal_damping(ConfigReader& r, double fallback) {
  if (!r.has("damping_ratio")) return {fallback};
  const YAML::Node d = r.raw("damping_ratio");
  std::vector<double> v;
  if (d.IsScalar()) {
    v.push_back(r.number("damping_ratio", config::non_negative()));
  } else {
    v = r.numbers("damping_ratio", config::non_negative());
    if (v.empty()) r.error("damping_ratio", "the list of damping ratios is empty");
  }
  for (double x : v)
    if (x >= 1) r.error("damping_ratio", fmt::format("damping ratio {} >= 1 (critical)", x));
  if (v.empty()) v.push_back(fallback);
  return v;
}

Eigen::VectorXd modal_damping(const std::vector<double>& ratios, Eigen::Index modes) {
  if (ratios.size() == 1) return Eigen::VectorXd::Constant(modes, ratios[0]);
  if (static_cast<Eigen::Index>(ratios.size()) == modes)
    return Eigen::Map<const Eigen::VectorXd>(ratios.data(), modes);
  throw std::invalid_argument(fmt::format(
      "damping_ratio has {} values but the modal basis has {} modes (give one value or one per "
      "mode)",
      ratios.size(), modes));
}

YAML::Node canonical_yaml(const BuffetingConfig& c) {
  YAML::Node n(YAML::NodeType::Map);
  n["modes"] = config::input_ref_yaml(c.modes);
  n["wind"] = config::input_ref_yaml(c.wind);
  if (c.bts) n["bts"] = wind::bts_placement_yaml(*c.bts);
  if (c.aero.given()) n["aero"] = config::input_ref_yaml(c.aero);
  if (c.coefficients) {
    n["coefficients"] = aero::constant_coefficients_yaml(*c.coefficients);
  }
  n["air_density_kg_m3"] = c.forces.air_density_kg_m3;
  YAML::Node d(YAML::NodeType::Sequence);
  for (double x : c.damping_ratio) d.push_back(x);
  d.SetStyle(YAML::EmitterStyle::Flow);
  n["damping_ratio"] = d;
  n["deck_set"] = c.deck_set;
  n["envelope_set"] = c.envelope_set;
  n["force_scale"] = c.forces.force_scale;
  YAML::Node mon(YAML::NodeType::Map);
  YAML::Node sets(YAML::NodeType::Sequence), nodes(YAML::NodeType::Sequence);
  for (const auto& s : c.monitor_sets) sets.push_back(s);
  for (auto id : c.monitor_nodes) nodes.push_back(id);
  sets.SetStyle(YAML::EmitterStyle::Flow);
  nodes.SetStyle(YAML::EmitterStyle::Flow);
  mon["nodes"] = nodes;
  mon["sets"] = sets;
  n["monitor"] = mon;
  n["ramp_s"] = c.forces.ramp_s;
  n["response"] = c.response;
  n["self_excited"] = c.forces.self_excited;
  if (c.statistics_from_s) n["statistics_from_s"] = *c.statistics_from_s;
  return n;
}

}  // namespace wvbi::buffeting
