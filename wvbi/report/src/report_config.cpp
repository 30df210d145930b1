// Parsing of the `report` stage's YAML block (keys in docs/report.md).
#include "wvbi/report/report_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "meshio/config_reader.hpp"

namespace wvbi::report {

namespace {

using config::ConfigReader;

// A single {from: ...} or a list of them.
void parse_refs(ConfigReader& top, const std::string& key, const std::filesystem::path& base_dir,
                std::vector<InputRef>& refs) {
  if (!top.has(key)) return;
  const YAML::Node n = top.raw(key);
  if (n.IsSequence()) {
    if (n.size() == 0) top.error(key, fmt::format("{}: an empty list (leave the key out instead)", key));
    for (std::size_t i = 0; i < n.size(); ++i) {
      InputRef ref;
      config::parse_input_ref_node(n[i], top, fmt::format("{}[{}]", key, i), base_dir, ref);
      refs.push_back(ref);
    }
    return;
  }
  InputRef ref;
  config::parse_input_ref_node(n, top, key, base_dir, ref);
  refs.push_back(ref);
}

std::optional<long long> node_id(ConfigReader& r, const std::string& key) {
  if (!r.has(key)) return std::nullopt;
  return r.integer(key, config::Range{0, 9.0e15});
}

}  // namespace

std::vector<const InputRef*> ReportConfig::all_inputs() const {
  std::vector<const InputRef*> v = {&aggregate, &vbi, &wind, &modal};
  for (const auto& b : buffeting) v.push_back(&b);
  for (const auto& e : extra_steps) v.push_back(&e);
  return v;
}

ReportConfig parse_report_config(const YAML::Node& params, const std::string& file,
                                 const std::filesystem::path& base_dir, Diagnostics& diag) {
  ReportConfig c;
  ConfigReader r(params, file, diag, "report");
  c.title = r.string("title", c.title);
  if (c.title.empty()) r.error("title", "report: the title is empty");
  config::parse_input_ref(r, "aggregate", base_dir, c.aggregate, false);
  config::parse_input_ref(r, "vbi", base_dir, c.vbi, false);
  config::parse_input_ref(r, "wind", base_dir, c.wind, false);
  config::parse_input_ref(r, "modal", base_dir, c.modal, false);
  parse_refs(r, "buffeting", base_dir, c.buffeting);
  parse_refs(r, "extra_steps", base_dir, c.extra_steps);
  (void)r.raw("vehicle");  // a known key even when absent: a misspelt one gets "did you mean"
  (void)r.raw("spectra");
  if (r.has("vehicle")) {
    c.vehicle = r.string("vehicle");
    if (!c.vbi.given()) r.error("vehicle", "report: 'vehicle' names a vehicle of the vbi run, but no 'vbi' is given");
  }
  if (r.has("spectra")) {
    ConfigReader s = r.child("spectra");
    c.spectra.node = node_id(s, "node");
    if (s.has("pair")) {
      const auto ids = s.numbers("pair", config::Range{0, 9.0e15});
      const bool whole = ids.size() == 2 && ids[0] == std::floor(ids[0]) && ids[1] == std::floor(ids[1]);
      if (!whole)
        s.error("pair", "spectra.pair: expected two node ids [A, B] of the wind file");
      else if (ids[0] == ids[1])
        s.error("pair", "spectra.pair: the two nodes must differ");
      else
        c.spectra.pair = std::make_pair(static_cast<long long>(ids[0]), static_cast<long long>(ids[1]));
    }
    if (s.has("segment_s")) c.spectra.segment_s = s.number("segment_s", config::positive());
    c.spectra.overlap = s.number("overlap", c.spectra.overlap, config::Range{0, 0.9});
    s.finish();
    if (!c.wind.given()) r.error("spectra", "report: 'spectra' sets up the wind figures, but no 'wind' is given");
  }
  r.finish();
  bool any = false;
  for (const InputRef* ref : c.all_inputs()) any = any || ref->given();
  if (!any && diag.error_count() == 0)
    r.error("", "report: nothing to report: give at least one of aggregate, vbi, wind, modal, buffeting");
  return c;
}

YAML::Node canonical_yaml(const ReportConfig& c) {
  YAML::Node n(YAML::NodeType::Map);
  n["title"] = c.title;
  if (c.aggregate.given()) n["aggregate"] = config::input_ref_yaml(c.aggregate);
  if (c.vbi.given()) n["vbi"] = config::input_ref_yaml(c.vbi);
  if (c.wind.given()) n["wind"] = config::input_ref_yaml(c.wind);
  if (c.modal.given()) n["modal"] = config::input_ref_yaml(c.modal);
  for (const auto& b : c.buffeting) n["buffeting"].push_back(config::input_ref_yaml(b));
  for (const auto& e : c.extra_steps) n["extra_steps"].push_back(config::input_ref_yaml(e));
  n["vehicle"] = c.vehicle.value_or("");
  YAML::Node s(YAML::NodeType::Map);
  s["node"] = c.spectra.node ? std::to_string(*c.spectra.node) : std::string("mid-deck");
  s["pair"] = c.spectra.pair ? fmt::format("[{}, {}]", c.spectra.pair->first, c.spectra.pair->second)
                             : std::string("node and next");
  s["segment_s"] = c.spectra.segment_s ? fmt::format("{:.17g}", *c.spectra.segment_s) : std::string("auto");
  s["overlap"] = fmt::format("{:.17g}", c.spectra.overlap);
  n["spectra"] = s;
  return n;
}

}  // namespace wvbi::report
