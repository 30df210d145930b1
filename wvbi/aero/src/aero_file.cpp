// aero.h5 and the aero CSV summaries (docs/formats.md, "Deck aerodynamic coefficients").
#include "wvbi/aero/aero_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "meshio/atomic_file.hpp"

namespace wvbi::aero {

namespace {

using Vec = Eigen::Map<const Eigen::VectorXd>;
Vec view(const std::vector<double>& v) { return Vec(v.data(), static_cast<Eigen::Index>(v.size())); }

std::vector<double> to_std(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

void require_finite(const std::vector<double>& v, const std::string& what) {
  for (double x : v)
    if (!std::isfinite(x))
      throw std::runtime_error(fmt::format("aero: refusing to write a non-finite {}", what));
}
void require_finite(double x, const std::string& what) { require_finite(std::vector{x}, what); }

const char* kNames[3] = {"CD", "CL", "CM"};
const char* kSlopeNames[3] = {"dCD_per_rad", "dCL_per_rad", "dCM_per_rad"};

void check_before_write(const AeroModel& m) {
  for (const Section& s : m.sections) {
    const std::string p = "value in section '" + s.name + "'";
    require_finite(s.table.alpha_deg, p);
    require_finite(s.table.CD, p);
    require_finite(s.table.CL, p);
    require_finite(s.table.CM, p);
    require_finite(s.table.CD_std, p);
    require_finite(s.table.CL_std, p);
    require_finite(s.table.CM_std, p);
    const DeckCoefficients& c = s.at_alpha_s;
    require_finite(
        {c.B_m, c.D_m, c.CD, c.CL, c.CM, c.dCD, c.dCL, c.dCM, s.alpha_s_deg, s.fit_half_width_deg},
        p);
    for (const auto& f : s.fit) {
      require_finite(f.alpha_deg, p);
      require_finite(f.value, p);
      require_finite(f.slope_per_rad, p);
    }
  }
  for (const DeckRule& r : m.deck) {
    require_finite(r.x_min_m, "deck rule x range");
    require_finite(r.x_max_m, "deck rule x range");
  }
}

}  // namespace

void write_aero_file(const AeroModel& m, const std::string& path, const h5::Provenance& prov_in) {
  check_before_write(m);
  h5::Provenance prov = prov_in;
  prov.extra["stage"] = std::string("aero");
  prov.extra["config_yaml"] = m.config_yaml;
  prov.extra["axes"] = std::string(
      "wind axes: drag +y along the across-deck wind, lift +z up, moment nose-up, alpha nose-up "
      "(docs/conventions.md)");

  auto lock = h5::lock();
  h5::OutputFile out(path);  // in memory until commit(): no partial file, ever
  H5::H5File& f = out.file();
  h5::write_provenance(f, prov);
  h5::write_schema(f, kAeroSchema);
  H5::Group root = f.openGroup("/");
  H5::Group sections = h5::ensure_group(root, "sections");
  std::vector<std::string> names;
  for (const Section& s : m.sections) names.push_back(s.name);
  h5::write_strings(sections, "names", names);
  for (const Section& s : m.sections) {
    H5::Group g = h5::ensure_group(sections, s.name);
    h5::set_attrs(g, {{"B_m", s.B_m},
                      {"D_m", s.D_m},
                      {"alpha_s_deg", s.alpha_s_deg},
                      {"slope_half_width_deg", s.slope.half_width_deg},
                      {"slope_degree", static_cast<std::int64_t>(s.slope.degree)},
                      {"fit_points", static_cast<std::int64_t>(s.fit_points)},
                      {"fit_half_width_deg", s.fit_half_width_deg},
                      {"input_axes", s.input_axes},
                      {"source", s.table.source}});
    const CoefficientTable& t = s.table;
    h5::write_vector(g, "alpha_deg", view(t.alpha_deg), "deg");
    h5::write_vector(g, "CD", view(t.CD), "1", {{"reference", std::string("D")}});
    h5::write_vector(g, "CL", view(t.CL), "1", {{"reference", std::string("B")}});
    h5::write_vector(g, "CM", view(t.CM), "1", {{"reference", std::string("B^2")}});
    if (t.has_spread()) {
      const h5::Attrs spread{{"description", std::string("standard deviation over the averaging "
                                                         "window of the source")}};
      h5::write_vector(g, "CD_std", view(t.CD_std), "1", spread);
      h5::write_vector(g, "CL_std", view(t.CL_std), "1", spread);
      h5::write_vector(g, "CM_std", view(t.CM_std), "1", spread);
    }
    const DeckCoefficients& c = s.at_alpha_s;
    H5::Group a = h5::ensure_group(g, "at_alpha_s");
    h5::set_attrs(a, {{"CD", c.CD},
                      {"CL", c.CL},
                      {"CM", c.CM},
                      {"dCD_per_rad", c.dCD},
                      {"dCL_per_rad", c.dCL},
                      {"dCM_per_rad", c.dCM}});
    H5::Group fit = h5::ensure_group(g, "fit");
    h5::write_vector(fit, "alpha_deg", view(s.fit[0].alpha_deg), "deg");
    for (int k = 0; k < 3; ++k) {
      h5::write_vector(fit, kNames[k], view(s.fit[k].value), "1");
      h5::write_vector(fit, kSlopeNames[k], view(s.fit[k].slope_per_rad), "1/rad");
    }
  }
  H5::Group deck = h5::ensure_group(root, "deck");
  std::vector<std::string> sec, to, set;
  std::vector<std::int64_t> has_x;
  Eigen::VectorXd xmin(static_cast<Eigen::Index>(m.deck.size())), xmax(xmin.size());
  for (std::size_t i = 0; i < m.deck.size(); ++i) {
    const DeckRule& r = m.deck[i];
    sec.push_back(r.section);
    to.push_back(r.to);
    set.push_back(r.node_set);
    has_x.push_back(r.has_x_range ? 1 : 0);
    xmin[static_cast<Eigen::Index>(i)] = r.x_min_m;
    xmax[static_cast<Eigen::Index>(i)] = r.x_max_m;
  }
  h5::write_strings(deck, "section", sec);
  h5::write_strings(deck, "to", to);
  h5::write_strings(deck, "node_set", set);
  h5::write_ints(deck, "has_x_range", has_x);
  h5::write_vector(deck, "x_min_m", xmin, "m");
  h5::write_vector(deck, "x_max_m", xmax, "m");
  out.commit();
}

AeroModel read_aero_file(const std::string& path) {
  auto lock = h5::lock();
  H5::H5File f = h5::open_file(path);
  H5::Group root = f.openGroup("/");
  auto fail = [&](const std::string& why) {
    return std::runtime_error(fmt::format("{}: not a valid aero file: {}", path, why));
  };
  h5::check_schema(f, path, kAeroSchema);
  AeroModel m;
  if (h5::has_attr(root, "config_yaml")) m.config_yaml = h5::attr_string(root, "config_yaml");
  try {
    H5::Group sections = root.openGroup("sections");
    for (const std::string& name : h5::read_strings(sections, "names")) {
      Section s;
      s.name = name;
      H5::Group g = sections.openGroup(name);
      s.B_m = h5::attr_double(g, "B_m");
      s.D_m = h5::attr_double(g, "D_m");
      s.alpha_s_deg = h5::attr_double(g, "alpha_s_deg");
      s.slope.half_width_deg = h5::attr_double(g, "slope_half_width_deg");
      s.slope.degree = static_cast<int>(h5::attr_int(g, "slope_degree"));
      s.fit_points = static_cast<int>(h5::attr_int(g, "fit_points"));
      s.fit_half_width_deg = h5::attr_double(g, "fit_half_width_deg");
      s.input_axes = h5::attr_string(g, "input_axes");
      CoefficientTable& t = s.table;
      t.source = h5::attr_string(g, "source");
      t.alpha_deg = to_std(h5::read_vector(g, "alpha_deg"));
      t.CD = to_std(h5::read_vector(g, "CD"));
      t.CL = to_std(h5::read_vector(g, "CL"));
      t.CM = to_std(h5::read_vector(g, "CM"));
      if (h5::exists(g, "CD_std")) {
        t.CD_std = to_std(h5::read_vector(g, "CD_std"));
        t.CL_std = to_std(h5::read_vector(g, "CL_std"));
        t.CM_std = to_std(h5::read_vector(g, "CM_std"));
      }
      const std::size_t n = t.alpha_deg.size();
      if (t.CD.size() != n || t.CL.size() != n || t.CM.size() != n ||
          (t.has_spread() && (t.CD_std.size() != n || t.CL_std.size() != n || t.CM_std.size() != n)))
        throw fail("section '" + name + "': columns of different lengths");
      H5::Group a = g.openGroup("at_alpha_s");
      DeckCoefficients& c = s.at_alpha_s;
      c.B_m = s.B_m;
      c.D_m = s.D_m;
      c.CD = h5::attr_double(a, "CD");
      c.CL = h5::attr_double(a, "CL");
      c.CM = h5::attr_double(a, "CM");
      c.dCD = h5::attr_double(a, "dCD_per_rad");
      c.dCL = h5::attr_double(a, "dCL_per_rad");
      c.dCM = h5::attr_double(a, "dCM_per_rad");
      H5::Group fit = g.openGroup("fit");
      const std::vector<double> fa = to_std(h5::read_vector(fit, "alpha_deg"));
      for (int k = 0; k < 3; ++k) {
        s.fit[k].alpha_deg = fa;
        s.fit[k].value = to_std(h5::read_vector(fit, kNames[k]));
        s.fit[k].slope_per_rad = to_std(h5::read_vector(fit, kSlopeNames[k]));
        if (s.fit[k].value.size() != fa.size() || s.fit[k].slope_per_rad.size() != fa.size())
          throw fail("section '" + name + "': fitted curves of different lengths");
      }
      m.sections.push_back(std::move(s));
    }
    H5::Group deck = root.openGroup("deck");
    const auto sec = h5::read_strings(deck, "section");
    const auto to = h5::read_strings(deck, "to");
    const auto set = h5::read_strings(deck, "node_set");
    const auto has_x = h5::read_ints(deck, "has_x_range");
    const Eigen::VectorXd xmin = h5::read_vector(deck, "x_min_m");
    const Eigen::VectorXd xmax = h5::read_vector(deck, "x_max_m");
    const std::size_t n = sec.size();
    if (to.size() != n || set.size() != n || has_x.size() != n ||
        static_cast<std::size_t>(xmin.size()) != n || static_cast<std::size_t>(xmax.size()) != n)
      throw fail("/deck: datasets of different lengths");
    for (std::size_t i = 0; i < n; ++i) {
      DeckRule r;
      r.section = sec[i];
      r.to = to[i];
      r.node_set = set[i];
      r.has_x_range = has_x[i] != 0;
      r.x_min_m = xmin[static_cast<Eigen::Index>(i)];
      r.x_max_m = xmax[static_cast<Eigen::Index>(i)];
      if (!m.find(r.section) || (r.interpolates() && !m.find(r.to)))
        throw fail(fmt::format("/deck rule {} names a section that is not in /sections", i));
      if (r.interpolates() && !(r.has_x_range && r.x_max_m > r.x_min_m))
        throw fail(fmt::format("/deck rule {} interpolates without an x range", i));
      m.deck.push_back(std::move(r));
    }
  } catch (const H5::Exception& e) {
    throw fail(e.getDetailMsg());
  }
  return m;
}

namespace {

// Shortest text that reads back to the same double (exact, and 1.3 stays "1.3").
std::string num(double v) { return fmt::format("{}", v); }

void write_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, text);  // meshio/atomic_file.hpp: checked, fsync'ed, renamed
}

}  // namespace

