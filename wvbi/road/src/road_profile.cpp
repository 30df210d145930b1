// Evaluation of the wheel-line profiles between samples (docs/road.md, "Reading road.h5").
#include "wvbi/road/road_profile.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace wvbi::road {

int RoadProfile::line_at(double y, double tolerance_m) const {
  for (int j = 0; j < kLines; ++j)
    if (std::abs(y - y_m[static_cast<std::size_t>(j)]) <= tolerance_m) return j;
  throw std::invalid_argument(fmt::format(
      "road: no wheel line at y = {:g} m (the profile has lines at y = {:g} m and {:g} m): the "
      "road's wheel_lines (centre_y_m, half_spacing_m) do not match the vehicle path",
      y, y_m[0], y_m[1]));
}

double RoadProfile::sample_slope(int line, std::int64_t k) const {
  const auto j = static_cast<std::size_t>(line);
  if (has_slope()) return slope[j][static_cast<std::size_t>(k)];
  // Centred differences inside, one-sided at the two ends.
  const std::int64_t n = samples();
  const std::int64_t lo = k > 0 ? k - 1 : 0, hi = k + 1 < n ? k + 1 : n - 1;
  return (r[j][static_cast<std::size_t>(hi)] - r[j][static_cast<std::size_t>(lo)]) /
         (static_cast<double>(hi - lo) * dx_m);
}

void RoadProfile::evaluate(int line, double x, double& elevation, double& dr_dx) const {
  const std::int64_t n = samples();
  const double s = (x - x0_m) / dx_m;
  // A hair of tolerance so that x_last_m() itself (computed from x0 and dx) is inside.
  if (line < 0 || line >= kLines || !(s >= -1e-9) || !(s <= static_cast<double>(n - 1) + 1e-9))
    throw std::out_of_range(fmt::format(
        "road: x = {:g} m is outside the road profile [{:g}, {:g}] m (line {}): lengthen the "
        "approach slabs (approach_m) or the deck range (deck_x_m) of the road",
        x, x0_m, x_last_m(), line));
  std::int64_t k = static_cast<std::int64_t>(std::floor(s));
  if (k < 0) k = 0;
  if (k > n - 2) k = n - 2;
  const double t = s - static_cast<double>(k);
  const auto& rj = r[static_cast<std::size_t>(line)];
  const double r0 = rj[static_cast<std::size_t>(k)], r1 = rj[static_cast<std::size_t>(k + 1)];
  const double m0 = sample_slope(line, k) * dx_m, m1 = sample_slope(line, k + 1) * dx_m;
  const double t2 = t * t, t3 = t2 * t;
  elevation = (2 * t3 - 3 * t2 + 1) * r0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * r1 +
              (t3 - t2) * m1;
  dr_dx = ((6 * t2 - 6 * t) * (r0 - r1) + (3 * t2 - 4 * t + 1) * m0 + (3 * t2 - 2 * t) * m1) /
          dx_m;
}

double RoadProfile::elevation(int line, double x) const {
  double e = 0, d = 0;
  evaluate(line, x, e, d);
  return e;
}

double RoadProfile::slope_at(int line, double x) const {
  double e = 0, d = 0;
  evaluate(line, x, e, d);
  return d;
}

}  // namespace wvbi::road
