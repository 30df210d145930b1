#include "workflows/pipeline/matrix.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <set>

#include "workflows/pipeline/canonical.hpp"
#include "meshio/config_reader.hpp"
#include "meshio/input_limits.hpp"

namespace wvbi::workflows::pipeline {

using config::location_of;

const MatrixVariable* Matrix::find(const std::string& name) const {
  for (const auto& v : variables)
    if (v.name == name) return &v;
  return nullptr;
}

std::vector<std::string> Matrix::names() const {
  std::vector<std::string> n;
  for (const auto& v : variables) n.push_back(v.name);
  return n;
}

static bool is_integer_text(const YAML::Node& n) {
  if (!n.IsScalar()) return false;
  const std::string& s = n.Scalar();
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

std::vector<YAML::Node> expand_range(const YAML::Node& range, const std::string& file,
                                     Diagnostics& diag) {
  std::vector<YAML::Node> out;
  if (!range.IsSequence() || range.size() < 2 || range.size() > 3) {
    diag.error(location_of(range, file),
               "'range' expects [start, stop] or [start, stop, step], e.g. [20, 160, 10]");
    return out;
  }
  double v[3] = {0, 0, 1};
  bool integral = true;
  for (std::size_t i = 0; i < range.size(); ++i) {
    const std::string num = range[i].IsScalar() ? normalised_number(range[i].Scalar()) : "";
    if (num.empty()) {
      diag.error(location_of(range[i], file), "'range' entries must be numbers");
      return out;
    }
    v[i] = std::strtod(num.c_str(), nullptr);  // finite: normalised_number checked it
    integral = integral && is_integer_text(range[i]);
    // Integer ranges are computed in doubles: beyond 2^53 they would round, and near 2^63 the
    // conversion back to a 64-bit integer would wrap around.
    if (std::fabs(v[i]) > limits::max_whole_number) {
      diag.error(location_of(range[i], file),
                 fmt::format("'range' entry {} is beyond ±2^53 = ±{:.0f}, the largest whole "
                             "numbers a range can step through exactly",
                             limits::quote(range[i].Scalar()), limits::max_whole_number));
      return out;
    }
  }
  const double start = v[0], stop = v[1], step = v[2];
  if (step == 0 || (stop - start) * step < 0) {
    diag.error(location_of(range, file),
               fmt::format("'range' [{}, {}, {}] never reaches its stop: the step must be non-zero "
                           "and point from start to stop",
                           start, stop, step));
    return out;
  }
  const double steps = (stop - start) / step;
  constexpr double kSnap = 0.01;       // of a step: stop counts as a grid point within this
  constexpr double kMaxValues = 1e5;   // a typo guard, far above any real sweep
  if (steps + 1 > kMaxValues) {
    diag.error(location_of(range, file),
               fmt::format("'range' gives {:.0f} values (at most {:.0f})", steps + 1, kMaxValues));
    return out;
  }
  const double nearest = std::round(steps);
  const bool snap = std::fabs(steps - nearest) <= kSnap;
  const auto count = static_cast<std::size_t>(snap ? nearest : std::floor(steps)) + 1;
  for (std::size_t i = 0; i < count; ++i) {
    double x = start + static_cast<double>(i) * step;
    if (snap && !integral && count > 1)  // evenly spaced, ending exactly at stop
      x = start + (stop - start) * static_cast<double>(i) / static_cast<double>(count - 1);
    if (snap && i + 1 == count) x = stop;
    YAML::Node n(integral ? fmt::format("{}", static_cast<long long>(std::llround(x)))
                          : normalised_number(fmt::format("{}", x)));
    out.push_back(n);
  }
  return out;
}

static std::string label_of(const YAML::Node& n, std::size_t index) {
  if (n.IsScalar()) {
    const std::string num = n.Tag() == "!" ? "" : normalised_number(n.Scalar());
    return num.empty() ? n.Scalar() : num;
  }
  return fmt::format("#{}", index);
}

void read_matrix_block(const YAML::Node& block, const std::string& file, Matrix& m,
                       std::vector<std::pair<YAML::Node, std::string>>& zip_blocks,
                       Diagnostics& diag) {
  if (!block.IsMap()) {
    diag.error(location_of(block, file),
               "'matrix' expects a mapping of variables, e.g. {beta_deg: [30, 60], record: "
               "{range: [0, 9]}}");
    return;
  }
  for (const auto& kv : block) {
    const std::string name = kv.first.Scalar();
    const SourceLocation where = location_of(kv.first, file);
    if (name == "zip") {
      zip_blocks.emplace_back(kv.second, file);
      continue;
    }
    if (!limits::is_plain_name(name, "_", true)) {
      diag.error(where, fmt::format("matrix variable '{}': names are letters, digits and '_', "
                                    "not starting with a digit (at most {} characters)",
                                    limits::quote(name), limits::yaml_key_chars));
      continue;
    }
    if (const MatrixVariable* old = m.find(name)) {
      diag.error(where, fmt::format("matrix variable '{}' is defined twice (also at {})", name,
                                    old->where.str()));
      continue;
    }
    MatrixVariable var;
    var.name = name;
    var.where = where;
    const YAML::Node& def = kv.second;
    if (def.IsSequence()) {
      for (const auto& item : def) var.values.push_back(item);
    } else if (def.IsMap() && def["range"] && def.size() == 1) {
      var.values = expand_range(def["range"], file, diag);
    } else if (def.IsMap()) {
      std::string other;
      for (const auto& e : def)
        if (e.first.Scalar() != "range") other = e.first.Scalar();
      const std::string near = closest_match(other, {"range"});
      diag.error(location_of(def, file),
                 fmt::format("matrix variable '{}': expected a list or {{range: [start, stop, "
                             "step]}}{}",
                             name, near.empty() ? "" : " (did you mean 'range'?)"));
      continue;
    } else {
      diag.error(location_of(def, file),
                 fmt::format("matrix variable '{}': expected a list of values, e.g. [0, 1, 2], "
                             "or {{range: [start, stop, step]}}",
                             name));
      continue;
    }
    if (var.values.empty()) {
      diag.error(location_of(def, file), fmt::format("matrix variable '{}' has no values", name));
      continue;
    }
    std::set<std::string> seen;
    for (std::size_t i = 0; i < var.values.size(); ++i) {
      var.labels.push_back(label_of(var.values[i], i));
      if (!seen.insert(canonical_text(var.values[i])).second)
        diag.error(location_of(var.values[i], file),
                   fmt::format("matrix variable '{}': value '{}' is listed twice", name,
                               var.labels.back()));
    }
    m.variables.push_back(std::move(var));
  }
}

void finish_matrix(Matrix& m, const std::vector<std::pair<YAML::Node, std::string>>& zip_blocks,
                   Diagnostics& diag) {
  std::map<std::string, std::size_t> group_of;  // variable -> zip group
  std::vector<std::vector<std::string>> groups;
  for (const auto& [zip, file] : zip_blocks) {
    if (!zip.IsSequence()) {
      diag.error(location_of(zip, file),
                 "'zip' expects a list of groups, e.g. [[speed_kmh, wind_mps]]");
      continue;
    }
    for (const auto& group : zip) {
      if (!group.IsSequence() || group.size() < 2) {
        diag.error(location_of(group, file),
                   "a zip group lists two or more matrix variables, e.g. [speed_kmh, wind_mps]");
        continue;
      }
      std::vector<std::string> members;
      std::size_t size = 0;
      for (const auto& member : group) {
        const std::string name = member.IsScalar() ? member.Scalar() : "";
        const MatrixVariable* var = m.find(name);
        if (!var) {
          const std::string near = closest_match(name, m.names());
          diag.error(location_of(member, file),
                     fmt::format("zip: '{}' is not a matrix variable{}", name,
                                 near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
          continue;
        }
        if (group_of.count(name)) {
          diag.error(location_of(member, file),
                     fmt::format("zip: '{}' is already in another zip group", name));
          continue;
        }
        if (!members.empty() && var->values.size() != size) {
          diag.error(location_of(member, file),
                     fmt::format("zip: '{}' has {} values but '{}' has {}: zipped variables "
                                 "need the same number of values",
                                 name, var->values.size(), members.front(), size));
          continue;
        }
        size = var->values.size();
        members.push_back(name);
        group_of[name] = groups.size();
      }
      groups.push_back(members);
    }
  }
  // Axes in file order of their first variable.
  std::map<std::size_t, std::size_t> axis_of_group;
  for (auto& var : m.variables) {
    auto g = group_of.find(var.name);
    if (g == group_of.end()) {
      var.axis = m.axes.size();
      m.axes.push_back({{var.name}, var.values.size()});
      continue;
    }
    auto a = axis_of_group.find(g->second);
    if (a == axis_of_group.end()) {
      a = axis_of_group.emplace(g->second, m.axes.size()).first;
      m.axes.push_back({{}, var.values.size()});
    }
    var.axis = a->second;
    m.axes[var.axis].variables.push_back(var.name);
  }
}

}  // namespace wvbi::workflows::pipeline