std::string format_table_csv(const AeroModel& m) {
  std::string s = "section,alpha_deg,CD,CL,CM,CD_std,CL_std,CM_std\n";
  for (const Section& sec : m.sections) {
    const CoefficientTable& t = sec.table;
    for (std::size_t i = 0; i < t.size(); ++i) {
      s += fmt::format("{},{},{},{},{}", sec.name, num(t.alpha_deg[i]), num(t.CD[i]),
                       num(t.CL[i]), num(t.CM[i]));
      if (t.has_spread())
        s += fmt::format(",{},{},{}\n", num(t.CD_std[i]), num(t.CL_std[i]), num(t.CM_std[i]));
      else
        s += ",,,\n";
    }
  }
  return s;
}

std::string format_fit_csv(const AeroModel& m) {
  std::string s = "section,alpha_deg,CD,CL,CM,dCD_per_rad,dCL_per_rad,dCM_per_rad\n";
  for (const Section& sec : m.sections)
    for (std::size_t i = 0; i < sec.fit[0].alpha_deg.size(); ++i)
      s += fmt::format("{},{},{},{},{},{},{},{}\n", sec.name, num(sec.fit[0].alpha_deg[i]),
                       num(sec.fit[0].value[i]), num(sec.fit[1].value[i]),
                       num(sec.fit[2].value[i]), num(sec.fit[0].slope_per_rad[i]),
                       num(sec.fit[1].slope_per_rad[i]), num(sec.fit[2].slope_per_rad[i]));
  return s;
}

