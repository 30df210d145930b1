#include "wvbi/report/report_risk.hpp"

#include <fmt/format.h>

#include <cmath>

namespace wvbi::report {

namespace {
constexpr const char* kRatioLabel[3] = {"eta_o (overturning)", "eta_s (side-slip)", "eta_y (yaw)"};
}

std::vector<std::string> risk_findings(const study::Aggregate& a) {
  std::vector<std::string> out;
  if (a.by_angle.empty()) return out;
  const auto& c = a.critical;
  const auto governing = static_cast<std::size_t>(c.peak_ratio);
  out.push_back(fmt::format(
      "Critical wind incidence angles found (vehicle '{}' at {:g} km/h, mu_c = {:g}): beta = {:g} to {:g} "
      "deg, the contiguous angles whose largest mean peak ratio is at least {:g} of its maximum; the maximum, "
      "{:.4g} ({}), is at beta = {:g} deg. The paper finds 40 to 70 deg.",
      a.vehicle, a.vehicle_speed_kmh, a.mu_c, c.beta_min_deg, c.beta_max_deg, a.critical_fraction, c.peak_mean,
      kRatioLabel[governing], c.beta_peak_deg));
  // The paper's comparison (Sect. 6): each ratio's largest mean over the critical range against its
  // mean under pure cross-wind (beta = 90 deg).
  const study::AngleStatistics* cross = nullptr;
  for (const auto& s : a.by_angle)
    if (std::abs(s.beta_deg - 90.0) < 1e-9) cross = &s;
  if (cross) {
    std::string parts;
    for (std::size_t k : {std::size_t{2}, std::size_t{1}, std::size_t{0}}) {
      const study::AngleStatistics* top = nullptr;
      for (const auto& s : a.by_angle)
        if (s.beta_deg >= c.beta_min_deg && s.beta_deg <= c.beta_max_deg && (!top || s.mean[k] > top->mean[k]))
          top = &s;
      const std::string change = cross->mean[k] > 0
                                     ? fmt::format("{:+.0f} %", 100.0 * (top->mean[k] / cross->mean[k] - 1))
                                     : std::string("n/a (zero at 90 deg)");
      parts += fmt::format("{}{} {} (largest mean {:.4g} at beta = {:g} deg, {:.4g} at 90 deg)",
                           parts.empty() ? "" : "; ", kRatioLabel[k], change, top->mean[k], top->beta_deg,
                           cross->mean[k]);
    }
    out.push_back(fmt::format("Over the critical range against pure cross-wind (beta = 90 deg): {}. The paper "
                              "finds +25 % (yaw), +28 % (side-slip) and +45 % (overturning).",
                              parts));
  } else {
    out.push_back("beta = 90 deg (pure cross-wind) was not computed: no comparison with it.");
  }
  int acc_tail = 0, acc_all = 0, lift = 0, records = 0;
  for (const auto& s : a.by_angle) {
    acc_all += s.accidents;
    lift += s.lift_offs;
    records += s.records;
    if (s.beta_deg >= 90.0 - 1e-9) acc_tail += s.accidents;
  }
  out.push_back(fmt::format(
      "Crossings with an accident (some eta >= 1): {} of {}, {} of them at beta >= 90 deg; with a wheel "
      "lift-off: {}. The paper has one yawing accident in 190 crossings (beta = 55 deg) and none at beta >= 90 "
      "deg.",
      acc_all, records, acc_tail, lift));
  return out;
}

}  // namespace wvbi::report
