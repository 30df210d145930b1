#include "wvbi/study/regression.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "meshio/atomic_file.hpp"
#include "meshio/config_reader.hpp"

namespace wvbi::study {

const char* to_string(DriftStatus s) {
  switch (s) {
    case DriftStatus::Ok: return "ok";
    case DriftStatus::Drift: return "DRIFT";
    case DriftStatus::Missing: return "MISSING";
    case DriftStatus::New: return "new";
    case DriftStatus::NotFinite: return "NOT FINITE";
  }
  return "?";
}

std::vector<KeyFigure> read_baseline(const std::string& path) {
  const YAML::Node doc = config::load_yaml_file(path);
  Diagnostics diag;
  config::ConfigReader top(doc, path, diag, "baseline");
  const long long version = top.integer("wvbi_baseline", config::Range{1, 1});
  (void)version;
  std::vector<KeyFigure> out;
  const YAML::Node figures = top.raw("figures");
  if (!figures || !figures.IsMap()) {
    diag.error(top.where("figures"), "baseline: 'figures' must be a mapping of name: {value, ...}");
  } else {
    std::set<std::string> names;
    for (const auto& kv : figures) {
      KeyFigure f;
      f.name = kv.first.as<std::string>();
      if (!names.insert(f.name).second)
        diag.error(config::location_of(kv.first, path), "figure '" + f.name + "' appears twice");
      config::ConfigReader r(kv.second, path, diag, "figure '" + f.name + "'");
      f.value = r.number("value");
      f.unit = r.string("unit", "");
      f.rel_tol = r.number("rel_tol", 1e-6, config::non_negative());
      f.abs_tol = r.number("abs_tol", 0.0, config::non_negative());
      r.finish();
      out.push_back(f);
    }
  }
  top.finish();
  diag.throw_if_errors();
  return out;
}

void write_baseline(const std::string& path, const std::vector<KeyFigure>& current,
                    const std::vector<KeyFigure>& previous) {
  std::map<std::string, const KeyFigure*> old;
  for (const auto& f : previous) old[f.name] = &f;
  YAML::Emitter e;
  e << YAML::Comment("wvbi regression baseline: `wvbi regress RESULTS --baseline FILE --update` "
                     "rewrites the values; tolerances edited here are kept");
  e << YAML::BeginMap << YAML::Key << "wvbi_baseline" << YAML::Value << 1;
  e << YAML::Key << "figures" << YAML::Value << YAML::BeginMap;
  for (const auto& f : current) {
    if (!std::isfinite(f.value))
      throw std::runtime_error("regress: figure '" + f.name + "' is not finite: not written as a baseline");
    const auto it = old.find(f.name);
    const KeyFigure& tol = it != old.end() ? *it->second : f;
    e << YAML::Key << f.name << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "value" << YAML::Value << fmt::format("{:.17g}", f.value);
    if (!f.unit.empty()) e << YAML::Key << "unit" << YAML::Value << f.unit;
    e << YAML::Key << "rel_tol" << YAML::Value << fmt::format("{:.3g}", tol.rel_tol);
    e << YAML::Key << "abs_tol" << YAML::Value << fmt::format("{:.3g}", tol.abs_tol);
    e << YAML::EndMap;
  }
  e << YAML::EndMap << YAML::EndMap;
  write_file_atomically(path, std::string(e.c_str()) + "\n");  // meshio/atomic_file.hpp
}

std::vector<FigureDrift> compare(const std::vector<KeyFigure>& current,
                                 const std::vector<KeyFigure>& baseline) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::map<std::string, const KeyFigure*> now;
  for (const auto& f : current) now[f.name] = &f;
  std::set<std::string> in_baseline;
  std::vector<FigureDrift> out;
  for (const auto& b : baseline) {
    in_baseline.insert(b.name);
    FigureDrift d{b.name, b.unit, b.value, nan, b.rel_tol, b.abs_tol, DriftStatus::Missing};
    if (const auto it = now.find(b.name); it != now.end()) {
      d.current = it->second->value;
      if (!std::isfinite(d.current))
        d.status = DriftStatus::NotFinite;
      else
        d.status = std::abs(d.current - b.value) <= b.abs_tol + b.rel_tol * std::abs(b.value)
                       ? DriftStatus::Ok
                       : DriftStatus::Drift;
    }
    out.push_back(d);
  }
  for (const auto& f : current)
    if (!in_baseline.count(f.name))
      out.push_back({f.name, f.unit, nan, f.value, f.rel_tol, f.abs_tol,
                     std::isfinite(f.value) ? DriftStatus::New : DriftStatus::NotFinite});
  return out;
}

bool is_regression(const std::vector<FigureDrift>& drifts) {
  for (const auto& d : drifts)
    if (d.status == DriftStatus::Drift || d.status == DriftStatus::Missing ||
        d.status == DriftStatus::NotFinite)
      return true;
  return false;
}

std::string drift_table(const std::vector<FigureDrift>& drifts, bool failing_only) {
  std::size_t w = 6;
  for (const auto& d : drifts) w = std::max(w, d.name.size());
  std::string t = fmt::format("{:<{}}  {:>16}  {:>16}  {:>10}  {:>9}  {}\n", "figure", w, "baseline",
                              "current", "rel drift", "rel tol", "status");
  for (const auto& d : drifts) {
    const bool failing = d.status != DriftStatus::Ok && d.status != DriftStatus::New;
    if (failing_only && !failing) continue;
    const double rel = std::abs(d.current - d.baseline) / std::max(std::abs(d.baseline), 1e-300);
    t += fmt::format("{:<{}}  {:>16.10g}  {:>16.10g}  {:>10.2e}  {:>9.1e}  {}{}\n", d.name, w,
                     d.baseline, d.current, rel, d.rel_tol, to_string(d.status),
                     d.unit.empty() ? "" : "  [" + d.unit + "]");
  }
  return t;
}

}  // namespace wvbi::study
