// Reading the `aero` block (docs/aero.md). All errors are collected with file:line:col.
#include "wvbi/aero/aero_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "wvbi/aero/openfoam_coeffs.hpp"
#include "wvbi/aero/table_sources.hpp"
#include "meshio/config_reader.hpp"
#include "meshio/input_limits.hpp"

namespace wvbi::aero {

using config::ConfigReader;

namespace {

// An error about a whole mapping (no one key is at fault): located at the mapping.
void block_error(ConfigReader& r, const std::string& what, const std::string& message) {
  r.diagnostics().error(r.where(), what + ": " + message);
}

SlopeOptions parse_slope(ConfigReader& parent, const SlopeOptions& fallback) {
  if (!parent.has("slope")) {
    parent.raw("slope");
    return fallback;
  }
  ConfigReader r = parent.child("slope");
  SlopeOptions o;
  o.half_width_deg = r.number("half_width_deg", fallback.half_width_deg, config::positive());
  o.degree = static_cast<int>(r.integer("degree", fallback.degree, {1, 3}));
  r.finish();
  return o;
}

YAML::Node slope_yaml(const SlopeOptions& o) {
  YAML::Node n;
  n["degree"] = o.degree;
  n["half_width_deg"] = o.half_width_deg;
  return n;
}

YAML::Node table_yaml(const CoefficientTable& t) {
  YAML::Node n;
  n["alpha_deg"] = t.alpha_deg;
  n["CD"] = t.CD;
  n["CL"] = t.CL;
  n["CM"] = t.CM;
  // The spreads are stored in aero.h5 and plotted: a changed spread is a changed result.
  if (t.has_spread()) {
    n["CD_std"] = t.CD_std;
    n["CL_std"] = t.CL_std;
    n["CM_std"] = t.CM_std;
  }
  return n;
}

struct SectionSource {
  CoefficientTable table;
  YAML::Node canonical;  // what identifies the source in the canonical configuration
};

SectionSource read_source(ConfigReader& r, const std::filesystem::path& base_dir, bool body,
                          double B_m, double D_m, AeroConfig& out) {
  SectionSource src;
  const char* keys[3] = {"csv", "table", "openfoam"};
  int given = 0;
  for (const char* k : keys) given += r.has(k) ? 1 : 0;
  if (given != 1) {
    block_error(r, "section", given == 0 ? "section has no coefficient table: give one of `csv: FILE`, "
                             "`table: {alpha_deg: [...], ...}` or `openfoam: {...}`"
                           : "give only one of `csv`, `table`, `openfoam`");
    for (const char* k : keys) r.raw(k);
    return src;
  }
  Diagnostics& diag = r.diagnostics();
  if (r.has("csv")) {
    const SourceLocation at = r.where("csv");
    const std::filesystem::path p = base_dir / r.string("csv");
    src.table = read_table_csv(p, body, at, diag);
    out.input_files.push_back(p);
    src.canonical["csv"] = p.string();
  } else if (r.has("table")) {
    src.table = read_table_yaml(r.raw("table"), r.file(), body, diag);
    src.canonical["table"] = table_yaml(src.table);
  } else {
    ConfigReader o = r.child("openfoam");
    OpenFoamTable of = read_openfoam_table(o, base_dir, B_m, D_m, diag);
    o.finish();
    if (body)
      r.error("axes", "axes: body does not apply to OpenFOAM input (its axes come from the "
                      "file's dragDir/liftDir and the wind_dir/up_dir keys)");
    src.table = std::move(of.table);
    src.canonical["openfoam"] = of.canonical;
    for (auto& f : of.files) out.input_files.push_back(std::move(f));
    for (auto& n : of.notes) out.notes.push_back(std::move(n));
  }
  return src;
}

void parse_deck(ConfigReader& top, AeroConfig& out, const std::set<std::string>& names) {
  const YAML::Node deck = top.raw("deck");
  if (!deck.IsDefined() || deck.IsNull()) {
    top.error("deck", "missing: a list of rules `{section: NAME, x_m: [x0, x1]}` or "
                      "`{section: NAME, node_set: SET}` (`to: NAME` interpolates in x)");
    return;
  }
  if (!deck.IsSequence() || deck.size() == 0) {
    top.error("deck", "expected a non-empty list of rules");
    return;
  }
  const std::vector<std::string> known(names.begin(), names.end());
  YAML::Node canonical(YAML::NodeType::Sequence);
  for (const auto& item : deck) {
    ConfigReader r(item, top.file(), top.diagnostics(), "deck rule");
    DeckRule rule;
    auto section_name = [&](const std::string& key) {
      const std::string s = r.string(key);
      if (!s.empty() && !names.count(s)) {
        const std::string guess = closest_match(s, known);
        r.error(key, fmt::format("no section '{}'{}", s,
                                 guess.empty() ? "" : ", did you mean '" + guess + "'?"));
      }
      return s;
    };
    rule.section = section_name("section");
    if (r.has("to")) rule.to = section_name("to");
    if (r.has("x_m")) {
      const auto x = r.numbers("x_m");
      if (x.size() != 2 || !(x[1] >= x[0])) {
        r.error("x_m", "expected [x_min, x_max] with x_min <= x_max");
      } else {
        rule.has_x_range = true;
        rule.x_min_m = x[0];
        rule.x_max_m = x[1];
      }
    }
    if (r.has("node_set")) rule.node_set = r.string("node_set");
    if (!r.has("x_m") && !r.has("node_set"))
      block_error(r, "deck rule", "needs `x_m: [x0, x1]` or `node_set: NAME` (or both)");
    if (rule.interpolates() && !(rule.has_x_range && rule.x_max_m > rule.x_min_m))
      r.error(r.has("x_m") ? "x_m" : "to",
              "interpolation (`to:`) runs along x: give `x_m: [x0, x1]` with x0 < x1");
    r.finish();
    YAML::Node c;
    c["section"] = rule.section;
    if (rule.interpolates()) c["to"] = rule.to;
    if (rule.has_x_range) c["x_m"] = std::vector<double>{rule.x_min_m, rule.x_max_m};
    if (!rule.node_set.empty()) c["node_set"] = rule.node_set;
    canonical.push_back(c);
    out.model.deck.push_back(std::move(rule));
  }
  out.canonical["deck"] = canonical;
}

}  // namespace

AeroConfig parse_aero_config(const YAML::Node& node, const std::string& file,
                             const std::filesystem::path& base_dir, Diagnostics& diag) {
  AeroConfig out;
  ConfigReader top(node, file, diag, "aero");
  const std::optional<double> global_alpha_s = top.optional_number("alpha_s_deg", {-90, 90});
  const SlopeOptions global_slope = parse_slope(top, SlopeOptions{});
  const int samples = static_cast<int>(top.integer("curve_samples", 201, {2, 100000}));
  if (global_alpha_s) out.canonical["alpha_s_deg"] = *global_alpha_s;
  out.canonical["slope"] = slope_yaml(global_slope);
  out.canonical["curve_samples"] = samples;

  const YAML::Node list = top.raw("sections");
  std::set<std::string> names;
  std::vector<SourceLocation> alpha_s_where;
  std::vector<bool> section_ok;  // its keys and table had no errors: it can be fitted
  YAML::Node canonical_sections(YAML::NodeType::Sequence);
  if (!list.IsDefined() || !list.IsSequence() || list.size() == 0) {
    top.error("sections", "expected a non-empty list of cross-sections {name, B_m, D_m, ...}");
  } else {
    for (const auto& item : list) {
      ConfigReader r(item, file, diag, "section");
      const std::size_t errors_before = diag.error_count();
      Section s;
      s.name = r.string("name");
      if (!s.name.empty() && !limits::is_plain_name(s.name, "_.-", false))
        r.error("name", "section names use letters, digits, '_', '-', '.' only");
      else if (!s.name.empty() && !names.insert(s.name).second)
        r.error("name", fmt::format("section '{}' is defined twice", s.name));
      s.B_m = r.number("B_m", config::positive());
      s.D_m = r.number("D_m", config::positive());
      s.input_axes = r.choice("axes", {"wind", "body"}, "wind");
      const std::optional<double> a = r.optional_number("alpha_s_deg", {-90, 90});
      if (a) {
        s.alpha_s_deg = *a;
      } else if (global_alpha_s) {
        s.alpha_s_deg = *global_alpha_s;
      } else {
        block_error(r, "section", fmt::format("'{}': no static angle: give `alpha_s_deg` here or for "
                                "all sections at the top of the block",
                                s.name));
      }
      alpha_s_where.push_back(a ? r.where("alpha_s_deg") : top.where(global_alpha_s ? "alpha_s_deg" : ""));
      s.slope = parse_slope(r, global_slope);
      const bool body = s.input_axes == "body";
      SectionSource src = read_source(r, base_dir, body, s.B_m, s.D_m, out);
      r.finish();
      // Rows that could not be read are left out; the others are still checked, so that all
      // problems of a table are reported in one go.
      // (A source that could not be read at all has said so already.)
      if (src.table.size() > 0 || diag.error_count() == errors_before)
        check_table(src.table, r.where(), diag);
      section_ok.push_back(diag.error_count() == errors_before);
      s.table = section_ok.back() && body ? to_wind_axes(src.table, s.B_m, s.D_m)
                                          : std::move(src.table);
      YAML::Node c = src.canonical;
      c["name"] = s.name;
      c["B_m"] = s.B_m;
      c["D_m"] = s.D_m;
      c["axes"] = s.input_axes;
      c["alpha_s_deg"] = s.alpha_s_deg;
      c["slope"] = slope_yaml(s.slope);
      canonical_sections.push_back(c);
      out.model.sections.push_back(std::move(s));
    }
  }
  out.canonical["sections"] = canonical_sections;
  parse_deck(top, out, names);
  top.finish();

  // Fit each section at its α_s (also when other parts of the block have errors, so that all
  // are reported at once): α_s outside the table is an error at the key that set α_s.
  for (std::size_t i = 0; i < out.model.sections.size(); ++i) {
    if (!section_ok[i]) continue;
    AeroModel one;
    one.sections.push_back(out.model.sections[i]);
    try {
      fit_sections(one, samples);
      out.model.sections[i] = std::move(one.sections.front());
    } catch (const std::invalid_argument& e) {
      diag.error(alpha_s_where[i], e.what());
    }
  }
  out.model.config_yaml = YAML::Dump(out.canonical);
  return out;
}

DeckCoefficients parse_constant_coefficients(config::ConfigReader& parent, const std::string& key) {
  config::ConfigReader k = parent.child(key);
  DeckCoefficients d;
  d.B_m = k.number("B_m", config::positive());
  d.D_m = k.number("D_m", config::positive());
  d.CD = k.number("CD");
  d.CL = k.number("CL");
  d.CM = k.number("CM");
  d.dCD = k.number("dCD_per_rad");
  d.dCL = k.number("dCL_per_rad");
  d.dCM = k.number("dCM_per_rad");
  k.finish();
  return d;
}

YAML::Node constant_coefficients_yaml(const DeckCoefficients& c) {
  YAML::Node k(YAML::NodeType::Map);
  k["B_m"] = c.B_m;
  k["D_m"] = c.D_m;
  k["CD"] = c.CD;
  k["CL"] = c.CL;
  k["CM"] = c.CM;
  k["dCD_per_rad"] = c.dCD;
  k["dCL_per_rad"] = c.dCL;
  k["dCM_per_rad"] = c.dCM;
  return k;
}

}  // namespace wvbi::aero
