#include "wvbi/report/report_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wvbi::report {

namespace {

constexpr const char* kRatioColour[3] = {"#d62728", "#1f77b4", "#2ca02c"};  // η_o, η_s, η_y
constexpr const char* kRatioLabel[3] = {"eta_o (overturning)", "eta_s (side-slip)", "eta_y (yawing)"};
constexpr const char* kComponentColour[3] = {"#1f77b4", "#d62728", "#2ca02c"};
constexpr std::size_t kPlotBuckets = 1500;  // ≤ 3000 points per plotted history

std::vector<double> to_vector(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return {v.data(), v.data() + v.size()};
}

plot::Series series(std::string title, std::vector<double> x, std::vector<double> y,
                    const std::string& colour, bool dashed = false) {
  plot::Series s;
  s.title = std::move(title);
  s.x = std::move(x);
  s.y = std::move(y);
  s.colour = colour;
  s.dashed = dashed;
  return s;
}

plot::Series thinned(std::string title, std::vector<double> x, std::vector<double> y,
                     const std::string& colour, bool dashed = false) {
  thin_for_plot(x, y, kPlotBuckets);
  return series(std::move(title), std::move(x), std::move(y), colour, dashed);
}

// Colour of the k-th of n lines (β groups, wheels): a fixed palette, cycled.
const char* palette(std::size_t k) {
  static constexpr const char* p[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                      "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return p[k % 8];
}

}  // namespace

void thin_for_plot(std::vector<double>& x, std::vector<double>& y, std::size_t buckets) {
  if (x.size() != y.size()) throw std::invalid_argument("thin_for_plot: x and y differ in length");
  if (buckets == 0 || x.size() <= 2 * buckets) return;
  std::vector<double> tx, ty;
  tx.reserve(2 * buckets);
  ty.reserve(2 * buckets);
  const std::size_t n = x.size();
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;
    std::size_t imin = lo, imax = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      // Non-finite values are left for the plot to drop; they never become an extreme.
      if (!std::isfinite(y[i])) continue;
      if (!std::isfinite(y[imin]) || y[i] < y[imin]) imin = i;
      if (!std::isfinite(y[imax]) || y[i] > y[imax]) imax = i;
    }
    const std::size_t first = std::min(imin, imax), second = std::max(imin, imax);
    tx.push_back(x[first]);
    ty.push_back(y[first]);
    if (second != first) {
      tx.push_back(x[second]);
      ty.push_back(y[second]);
    }
  }
  x = std::move(tx);
  y = std::move(ty);
}

plot::Figure risk_figure(const std::vector<study::AngleStatistics>& by_angle,
                         const std::vector<study::CrossingPeaks>& crossings) {
  if (by_angle.empty()) throw std::invalid_argument("report: the aggregate holds no angle");
  plot::Figure f;
  f.title = "Peak accident risk ratios against the wind incidence angle (paper Fig. 16)";
  f.xlabel = "wind incidence angle beta (deg)";
  f.ylabel = "peak risk ratio eta (1)";
  for (std::size_t r = 0; r < 3; ++r) {
    plot::Series s;
    s.title = std::string(kRatioLabel[r]) + ": mean +/- 1 sigma over records";
    s.colour = kRatioColour[r];
    s.style = plot::Series::Style::LinesPoints;
    for (const auto& a : by_angle) {
      s.x.push_back(a.beta_deg);
      s.y.push_back(a.mean[r]);
      s.y_low.push_back(a.mean[r] - a.stddev[r]);
      s.y_high.push_back(a.mean[r] + a.stddev[r]);
    }
    f.series.push_back(std::move(s));
  }
  for (std::size_t r = 0; r < 3 && !crossings.empty(); ++r) {
    plot::Series p;
    p.title = "";  // the points share the line's legend entry
    p.colour = kRatioColour[r];
    p.style = plot::Series::Style::Points;
    for (const auto& c : crossings) {
      p.x.push_back(c.beta_deg);
      p.y.push_back(c.peak[r]);
    }
    f.series.push_back(std::move(p));
  }
  return f;
}

