#include "wvbi/aero/table_sources.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include "meshio/config_reader.hpp"
#include "meshio/input_limits.hpp"

namespace wvbi::aero {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The column names of one table: [alpha, C1, C2, CM, C1_std, C2_std, CM_std].
std::array<std::string, 7> column_names(bool body) {
  if (body) return {"alpha_deg", "CH", "CV", "CM", "CH_std", "CV_std", "CM_std"};
  return {"alpha_deg", "CD", "CL", "CM", "CD_std", "CL_std", "CM_std"};
}

struct Field {
  std::string text;
  std::size_t column;  // 1-based
};

std::vector<Field> split(const std::string& line) {
  std::vector<Field> out;
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  if (line.find_first_of(",;") != std::string::npos) {
    // Delimited: empty fields count (a missing value is an error, not a shift of columns).
    std::size_t start = 0;
    while (true) {
      const std::size_t j = line.find_first_of(",;", start);
      std::size_t a = start, e = j == std::string::npos ? line.size() : j;
      while (a < e && blank(line[a])) ++a;
      while (e > a && blank(line[e - 1])) --e;
      out.push_back({line.substr(a, e - a), a + 1});
      if (j == std::string::npos) break;
      start = j + 1;
    }
    return out;
  }
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !blank(line[j])) ++j;
    out.push_back({line.substr(i, j - i), i + 1});
    i = j;
  }
  return out;
}

std::optional<double> parse_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  const std::string l = lower(s);
  if (l == "nan" || l == "-nan" || l == "+nan") return std::nan("");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

CoefficientTable read_table_csv(const std::filesystem::path& path, bool body,
                                const SourceLocation& where, Diagnostics& diag) {
  CoefficientTable t;
  t.source = "csv:" + path.string();
  std::string text;
  // Regular files only, size-capped; the reason after the message the users know.
  const std::string why =
      meshio::input_file_problem(path.string(), limits::data_file_bytes, "coefficient table");
  try {
    if (why.empty())
      text = meshio::read_input_file(path.string(), limits::data_file_bytes, "coefficient table");
  } catch (const SourceError& e) {
    for (const auto& d : e.diagnostics())
      diag.error(where, fmt::format("coefficient table '{}': {}", path.string(), d.message));
    return t;
  }
  if (!why.empty()) {
    diag.error(where, fmt::format("cannot open coefficient table '{}': {}", path.string(), why));
    return t;
  }
  std::istringstream in(text);
  const std::string file = path.string();
  const std::size_t errors_before = diag.error_count();
  const auto names = column_names(body);
  std::array<int, 7> col;
  col.fill(-1);
  bool have_header = false;
  std::string line;
  std::size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<Field> f = split(line);
    if (!have_header) {
      have_header = true;
      std::vector<std::string> present;
      for (std::size_t k = 0; k < f.size(); ++k) {
        present.push_back(f[k].text);
        for (std::size_t c = 0; c < names.size(); ++c)
          if (lower(f[k].text) == lower(names[c])) {
            if (col[c] >= 0)
              diag.error({file, lineno, f[k].column},
                         fmt::format("column '{}' appears twice in the header", names[c]));
            col[c] = static_cast<int>(k);
          }
      }
      std::vector<std::string> known(names.begin(), names.end());
      for (std::size_t k = 0; k < f.size(); ++k) {
        if (std::find_if(known.begin(), known.end(), [&](const std::string& n) {
              return lower(n) == lower(f[k].text);
            }) != known.end())
          continue;
        const std::string guess = closest_match(f[k].text, known);
        diag.error({file, lineno, f[k].column},
                   fmt::format("unknown column '{}'{} (expected {}, {}, {}, {}{})", f[k].text,
                               guess.empty() ? "" : ", did you mean '" + guess + "'?", names[0],
                               names[1], names[2], names[3],
                               body ? "; body axes" : "; wind axes"));
      }
      for (std::size_t c = 0; c < 4; ++c)
        if (col[c] < 0)
          diag.error({file, lineno, 1},
                     fmt::format("header has no column '{}' (found: {}){}", names[c],
                                 fmt::join(present, ", "),
                                 parse_number(f[0].text) ? "; the first line must be the header"
                                                         : ""));
      const bool some_std = col[4] >= 0 || col[5] >= 0 || col[6] >= 0;
      const bool all_std = col[4] >= 0 && col[5] >= 0 && col[6] >= 0;
      if (some_std && !all_std)
        diag.error({file, lineno, 1}, fmt::format("give all three spread columns {}, {}, {} or "
                                                  "none",
                                                  names[4], names[5], names[6]));
      if (diag.error_count() > errors_before) return t;  // rows without a usable header
      continue;
    }
    double v[7] = {0, 0, 0, 0, 0, 0, 0};
    bool ok = true;
    for (std::size_t c = 0; c < 7; ++c) {
      if (col[c] < 0) continue;
      const auto k = static_cast<std::size_t>(col[c]);
      if (k >= f.size()) {
        diag.error({file, lineno, line.size() + 1},
                   fmt::format("row has {} field(s), column '{}' is field {}", f.size(), names[c],
                               k + 1));
        ok = false;
        break;
      }
      const auto x = parse_number(f[k].text);
      if (!x) {
        diag.error({file, lineno, f[k].column},
                   fmt::format("{}: '{}' is not a number", names[c], f[k].text));
        ok = false;
        continue;
      }
      v[c] = *x;
    }
    if (!ok) continue;
    t.alpha_deg.push_back(v[0]);
    t.CD.push_back(v[1]);
    t.CL.push_back(v[2]);
    t.CM.push_back(v[3]);
    if (col[4] >= 0) {
      t.CD_std.push_back(v[4]);
      t.CL_std.push_back(v[5]);
      t.CM_std.push_back(v[6]);
    }
    t.row_where.push_back({file, lineno, f[static_cast<std::size_t>(col[0])].column});
  }
  if (!have_header) diag.error({file, 0, 0}, "coefficient table is empty (no header, no rows)");
  return t;
}

