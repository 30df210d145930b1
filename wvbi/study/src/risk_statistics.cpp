#include "wvbi/study/risk_statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace wvbi::study {

std::vector<AngleStatistics> statistics_by_angle(const std::vector<CrossingPeaks>& crossings) {
  std::map<double, std::vector<const CrossingPeaks*>> groups;
  std::set<std::pair<double, long>> seen;
  for (const auto& c : crossings) {
    for (std::size_t r = 0; r < 3; ++r)
      if (!std::isfinite(c.peak[r]))
        throw std::invalid_argument(fmt::format("risk statistics: {} of record {} at beta = {} deg is "
                                                "not finite",
                                                kRatioNames[r], c.record, c.beta_deg));
    if (!std::isfinite(c.beta_deg))
      throw std::invalid_argument("risk statistics: a crossing has a non-finite beta");
    if (!seen.insert({c.beta_deg, c.record}).second)
      throw std::invalid_argument(fmt::format(
          "risk statistics: record {} at beta = {} deg appears twice", c.record, c.beta_deg));
    groups[c.beta_deg].push_back(&c);
  }
  std::vector<AngleStatistics> out;
  for (const auto& [beta, group] : groups) {
    AngleStatistics a;
    a.beta_deg = beta;
    a.records = static_cast<int>(group.size());
    for (std::size_t r = 0; r < 3; ++r) {
      double sum = 0, mx = -INFINITY;
      for (const auto* c : group) {
        sum += c->peak[r];
        mx = std::max(mx, c->peak[r]);
      }
      const double mean = sum / a.records;
      double ss = 0;
      for (const auto* c : group) ss += (c->peak[r] - mean) * (c->peak[r] - mean);
      a.mean[r] = mean;
      a.stddev[r] = a.records > 1 ? std::sqrt(ss / (a.records - 1)) : 0.0;
      a.max[r] = mx;
    }
    for (const auto* c : group) {
      a.accidents += c->accident ? 1 : 0;
      a.lift_offs += c->lift_off ? 1 : 0;
    }
    out.push_back(a);
  }
  return out;
}

double governing_mean(const AngleStatistics& a) {
  return std::max({a.mean[0], a.mean[1], a.mean[2]});
}

CriticalRange critical_range(const std::vector<AngleStatistics>& by_angle, double fraction) {
  if (by_angle.empty()) throw std::invalid_argument("critical range: no angle was computed");
  if (!(fraction > 0 && fraction <= 1))
    throw std::invalid_argument(fmt::format("critical range: fraction {} is not in (0, 1]", fraction));
  std::size_t peak = 0;
  for (std::size_t i = 1; i < by_angle.size(); ++i)
    if (governing_mean(by_angle[i]) > governing_mean(by_angle[peak])) peak = i;
  const double top = governing_mean(by_angle[peak]);
  std::size_t lo = peak, hi = peak;
  while (lo > 0 && governing_mean(by_angle[lo - 1]) >= fraction * top) --lo;
  while (hi + 1 < by_angle.size() && governing_mean(by_angle[hi + 1]) >= fraction * top) ++hi;
  CriticalRange c;
  c.beta_min_deg = by_angle[lo].beta_deg;
  c.beta_max_deg = by_angle[hi].beta_deg;
  c.beta_peak_deg = by_angle[peak].beta_deg;
  c.peak_mean = top;
  const auto& m = by_angle[peak].mean;
  c.peak_ratio = static_cast<Ratio>(std::max_element(m.begin(), m.end()) - m.begin());
  for (const auto& a : by_angle)
    if (std::abs(a.beta_deg - 90.0) < 1e-9) {
      c.crosswind_mean = governing_mean(a);
      if (governing_mean(a) > 0) c.peak_over_crosswind = top / governing_mean(a);
    }
  return c;
}

}  // namespace wvbi::study