plot::Figure spectra_figure(const wind::NodeSpectra& s, double beta_deg) {
  plot::Figure f;
  f.title = fmt::format("Reduced spectra at x = {:.1f} m, z = {:.1f} m, beta = {:g} deg (paper Fig. 8)",
                        s.x_m, s.z_m, beta_deg);
  f.xlabel = "reduced frequency f L / U (1)";
  f.ylabel = "f G(f) / sigma^2 (1)";
  f.logx = f.logy = true;
  static constexpr const char* names[3] = {"u-hat (along-flow)", "v-hat (across-flow)", "w-hat (vertical)"};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& m = s.measured[k];
    std::vector<double> x, y, yt;
    const double scale = s.length_m[k] / s.U_mps, var = s.sigma_mps[k] * s.sigma_mps[k];
    for (std::size_t i = 0; i < m.f_hz.size(); ++i) {
      x.push_back(m.f_hz[i] * scale);
      y.push_back(m.f_hz[i] * m.psd[i] / var);
      yt.push_back(m.f_hz[i] * s.target[k][i] / var);
    }
    f.series.push_back(series(fmt::format("{}: Welch, {} segments", names[k], m.segments), x, y,
                              kComponentColour[k]));
    f.series.push_back(series(std::string(names[k]) + ": target", x, yt, kComponentColour[k], true));
  }
  return f;
}

plot::Figure coherence_figure(const wind::PairCoherence& p, double beta_deg, long long id_a,
                              long long id_b) {
  plot::Figure f;
  f.title = fmt::format("Coherence of nodes {} and {} ({:.1f} m apart), beta = {:g} deg (paper Fig. 12)",
                        id_a, id_b, p.distance_m, beta_deg);
  f.xlabel = "frequency f (Hz)";
  f.ylabel = "root coherence (1)";
  f.logx = true;
  f.yrange = std::make_pair(0.0, 1.05);
  f.series.push_back(series(fmt::format("u-hat at the GP (lags removed), Welch, {} segments", p.gp_u.segments),
                            p.gp_u.f_hz, p.gp_u.coherence, "#1f77b4"));
  f.series.push_back(series("u at the SP (across-deck), Welch", p.sp_u.f_hz, p.sp_u.coherence, "#ff7f0e"));
  f.series.push_back(series("target gamma-hat, Eq. (8)", p.gp_u.f_hz, p.target_projected, "#000000", true));
  f.series.push_back(series("gamma, Eq. (8) at beta = 90 deg", p.gp_u.f_hz, p.target_normal, "#888888", true));
  return f;
}

plot::Figure deck_peak_figure(const std::vector<DeckPeaks>& groups, const std::string& dof) {
  if (groups.empty()) throw std::invalid_argument("report: no buffeting run to plot");
  plot::Figure f;
  const bool lateral = dof == "p";
  if (!lateral && dof != "h") throw std::invalid_argument("report: deck DOF must be p or h");
  f.title = lateral ? "Peak lateral deck displacement r_y along the deck (paper Fig. 14)"
                    : "Peak vertical deck displacement r_z along the deck (paper Fig. 14)";
  f.xlabel = "x along the deck (m)";
  f.ylabel = lateral ? "peak |r_y| (m)" : "peak |r_z| (m)";
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& d = groups[g];
    plot::Series s = series(fmt::format("beta = {:g} deg ({} run{}{})", d.beta_deg, d.runs,
                                        d.runs == 1 ? "" : "s", d.runs > 1 ? ", mean +/- 1 sigma" : ""),
                            d.x_m, d.mean, palette(g));
    if (d.runs > 1) {
      for (std::size_t i = 0; i < d.mean.size(); ++i) {
        s.y_low.push_back(d.mean[i] - d.std[i]);
        s.y_high.push_back(d.mean[i] + d.std[i]);
      }
    }
    f.series.push_back(std::move(s));
  }
  return f;
}