std::string format_alpha_s_csv(const AeroModel& m) {
  std::string s =
      "section,alpha_s_deg,B_m,D_m,CD,CL,CM,dCD_per_rad,dCL_per_rad,dCM_per_rad,fit_points,"
      "fit_half_width_deg\n";
  for (const Section& sec : m.sections) {
    const DeckCoefficients& c = sec.at_alpha_s;
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", sec.name, num(sec.alpha_s_deg),
                     num(c.B_m), num(c.D_m), num(c.CD), num(c.CL), num(c.CM), num(c.dCD),
                     num(c.dCL), num(c.dCM), sec.fit_points, num(sec.fit_half_width_deg));
  }
  return s;
}

std::vector<std::string> aero_csv_paths(const std::string& prefix) {
  return {prefix + "_table.csv", prefix + "_fit.csv", prefix + "_alpha_s.csv"};
}

std::vector<std::string> write_aero_csv(const AeroModel& m, const std::string& prefix) {
  const std::vector<std::string> paths = aero_csv_paths(prefix);
  write_atomically(paths[0], format_table_csv(m));
  write_atomically(paths[1], format_fit_csv(m));
  write_atomically(paths[2], format_alpha_s_csv(m));
  return paths;
}

namespace {
// For display at 5 decimals only: a slope of 1e-16 (the fit of an even curve) shows as 0, not -0.
double shown(double v) { return std::abs(v) < 5e-6 ? 0.0 : v; }
}  // namespace

std::string format_alpha_s_table(const AeroModel& m) {
  std::string out = fmt::format("{:<10} {:>9} {:>7} {:>6} {:>10} {:>10} {:>10} {:>11} {:>11} {:>11}\n",
                                "section", "alpha_s", "B_m", "D_m", "CD", "CL", "CM", "dCD/rad",
                                "dCL/rad", "dCM/rad");
  for (const Section& s : m.sections) {
    const DeckCoefficients& c = s.at_alpha_s;
    out += fmt::format("{:<10} {:>9.3f} {:>7.3f} {:>6.3f} {:>10.5f} {:>10.5f} {:>10.5f} "
                       "{:>11.5f} {:>11.5f} {:>11.5f}\n",
                       s.name, s.alpha_s_deg, c.B_m, c.D_m, shown(c.CD), shown(c.CL), shown(c.CM),
                       shown(c.dCD), shown(c.dCL), shown(c.dCM));
  }
  return out;
}

}  // namespace wvbi::aero
