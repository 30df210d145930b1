// OpenFOAM forceCoeffs histories -> deck coefficient table (openfoam_coeffs.hpp).
#include "wvbi/aero/openfoam_coeffs.hpp"

#include "meshio/input_limits.hpp"
#include "meshio/path_probe.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

namespace wvbi::aero {

namespace fs = std::filesystem;

int ForceCoeffHistory::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

namespace {

std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  return v;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::optional<Eigen::Vector3d> vector3(const std::string& s) {
  const auto a = s.find('('), b = s.find(')');
  if (a == std::string::npos || b == std::string::npos || b < a) return std::nullopt;
  std::istringstream in(s.substr(a + 1, b - a - 1));
  Eigen::Vector3d v;
  if (!(in >> v[0] >> v[1] >> v[2])) return std::nullopt;
  return v;
}

// One file: header values, the column names of the "# Time ..." line, and the rows.
ForceCoeffHistory read_one(const fs::path& path, Diagnostics& diag) {
  ForceCoeffHistory h;
  h.files.push_back(path);
  std::string text;
  try {  // regular files only, size-capped
    text = meshio::read_input_file(path.string(), limits::data_file_bytes,
                                   "OpenFOAM coefficient file");
  } catch (const SourceError& e) {
    for (const auto& d : e.diagnostics()) diag.error(d.where, d.message);
    return h;
  }
  std::istringstream in(text);
  std::string line;
  std::size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      const std::string body = trim(t.substr(1));
      const auto colon = body.find(':');
      std::istringstream words(body);
      std::string first;
      words >> first;
      if (first == "Time") {
        h.columns = {"Time"};
        for (std::string w; words >> w;) h.columns.push_back(w);
        h.values.assign(h.columns.size(), {});
      } else if (colon != std::string::npos) {
        const std::string key = trim(body.substr(0, colon));
        const std::string value = trim(body.substr(colon + 1));
        if (const auto v = vector3(value)) {
          h.vectors[key] = *v;
        } else if (const auto x = number(value)) {
          h.scalars[key] = *x;
        }
      }
      continue;
    }
    if (h.columns.empty()) {
      diag.error({path.string(), lineno, 1},
                 "data before the '# Time ...' header line naming the columns");
      return h;
    }
    std::istringstream words(line);
    std::vector<double> row;
    std::size_t col = 1;
    bool ok = true;
    for (std::string w; words >> w;) {
      const auto v = number(w);
      const std::size_t at = line.find(w, col - 1) + 1;
      if (!v) {
        diag.error({path.string(), lineno, at}, fmt::format("'{}' is not a number", w));
        ok = false;
        break;
      }
      col = at + w.size();
      row.push_back(*v);
    }
    if (!ok) continue;
    if (row.size() != h.columns.size()) {
      diag.error({path.string(), lineno, 1},
                 fmt::format("{} values, the header names {} columns", row.size(),
                             h.columns.size()));
      continue;
    }
    for (std::size_t c = 0; c < row.size(); ++c) h.values[c].push_back(row[c]);
  }
  if (h.columns.empty())
    diag.error({path.string(), 0, 0}, "no '# Time ...' header line naming the columns");
  return h;
}

std::vector<fs::path> subdirectories(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

bool is_coefficient_file(const fs::path& p) {
  const std::string n = p.filename().string();
  auto starts = [&](const std::string& s) { return n.rfind(s, 0) == 0; };
  return p.extension() == ".dat" && (starts("coefficient") || starts("forceCoeffs")) &&
         n.find("bins") == std::string::npos;
}

}  // namespace