std::vector<plot::Figure> crossing_figures(const vbi::VehicleHistory& h, const vbi::RiskHistory& r,
                                           const vbi::VehicleInfo& v) {
  if (h.steps <= 1) throw std::invalid_argument("report: the vehicle's history has fewer than two steps");
  const std::vector<double> x = to_vector(h.x_ref_m);
  const std::string who = fmt::format("'{}' at {:.1f} km/h", v.name, v.speed_mps * 3.6);
  const std::string xlabel = "x of the vehicle's reference point along the deck (m)";
  std::vector<plot::Figure> figs;

  plot::Figure psi;
  psi.title = "Relative wind angle on " + who + " (paper Fig. 15a-c, Eq. 4)";
  psi.xlabel = xlabel;
  psi.ylabel = "psi (deg)";
  std::vector<double> deg(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) deg[i] = h.psi_rad[static_cast<Eigen::Index>(i)] * 180.0 / std::numbers::pi;
  psi.series.push_back(thinned("psi", x, deg, "#1f77b4"));
  figs.push_back(std::move(psi));

  plot::Figure ur;
  ur.title = "Relative wind speed on " + who + " (paper Fig. 15d-f, Eq. 3)";
  ur.xlabel = xlabel;
  ur.ylabel = "U_r (m/s)";
  ur.series.push_back(thinned("U_r", x, to_vector(h.U_r_mps), "#1f77b4"));
  figs.push_back(std::move(ur));

  const auto wheels = static_cast<std::size_t>(h.Fz_n.cols());
  auto wheel_name = [&](std::size_t w) {
    return w < v.wheel_names.size() ? v.wheel_names[w] : fmt::format("wheel {}", w + 1);
  };
  plot::Figure fy;
  fy.title = "Lateral wheel forces F_cY of " + who + " (paper Fig. 15g-i)";
  fy.xlabel = xlabel;
  fy.ylabel = "F_cY (kN), + to the vehicle's left";
  std::vector<double> total(x.size(), 0.0), side(x.size());
  for (std::size_t w = 0; w < wheels; ++w) {
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      y[i] = h.Fy_n(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(w)) / 1e3;
      total[i] += y[i];
    }
    fy.series.push_back(thinned(wheel_name(w), x, y, palette(w)));
  }
  for (std::size_t i = 0; i < x.size(); ++i) side[i] = h.side_force_n[static_cast<Eigen::Index>(i)] / 1e3;
  fy.series.push_back(thinned("sum over wheels", x, total, "#000000"));
  fy.series.push_back(thinned("|side force of the wind| (Eq. 1a)", x, side, "#888888", true));
  figs.push_back(std::move(fy));

  plot::Figure fz;
  fz.title = "Vertical wheel forces F_cZ of " + who + " (paper Fig. 15j-l)";
  fz.xlabel = xlabel;
  fz.ylabel = "F_cZ (kN), + in compression";
  for (std::size_t w = 0; w < wheels; ++w) {
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
      y[i] = h.Fz_n(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(w)) / 1e3;
    fz.series.push_back(thinned(wheel_name(w), x, y, palette(w)));
  }
  figs.push_back(std::move(fz));

  plot::Figure eta;
  eta.title = "Accident risk ratios of " + who + " (paper Fig. 15m-o, Eq. 28)";
  eta.xlabel = xlabel;
  eta.ylabel = "eta (1); >= 1: accident";
  const Eigen::VectorXd* ratios[3] = {&r.eta_o, &r.eta_s, &r.eta_y};
  for (std::size_t k = 0; k < 3; ++k) {
    // Off the deck the ratios are not part of the risk (docs/vbi.md): drawn only on the deck.
    std::vector<double> y = to_vector(*ratios[k]);
    for (std::size_t i = 0; i < y.size(); ++i)
      if (i >= h.on_deck.size() || !h.on_deck[i]) y[i] = std::nan("");
    eta.series.push_back(thinned(kRatioLabel[k], x, y, kRatioColour[k]));
  }
  figs.push_back(std::move(eta));
  return figs;
}

}  // namespace wvbi::report
