#pragma once
// Shared helpers of the road tests: a small configuration and the direct cosine sum of Eq. (15).
#include <cmath>
#include <numbers>

#include "wvbi/road/road_config.hpp"
#include "wvbi/road/road_generator.hpp"
#include "wvbi/road/road_spectrum.hpp"

namespace wvbi::road::test {

// n1 = 6.3 dn (off the FFT grid, like the paper's 6.3e-4 with dn = 1e-4), 4 samples per
// shortest wavelength, a deck at x in [0, 60] m with 5 m approach slabs.
inline RoadConfig small_config() {
  RoadConfig c;
  c.iso_class = "C";
  c.gd_n0_m3 = iso8608_gd_n0("C");
  c.n_min_cpm = 0.063;
  c.n_max_cpm = 5.0;
  c.dn_cpm = 0.01;
  c.dx_m = 0.05;
  c.deck_x_start_m = 0;
  c.deck_x_end_m = 60;
  c.approach_before_m = 5;
  c.approach_after_m = 5;
  c.half_spacing_m = 1.1;
  return c;
}

// Eq. (15a) (line 0) and (15b) (line 1) summed term by term at x, with the same phases; the
// slope by differentiating each term.
struct DirectSum {
  double r[2] = {0, 0}, slope[2] = {0, 0};
};
// `rho` = line_coherence(c, 1) (computed once by the caller).
inline DirectSum direct_sum(const RoadConfig& c, const RoadPhases& ph,
                            const std::vector<double>& rho, double x) {
  DirectSum s;
  for (std::size_t m = 0; m < ph.theta.size(); ++m) {
    const double n = c.n_min_cpm + static_cast<double>(m) * c.dn_cpm;
    const double a = std::sqrt(2.0 * displacement_psd(n, c.gd_n0_m3, c.n0_cpm, c.waviness) *
                               c.dn_cpm);
    const double k = 2.0 * std::numbers::pi * n;
    const double th = 2.0 * std::numbers::pi * ph.theta[m], ph_ = 2.0 * std::numbers::pi * ph.phi[m];
    const LineOneWeights w = line_one_weights(c.correlation, rho[m]);
    s.r[0] += a * std::cos(k * x + th);
    s.slope[0] -= a * k * std::sin(k * x + th);
    s.r[1] += a * (w.theta * std::cos(k * x + th) + w.phi * std::cos(k * x + ph_));
    s.slope[1] -= a * k * (w.theta * std::sin(k * x + th) + w.phi * std::sin(k * x + ph_));
  }
  return s;
}

}  // namespace wvbi::road::test