ForceCoeffHistory read_force_coeffs(const fs::path& case_dir, const std::string& function,
                                    const SourceLocation& where, Diagnostics& diag) {
  ForceCoeffHistory out;
  const fs::path pp = case_dir / "postProcessing";
  if (probe_path(pp).kind != PathKind::directory) {
    diag.error(where, fmt::format("OpenFOAM case '{}' has no postProcessing directory",
                                  case_dir.string()));
    return out;
  }
  fs::path fdir;
  if (function.empty()) {
    const auto dirs = subdirectories(pp);
    if (dirs.size() != 1) {
      std::vector<std::string> names;
      for (const auto& d : dirs) names.push_back(d.filename().string());
      diag.error(where, fmt::format("'{}' holds {} function directories ({}): name the "
                                    "forceCoeffs one with `function:`",
                                    pp.string(), dirs.size(), fmt::join(names, ", ")));
      return out;
    }
    fdir = dirs.front();
  } else {
    fdir = pp / function;
    if (probe_path(fdir).kind != PathKind::directory) {
      diag.error(where, fmt::format("OpenFOAM case '{}' has no postProcessing/{}",
                                    case_dir.string(), function));
      return out;
    }
  }
  // Time directories in numerical order (a restart writes a new one named by its start time).
  std::vector<std::pair<double, fs::path>> times;
  for (const auto& d : subdirectories(fdir))
    if (const auto t = number(d.filename().string())) times.emplace_back(*t, d);
  std::sort(times.begin(), times.end());
  std::vector<ForceCoeffHistory> parts;
  for (const auto& [t, d] : times) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d))
      if (e.is_regular_file() && is_coefficient_file(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) parts.push_back(read_one(f, diag));
  }
  if (parts.empty()) {
    diag.error(where, fmt::format("no coefficient.dat or forceCoeffs.dat under '{}/<time>/'",
                                  fdir.string()));
    return out;
  }
  // Join in order of first time; a later part replaces what an earlier one wrote from its start.
  std::stable_sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) {
    const double ta = a.values.empty() || a.values[0].empty() ? 0 : a.values[0][0];
    const double tb = b.values.empty() || b.values[0].empty() ? 0 : b.values[0][0];
    return ta < tb;
  });
  out = std::move(parts.front());
  for (std::size_t k = 1; k < parts.size(); ++k) {
    ForceCoeffHistory& p = parts[k];
    if (p.columns != out.columns) {
      diag.error({p.files.front().string(), 0, 0},
                 fmt::format("columns differ from those of '{}'", out.files.front().string()));
      continue;
    }
    if (!p.values[0].empty()) {
      const double t0 = p.values[0][0];
      const auto& time = out.values[0];
      const std::size_t keep = static_cast<std::size_t>(
          std::lower_bound(time.begin(), time.end(), t0) - time.begin());
      for (auto& c : out.values) c.resize(keep);
    }
    for (std::size_t c = 0; c < out.values.size(); ++c)
      out.values[c].insert(out.values[c].end(), p.values[c].begin(), p.values[c].end());
    out.files.push_back(p.files.front());
  }
  return out;
}

std::size_t mser_start(const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n < 4) return 0;
  // Suffix sums: the mean and the sum of squares of x[d..n) for every d in O(n).
  double s = 0, s2 = 0;
  std::vector<double> stat(n / 2 + 1, 0.0);
  for (std::size_t i = n; i-- > 0;) {
    s += x[i];
    s2 += x[i] * x[i];
    if (i <= n / 2) {
      const double m = static_cast<double>(n - i);
      const double ss = std::max(0.0, s2 - s * s / m);
      stat[i] = ss / (m * m);
    }
  }
  return static_cast<std::size_t>(std::min_element(stat.begin(), stat.end()) - stat.begin());
}

namespace {

std::optional<Eigen::Vector3d> unit_vector(config::ConfigReader& r, const std::string& key,
                                           const Eigen::Vector3d& fallback) {
  if (!r.has(key)) {
    r.raw(key);
    return fallback;
  }
  const auto v = r.numbers(key);
  if (v.size() != 3) {
    r.error(key, "expected 3 components [x, y, z] in OpenFOAM coordinates");
    return std::nullopt;
  }
  Eigen::Vector3d e(v[0], v[1], v[2]);
  if (!(e.norm() > 0)) {
    r.error(key, "a zero vector has no direction");
    return std::nullopt;
  }
  return e.normalized();
}

struct Stats {
  double mean = 0, sd = 0;
};
Stats stats(const std::vector<double>& x, std::size_t from) {
  Stats s;
  const std::size_t n = x.size() - from;
  for (std::size_t i = from; i < x.size(); ++i) s.mean += x[i];
  s.mean /= static_cast<double>(n);
  double ss = 0;
  for (std::size_t i = from; i < x.size(); ++i) ss += (x[i] - s.mean) * (x[i] - s.mean);
  s.sd = n > 1 ? std::sqrt(ss / static_cast<double>(n - 1)) : 0.0;
  return s;
}

}  // namespace

