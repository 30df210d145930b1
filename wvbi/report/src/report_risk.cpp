#include "wvbi/report/report_risk.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace wvbi::report {

std::vector<std::string> risk_findings(const RiskData& r) {
  std::vector<std::string> out;
  if (r.by_angle.empty()) return out;
  const auto& c = r.critical;
  out.push_back(fmt::format(
      "Critical wind incidence angles found: beta = {:g} to {:g} deg (the contiguous angles whose "
      "largest mean peak ratio is at least {:g} of the maximum); the maximum, {:.4g}, is at beta = "
      "{:g} deg. The paper finds 40 to 70 deg.",
      c.beta_min_deg, c.beta_max_deg, r.critical_fraction, c.peak_mean, c.beta_peak_deg));
  const study::AngleStatistics* cross = nullptr;
  const study::AngleStatistics* peak = nullptr;
  for (const auto& a : r.by_angle) {
    if (std::abs(a.beta_deg - 90.0) < 1e-9) cross = &a;
    if (a.beta_deg == c.beta_peak_deg) peak = &a;
  }
  if (cross && peak) {
    auto pct = [&](std::size_t k) {
      return cross->mean[k] > 0 ? fmt::format("{:+.0f} %", 100.0 * (peak->mean[k] / cross->mean[k] - 1))
                                : std::string("n/a (zero at 90 deg)");
    };
    out.push_back(fmt::format(
        "At beta = {:g} deg the mean peak ratios against those at beta = 90 deg (pure cross-wind): "
        "eta_y {}, eta_s {}, eta_o {}. The paper finds +25 %, +28 % and +45 % over its critical range.",
        c.beta_peak_deg, pct(2), pct(1), pct(0)));
  } else {
    out.push_back("beta = 90 deg (pure cross-wind) was not computed: no comparison with it.");
  }
  int acc_tail = 0, acc_all = 0, lift = 0, records = 0;
  for (const auto& a : r.by_angle) {
    acc_all += a.accidents;
    lift += a.lift_offs;
    records += a.records;
    if (a.beta_deg >= 90.0 - 1e-9) acc_tail += a.accidents;
  }
  out.push_back(fmt::format(
      "Crossings with an accident (some eta >= 1): {} of {}, {} of them at beta >= 90 deg; with a "
      "wheel lift-off: {}. The paper has one yawing accident in 190 crossings (beta = 55 deg) and "
      "none at beta >= 90 deg.",
      acc_all, records, acc_tail, lift));
  return out;
}

}  // namespace wvbi::report