CoefficientTable read_table_yaml(const YAML::Node& node, const std::string& file, bool body,
                                 Diagnostics& diag) {
  CoefficientTable t;
  t.source = "yaml";
  config::ConfigReader r(node, file, diag, "table");
  const auto names = column_names(body);
  std::vector<double>* dest[7] = {&t.alpha_deg, &t.CD, &t.CL, &t.CM, &t.CD_std, &t.CL_std, &t.CM_std};
  std::vector<YAML::Node> alpha_items;
  for (std::size_t c = 0; c < 7; ++c) {
    if (c >= 4 && !r.has(names[c])) {
      r.raw(names[c]);
      continue;
    }
    const YAML::Node seq = r.raw(names[c]);
    if (!seq.IsDefined() || seq.IsNull()) {
      r.error(names[c], fmt::format("missing: a list of {} values", names[c]));
      continue;
    }
    if (!seq.IsSequence()) {
      r.error(names[c], "expected a list of numbers");
      continue;
    }
    for (const auto& item : seq) {
      double x = 0;
      const std::string s = item.IsScalar() ? item.Scalar() : "";
      const auto v = parse_number(s == ".nan" || s == ".NaN" ? "nan" : s);
      if (!v) {
        diag.error(config::location_of(item, file),
                   fmt::format("{}: '{}' is not a number", names[c], s));
        continue;
      }
      x = *v;
      dest[c]->push_back(x);
      if (c == 0) t.row_where.push_back(config::location_of(item, file));
    }
  }
  r.finish();
  const std::size_t n = t.alpha_deg.size();
  for (std::size_t c = 1; c < 7; ++c)
    if (!dest[c]->empty() && dest[c]->size() != n)
      r.error(names[c], fmt::format("{} has {} values, {} has {}", names[c], dest[c]->size(),
                                    names[0], n));
  const bool some_std = !t.CD_std.empty() || !t.CL_std.empty() || !t.CM_std.empty();
  if (some_std && (t.CD_std.empty() || t.CL_std.empty() || t.CM_std.empty()))
    r.error(names[4], fmt::format("give all three of {}, {}, {} or none", names[4], names[5], names[6]));
  return t;
}

}  // namespace wvbi::aero