OpenFoamTable read_openfoam_table(config::ConfigReader& r, const fs::path& base_dir, double B_m,
                                  double D_m, Diagnostics& diag) {
  OpenFoamTable out;
  CoefficientTable& t = out.table;
  const std::string function = r.string("function", "");
  const double span_m = r.number("span_m", config::positive());
  const std::string alpha_by = r.choice("alpha_by", {"flow", "geometry"});
  const auto w = unit_vector(r, "wind_dir", Eigen::Vector3d::UnitX());
  const auto u = unit_vector(r, "up_dir", Eigen::Vector3d::UnitY());
  std::optional<Eigen::Vector3d> ref;
  if (r.has("reference_point_m")) {
    const auto v = r.numbers("reference_point_m");
    if (v.size() == 3)
      ref = Eigen::Vector3d(v[0], v[1], v[2]);
    else
      r.error("reference_point_m", "expected [x, y, z] in OpenFOAM coordinates (m)");
  }
  const auto from_s = r.optional_number("average_from_s");
  const auto last_s = r.optional_number("average_last_s", config::positive());
  if (from_s && last_s) r.error("average_last_s", "give average_from_s or average_last_s, not both");
  if (w && u && std::abs(w->dot(*u)) > 1e-6)
    r.error("up_dir", "up_dir must be perpendicular to wind_dir");
  const YAML::Node cases = r.raw("cases");
  if (!cases.IsDefined() || !cases.IsSequence() || cases.size() == 0)
    r.error("cases", "expected a list of {alpha_deg: A, dir: CASE_DIRECTORY}, one per angle");
  t.source = "openfoam";
  YAML::Node canonical_cases(YAML::NodeType::Sequence);
  const bool usable = w && u && span_m > 0 && !alpha_by.empty() && cases.IsSequence();
  const Eigen::Vector3d n = usable ? Eigen::Vector3d(u->cross(*w)) : Eigen::Vector3d::UnitZ();
  if (cases.IsSequence()) {
    for (const auto& item : cases) {
      config::ConfigReader c(item, r.file(), diag, "openfoam case");
      const double alpha = c.number("alpha_deg", {-90, 90});
      const std::string dir_text = c.string("dir");
      const SourceLocation dir_at = c.where("dir");
      const SourceLocation alpha_at = c.where("alpha_deg");
      c.finish();
      if (dir_text.empty() || !usable) continue;
      const fs::path dir = base_dir / dir_text;
      YAML::Node cc;
      cc["alpha_deg"] = alpha;
      cc["dir"] = dir.string();
      canonical_cases.push_back(cc);
      const std::size_t errors_before = diag.error_count();
      const ForceCoeffHistory h = read_force_coeffs(dir, function, dir_at, diag);
      for (const auto& f : h.files) out.files.push_back(f);
      if (diag.error_count() > errors_before) continue;
      const SourceLocation file_at{h.files.front().string(), 0, 0};
      auto need_vec = [&](const std::string& k) -> std::optional<Eigen::Vector3d> {
        const auto it = h.vectors.find(k);
        if (it == h.vectors.end()) {
          diag.error(file_at, fmt::format("header has no '{}'", k));
          return std::nullopt;
        }
        return it->second;
      };
      auto need_num = [&](const std::string& k) -> double {
        const auto it = h.scalars.find(k);
        if (it == h.scalars.end()) {
          diag.error(file_at, fmt::format("header has no '{}'", k));
          return 1;  // reported; keeps the checks below quiet
        }
        if (!(it->second > 0))
          diag.error(file_at, fmt::format("header value {} = {} must be > 0", k, it->second));
        return it->second;
      };
      const auto drag = need_vec("dragDir"), lift = need_vec("liftDir"), cofr = need_vec("CofR");
      const double lRef = need_num("lRef"), Aref = need_num("Aref");
      const int iCd = h.column("Cd"), iCl = h.column("Cl");
      if (iCd < 0 || iCl < 0)
        diag.error(file_at, fmt::format("no Cd or Cl column (header: {})", fmt::join(h.columns, " ")));
      // The moment column whose axis is the nose-up axis n (either sign).
      int iCm = -1;
      double cm_sign = 0;
      const std::pair<const char*, const char*> moments[] = {
          {"CmPitch", "pitchAxis"}, {"Cm", "pitchAxis"}, {"CmRoll", "rollAxis"}, {"CmYaw", "yawAxis"}};
      for (const auto& [col, axis] : moments) {
        const int i = h.column(col);
        const auto a = h.vectors.find(axis);
        if (i < 0 || a == h.vectors.end()) continue;
        const double c = a->second.normalized().dot(n);
        if (std::abs(c) > 1 - 1e-6) {
          iCm = i;
          cm_sign = c > 0 ? 1 : -1;
          break;
        }
      }
      if (iCm < 0)
        diag.error(file_at, fmt::format("no moment column about the nose-up axis ({} {} {}) = "
                                        "up_dir x wind_dir: check pitchAxis in the header",
                                        n[0], n[1], n[2]));
      if (drag && lift && (std::abs(drag->dot(n)) > 1e-6 || std::abs(lift->dot(n)) > 1e-6))
        diag.error(file_at, "dragDir and liftDir must lie in the plane of wind_dir and up_dir "
                            "(a 2-D section)");
      if (diag.error_count() > errors_before) continue;
      Eigen::Matrix2d A;
      A << drag->dot(*w), drag->dot(*u), lift->dot(*w), lift->dot(*u);
      if (std::abs(A.determinant()) < 1e-9) {
        diag.error(file_at, "dragDir and liftDir are parallel: the force cannot be rebuilt");
        continue;
      }
      const Eigen::Matrix2d Ainv = A.inverse();
      const double a = alpha * std::numbers::pi / 180.0;
      const Eigen::Vector3d eD = alpha_by == "flow" ? Eigen::Vector3d(std::cos(a) * *w + std::sin(a) * *u) : *w;
      const Eigen::Vector3d eL = alpha_by == "flow" ? Eigen::Vector3d(-std::sin(a) * *w + std::cos(a) * *u) : *u;
      const Eigen::Vector3d arm = (*cofr - ref.value_or(*cofr)) / lRef;
      const std::vector<double>& time = h.values[0];
      const std::size_t rows = time.size();
      std::vector<double> cd(rows), cl(rows), cm(rows);
      for (std::size_t k = 0; k < rows; ++k) {
        const Eigen::Vector2d ab = Ainv * Eigen::Vector2d(h.values[static_cast<std::size_t>(iCd)][k],
                                                          h.values[static_cast<std::size_t>(iCl)][k]);
        const Eigen::Vector3d f = ab[0] * *w + ab[1] * *u;  // F / (q Aref)
        const double m = cm_sign * h.values[static_cast<std::size_t>(iCm)][k] + arm.cross(f).dot(n);
        cd[k] = f.dot(eD) * Aref / (span_m * D_m);
        cl[k] = f.dot(eL) * Aref / (span_m * B_m);
        cm[k] = m * Aref * lRef / (span_m * B_m * B_m);
      }
      // The averaging window.
      std::size_t start = 0;
      std::string how;
      if (from_s || last_s) {
        const double t0 = from_s ? *from_s : (rows ? time.back() - *last_s : 0);
        start = static_cast<std::size_t>(std::lower_bound(time.begin(), time.end(), t0) - time.begin());
        how = from_s ? fmt::format("from {} s", *from_s) : fmt::format("last {} s", *last_s);
      } else {
        start = std::max({mser_start(cd), mser_start(cl), mser_start(cm)});
        how = "automatic (MSER)";
      }
      if (rows < 2 || start + 2 > rows) {
        diag.error(from_s || last_s ? r.where(from_s ? "average_from_s" : "average_last_s") : dir_at,
                   fmt::format("case alpha = {} deg: fewer than 2 samples in the averaging window "
                               "({} rows, t = {} .. {} s)",
                               alpha, rows, rows ? time.front() : 0.0, rows ? time.back() : 0.0));
        continue;
      }
      const Stats sd = stats(cd, start), sl = stats(cl, start), sm = stats(cm, start);
      t.alpha_deg.push_back(alpha);
      t.CD.push_back(sd.mean);
      t.CL.push_back(sl.mean);
      t.CM.push_back(sm.mean);
      t.CD_std.push_back(sd.sd);
      t.CL_std.push_back(sl.sd);
      t.CM_std.push_back(sm.sd);
      t.row_where.push_back(alpha_at);
      out.notes.push_back(fmt::format(
          "openfoam alpha = {} deg ({}): averaged over t = [{}, {}] s, {} of {} samples, {}; "
          "CD = {:.6g} +- {:.3g}, CL = {:.6g} +- {:.3g}, CM = {:.6g} +- {:.3g} (mean +- sd)",
          alpha, h.files.front().string(), time[start], time.back(), rows - start, rows, how,
          sd.mean, sd.sd, sl.mean, sl.sd, sm.mean, sm.sd));
      if (!(from_s || last_s) && start == rows / 2)
        diag.warning(dir_at, fmt::format(
            "openfoam case alpha = {} deg: the automatic averaging window starts at the middle "
            "of the history (its latest allowed start): the run may not have converged; check "
            "the history or set average_from_s",
            alpha));
    }
  }
  YAML::Node& c = out.canonical;
  c["cases"] = canonical_cases;
  c["function"] = function;
  c["span_m"] = span_m;
  c["alpha_by"] = alpha_by;
  // The directions as written (a scaled vector is the same direction, but recording the text is
  // what makes every edit of the key a new task key; a recompute is the only cost).
  if (w) c["wind_dir"] = r.has("wind_dir") ? r.numbers("wind_dir") : std::vector<double>{(*w)[0], (*w)[1], (*w)[2]};
  if (u) c["up_dir"] = r.has("up_dir") ? r.numbers("up_dir") : std::vector<double>{(*u)[0], (*u)[1], (*u)[2]};
  if (ref) c["reference_point_m"] = std::vector<double>{(*ref)[0], (*ref)[1], (*ref)[2]};
  if (from_s) c["average_from_s"] = *from_s;
  if (last_s) c["average_last_s"] = *last_s;
  return out;
}

}  // namespace wvbi::aero
