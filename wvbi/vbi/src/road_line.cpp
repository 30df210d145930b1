#include <algorithm>
#include <cmath>

#include "wvbi/vbi/scenario.hpp"

namespace wvbi::vbi {

void RoadLine::eval(double x, double& r, double& slope) const {
  if (r_m.size() < 2) {
    r = r_m.empty() ? 0.0 : r_m.front();
    slope = 0;
    return;
  }
  const double s = (x - x0_m) / dx_m;
  const auto last = static_cast<double>(r_m.size() - 2);
  const double i = std::clamp(std::floor(s), 0.0, last);
  const auto k = static_cast<std::size_t>(i);
  const double f = s - i;
  if (dr_dx.size() == r_m.size()) {  // C1 cubic Hermite through the values and slopes
    const double f2 = f * f, f3 = f2 * f, h = dx_m;
    r = (2 * f3 - 3 * f2 + 1) * r_m[k] + (f3 - 2 * f2 + f) * h * dr_dx[k] + (-2 * f3 + 3 * f2) * r_m[k + 1] +
        (f3 - f2) * h * dr_dx[k + 1];
    slope = ((6 * f2 - 6 * f) * (r_m[k] - r_m[k + 1])) / h + (3 * f2 - 4 * f + 1) * dr_dx[k] + (3 * f2 - 2 * f) * dr_dx[k + 1];
    return;
  }
  r = (1 - f) * r_m[k] + f * r_m[k + 1];
  slope = (r_m[k + 1] - r_m[k]) / dx_m;
  // On a sample the slope of the piecewise-linear profile jumps: take the mean of both sides,
  // so that rounding does not pick one (and a mirrored profile gives the mirrored slope).
  const double near = std::round(s);
  if (std::abs(s - near) < 1e-9 && near > 0 && near < last + 1) {
    const auto j = static_cast<std::size_t>(near);
    slope = 0.5 * (r_m[j + 1] - r_m[j - 1]) / dx_m;
    r = r_m[j];
  }
}

}  // namespace wvbi::vbi
