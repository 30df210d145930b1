// Key figures per kind of output for `wvbi regress` (docs/study.md "Key figures").
#include "wvbi/study/key_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "modal/modal_basis.hpp"
#include "wvbi/buffeting/buffeting_h5.hpp"
#include "wvbi/road/road_h5.hpp"
#include "wvbi/study/aggregate.hpp"
#include "wvbi/vbi/vbi_h5.hpp"
#include "wvbi/wind/wind_h5.hpp"

namespace wvbi::study {

namespace {

// Tolerances. Every stage gives the same bytes for any thread count on one build, so drifts
// come from code changes or from another compiler/library build (FFTW codelets, vectorised
// sums): relative 1e-9 for closed-form-like results (frequencies), 1e-6 for results of long
// sums and time integrations (statistics of 60,000-sample records, peaks of 8,000-step runs),
// with an absolute floor where a figure can be near zero (a mean vertical wind, a std of one
// record). Counts (modes, records, accidents) are exact.
constexpr double kTightRel = 1e-9;
constexpr double kLooseRel = 1e-6;

KeyFigure figure(const std::string& prefix, const std::string& name, double value,
                 const std::string& unit, double rel_tol, double abs_tol = 0) {
  return {prefix + "/" + name, value, unit, rel_tol, abs_tol};
}
KeyFigure count(const std::string& prefix, const std::string& name, double value) {
  return {prefix + "/" + name, value, "", 0, 0};
}

std::vector<KeyFigure> modal_figures(const std::string& path, const std::string& prefix) {
  const modal::ModalBasis b = modal::read_modal_basis(path);
  std::vector<KeyFigure> out;
  out.push_back(count(prefix, "modes", static_cast<double>(b.frequency_hz.size())));
  // The first 20 frequencies: the ones the deck response is made of; the rest follow them.
  const Eigen::Index n = std::min<Eigen::Index>(b.frequency_hz.size(), 20);
  for (Eigen::Index i = 0; i < n; ++i)
    out.push_back(figure(prefix, fmt::format("f{}_hz", i + 1), b.frequency_hz[i], "Hz", kTightRel, 1e-12));
  return out;
}

// Mean and standard deviation over every point and sample of one wind component (m/s).
void moments(const h5::RowMatrix& m, double& mean, double& sd) {
  const double n = static_cast<double>(m.size());
  mean = m.sum() / n;
  sd = std::sqrt((m.array() - mean).square().sum() / n);
}

std::vector<KeyFigure> wind_figures(const std::string& path, const std::string& prefix) {
  const wind::WindFile w = wind::read_wind_file(path);
  std::vector<KeyFigure> out;
  out.push_back(count(prefix, "points", static_cast<double>(w.x.size())));
  out.push_back(count(prefix, "samples", static_cast<double>(w.t.size())));
  const std::pair<const char*, const h5::RowMatrix*> comps[] = {
      {"u_tot", &w.u_tot}, {"v_tot", &w.v_tot}, {"w_tot", &w.w_tot}};
  for (const auto& [name, m] : comps) {
    double mean = 0, sd = 0;
    moments(*m, mean, sd);
    out.push_back(figure(prefix, fmt::format("{}_mean_mps", name), mean, "m/s", kLooseRel, 1e-9));
    out.push_back(figure(prefix, fmt::format("{}_std_mps", name), sd, "m/s", kLooseRel, 1e-9));
  }
  return out;
}

std::vector<KeyFigure> road_figures(const std::string& path, const std::string& prefix) {
  const road::RoadFile f = road::read_road_file(path);
  std::vector<KeyFigure> out;
  for (std::size_t j = 0; j < f.profile.r.size(); ++j) {
    const auto& r = f.profile.r[j];
    double s = 0, ss = 0;
    for (double v : r) s += v;
    const double mean = s / static_cast<double>(r.size());
    for (double v : r) ss += (v - mean) * (v - mean);
    out.push_back(figure(prefix, fmt::format("line{}_rms_m", j), std::sqrt(ss / static_cast<double>(r.size())),
                         "m", kLooseRel, 1e-12));
  }
  return out;
}

// Paper Fig. 14: the largest peak |p| (lateral) and |h| (vertical) along the envelope nodes; a
// quasi-static run has no peak, its static deflection instead.
std::vector<KeyFigure> buffeting_figures(const std::string& path, const std::string& prefix) {
  const buffeting::BuffetingResult r = buffeting::read_buffeting_file(path);
  const bool dynamic = r.envelope.peak.size() > 0;
  const Eigen::VectorXd& v = dynamic ? r.envelope.peak : r.static_deflection;
  double p = 0, h = 0;
  for (Eigen::Index i = 0; 3 * i + 1 < v.size(); ++i) {
    p = std::max(p, std::abs(v[3 * i]));
    h = std::max(h, std::abs(v[3 * i + 1]));
  }
  const std::string what = dynamic ? "peak" : "static";
  return {count(prefix, "envelope_nodes", static_cast<double>(r.envelope_node_id.size())),
          figure(prefix, what + "_p_max_m", p, "m", kLooseRel, 1e-9),
          figure(prefix, what + "_h_max_m", h, "m", kLooseRel, 1e-9)};
}

std::vector<KeyFigure> vbi_figures(const std::string& path, const std::string& prefix) {
  const vbi::VbiOutput run = vbi::read_vbi_file(path);
  std::vector<KeyFigure> out;
  out.push_back(count(prefix, "steps", run.run.steps));
  // Peak deck response at each monitor node: |UY| and |UZ| (m).
  for (std::size_t k = 0; k < run.monitor_node_ids.size(); ++k) {
    const auto col = static_cast<Eigen::Index>(6 * k);
    const std::string node = fmt::format("node{}", run.monitor_node_ids[k]);
    out.push_back(figure(prefix, node + "_peak_uy_m", run.run.monitor.col(col + 1).cwiseAbs().maxCoeff(), "m",
                         kLooseRel, 1e-9));
    out.push_back(figure(prefix, node + "_peak_uz_m", run.run.monitor.col(col + 2).cwiseAbs().maxCoeff(), "m",
                         kLooseRel, 1e-9));
  }
  for (std::size_t v = 0; v < run.vehicles.size(); ++v) {
    const auto& k = run.risk[v];
    const std::string veh = run.vehicles.size() == 1 ? "" : fmt::format("vehicle{}_", v);
    out.push_back(figure(prefix, veh + "eta_o_peak", k.peak_o.value, "", kLooseRel, 1e-9));
    out.push_back(figure(prefix, veh + "eta_s_peak", k.peak_s.value, "", kLooseRel, 1e-9));
    out.push_back(figure(prefix, veh + "eta_y_peak", k.peak_y.value, "", kLooseRel, 1e-9));
    out.push_back(count(prefix, veh + "lift_off", k.lift_off ? 1 : 0));
    out.push_back(count(prefix, veh + "accident",
                        (k.accident_o || k.accident_s || k.accident_y) ? 1 : 0));
  }
  return out;
}

std::vector<KeyFigure> aggregate_figures(const std::string& path, const std::string& prefix) {
  const Aggregate a = read_aggregate_file(path);
  std::vector<KeyFigure> out;
  for (const auto& s : a.by_angle) {
    const std::string p = fmt::format("{}[beta_deg={}]", prefix, s.beta_deg);
    out.push_back(count(p, "records", s.records));
    for (std::size_t r = 0; r < 3; ++r) {
      out.push_back(figure(p, fmt::format("{}_mean", kRatioNames[r]), s.mean[r], "", kLooseRel, 1e-9));
      out.push_back(figure(p, fmt::format("{}_std", kRatioNames[r]), s.stddev[r], "", kLooseRel, 1e-9));
    }
    out.push_back(count(p, "accidents", s.accidents));
    out.push_back(count(p, "lift_offs", s.lift_offs));
  }
  out.push_back(figure(prefix, "critical_beta_min_deg", a.critical.beta_min_deg, "deg", 0, 0));
  out.push_back(figure(prefix, "critical_beta_max_deg", a.critical.beta_max_deg, "deg", 0, 0));
  out.push_back(figure(prefix, "critical_beta_peak_deg", a.critical.beta_peak_deg, "deg", 0, 0));
  return out;
}

}  // namespace

bool has_key_figures(const std::string& kind) {
  return kind == "modal" || kind == "wind" || kind == "road" || kind == "buffeting" || kind == "vbi" ||
         kind == "aggregate";
}

std::vector<KeyFigure> key_figures(const std::string& kind, const std::string& output,
                                   const std::string& prefix) {
  if (kind == "modal") return modal_figures(output, prefix);
  if (kind == "wind") return wind_figures(output, prefix);
  if (kind == "road") return road_figures(output, prefix);
  if (kind == "buffeting") return buffeting_figures(output, prefix);
  if (kind == "vbi") return vbi_figures(output, prefix);
  if (kind == "aggregate") return aggregate_figures(output, prefix);
  throw std::runtime_error("regress: no key figures are defined for kind '" + kind + "' (" + output + ")");
}

std::string format_key_figures_csv(const std::vector<KeyFigure>& figures) {
  std::string s = "figure,value,unit,rel_tol,abs_tol\n";
  for (const auto& f : figures)
    s += fmt::format("{},{:.17g},{},{:.3g},{:.3g}\n", f.name, f.value, f.unit, f.rel_tol, f.abs_tol);
  return s;
}

}  // namespace wvbi::study
