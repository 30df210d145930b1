#include "wvbi/aero/aero_plot.hpp"

#include <fmt/format.h>

#include "meshio/gnuplot.hpp"

namespace wvbi::aero {

namespace {
const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
}

std::vector<std::string> aero_plot_paths(const std::string& prefix) {
  return {prefix + "_CD.svg", prefix + "_CL.svg", prefix + "_CM.svg", prefix + "_slopes.svg"};
}

std::vector<std::string> write_aero_plots(const AeroModel& m, const std::string& prefix) {
  std::vector<std::string> paths;
  const char* names[3] = {"CD", "CL", "CM"};
  const char* refs[3] = {"drag, per D", "lift, per B", "moment nose-up, per B^2"};
  for (int k = 0; k < 3; ++k) {
    plot::Figure f;
    f.title = fmt::format("{} ({}) against the angle of attack, wind axes", names[k], refs[k]);
    f.xlabel = "alpha (deg, nose-up)";
    f.ylabel = names[k];
    for (std::size_t i = 0; i < m.sections.size(); ++i) {
      const Section& s = m.sections[i];
      const std::string colour = kColours[i % 6];
      const CoefficientTable& t = s.table;
      const std::vector<double>* col[3] = {&t.CD, &t.CL, &t.CM};
      const std::vector<double>* spread[3] = {&t.CD_std, &t.CL_std, &t.CM_std};
      plot::Series pts;
      pts.title = fmt::format("{} table ({})", s.name, t.source.substr(0, t.source.find(':')));
      pts.x = t.alpha_deg;
      pts.y = *col[k];
      pts.style = plot::Series::Style::Points;
      pts.colour = colour;
      if (t.has_spread()) {
        for (std::size_t j = 0; j < t.size(); ++j) {
          pts.y_low.push_back((*col[k])[j] - (*spread[k])[j]);
          pts.y_high.push_back((*col[k])[j] + (*spread[k])[j]);
        }
      }
      f.series.push_back(std::move(pts));
      plot::Series fit;
      fit.title = fmt::format("{} fit (degree {}, +-{} deg)", s.name, s.slope.degree,
                              s.slope.half_width_deg);
      fit.x = s.fit[k].alpha_deg;
      fit.y = s.fit[k].value;
      fit.colour = colour;
      f.series.push_back(std::move(fit));
      // α_s: the tangent of the fit over ±2° (what the LQS model of Eq. 19-20 linearises).
      const DeckCoefficients& c = s.at_alpha_s;
      const double v[3] = {c.CD, c.CL, c.CM}, d[3] = {c.dCD, c.dCL, c.dCM};
      plot::Series tangent;
      tangent.title = fmt::format("{} tangent at alpha_s = {} deg", s.name, s.alpha_s_deg);
      for (double da : {-2.0, 2.0}) {
        tangent.x.push_back(s.alpha_s_deg + da);
        tangent.y.push_back(v[k] + d[k] * da * 3.14159265358979323846 / 180.0);
      }
      tangent.colour = colour;
      tangent.dashed = true;
      f.series.push_back(std::move(tangent));
    }
    const std::string p = fmt::format("{}_{}.svg", prefix, names[k]);
    plot::write_svg(f, p);
    paths.push_back(p);
  }
  plot::Figure f;
  f.title = "Fitted slopes dC/dalpha (per rad)";
  f.xlabel = "alpha (deg, nose-up)";
  f.ylabel = "dC/dalpha (1/rad)";
  for (std::size_t i = 0; i < m.sections.size(); ++i) {
    const Section& s = m.sections[i];
    for (int k = 0; k < 3; ++k) {
      plot::Series sl;
      sl.title = fmt::format("{} d{}", s.name, names[k]);
      sl.x = s.fit[k].alpha_deg;
      sl.y = s.fit[k].slope_per_rad;
      sl.colour = kColours[(3 * i + static_cast<std::size_t>(k)) % 6];
      sl.dashed = i % 2 == 1;
      f.series.push_back(std::move(sl));
    }
  }
  const std::string p = prefix + "_slopes.svg";
  plot::write_svg(f, p);
  paths.push_back(p);
  return paths;
}

}  // namespace wvbi::aero
