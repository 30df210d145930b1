// Per-step wind on a moving vehicle (paper Sect. 5.4): interpolation in x, shielding ramp,
// relative wind (Eq. 3-4), actions (Eq. 1). No allocation after construction.
#include "wvbi/vehicle/vehicle_wind.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wvbi::vehicle {

double ShieldingRamp::factor(double front_x_m) const {
  const double span = deck_entry_x_m - start_x_m;
  if (span == 0) return 1.0;
  return std::clamp((front_x_m - start_x_m) / span, 0.0, 1.0);
}

double front_axle_offset_m(const VehicleModel& m) {
  double x = 0;
  for (const auto& w : m.wheels) x = std::max(x, w.x_m);
  return x;
}

VehicleWindLoads::VehicleWindLoads(AeroCoefficients coefficients, std::vector<double> node_x_m,
                                   ShieldingRamp ramp)
    : coefficients_(std::move(coefficients)), x_(std::move(node_x_m)), ramp_(ramp) {
  if (x_.empty()) throw std::invalid_argument("vehicle wind: no wind points");
  for (std::size_t i = 1; i < x_.size(); ++i)
    if (!(x_[i] > x_[i - 1]))
      throw std::invalid_argument("vehicle wind: the wind points' x must be strictly ascending");
}

double VehicleWindLoads::interpolate(double x_m, const NodeValues& v) const {
  const std::size_t n = x_.size();
  if (n == 1 || x_m <= x_.front()) return v[0];
  if (x_m >= x_.back()) return v[static_cast<Eigen::Index>(n - 1)];
  const auto hi = static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x_m) - x_.begin());
  const std::size_t lo = hi - 1;
  const double t = (x_m - x_[lo]) / (x_[hi] - x_[lo]);
  return (1 - t) * v[static_cast<Eigen::Index>(lo)] + t * v[static_cast<Eigen::Index>(hi)];
}

VehicleWindState VehicleWindLoads::evaluate(double ref_x_m, double front_x_m, double v_d_mps,
                                            const NodeValues& u_tot, const NodeValues& v_tot) const {
  VehicleWindState s;
  s.ramp = ramp_.factor(front_x_m);
  s.u_tot_mps = s.ramp * interpolate(ref_x_m, u_tot);
  s.v_tot_mps = s.ramp * interpolate(ref_x_m, v_tot);
  const int heading = ramp_.deck_entry_x_m < ramp_.start_x_m ? -1 : 1;
  s.relative = relative_wind(s.u_tot_mps, s.v_tot_mps, v_d_mps, heading);
  const int dir = v_d_mps > 0 ? 1 : v_d_mps < 0 ? -1 : heading;
  s.across_wind_local_mps = dir * s.u_tot_mps;
  s.load = wind_load(coefficients_, s.relative);
  return s;
}

}  // namespace wvbi::vehicle
