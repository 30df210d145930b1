#pragma once
// The road profiles of the two wheel lines, in memory: what the `road` stage writes to road.h5
// and what the coupled solver (vbi) reads back with read_road_file() and evaluates at the wheel
// contact points at every time step.
//
// Axes (docs/conventions.md): x is SP x (along the deck), samples x_k = x0_m + k dx_m cover the
// approach slab before the deck, the deck [deck_x_start_m, deck_x_end_m] and the approach slab
// after it; line j runs at SP y = y_m[j]; the elevation r is along SP z, positive up (a bump
// lifts the wheel). Line 0 follows Eq. (15a) (the paper's r_L), line 1 Eq. (15b) (r_W).

#include <array>
#include <cstdint>
#include <vector>

namespace wvbi::road {

inline constexpr int kLines = 2;

class RoadProfile {
 public:
  double x0_m = 0, dx_m = 0.01;                  // x of sample 0, spacing
  double deck_x_start_m = 0, deck_x_end_m = 0;   // the deck inside the profile
  std::array<double, kLines> y_m{0, 0};          // SP y of each wheel line
  std::array<std::vector<double>, kLines> r;     // elevation, m (+ up)
  // dr/dx of the same series (spectral derivative, exact for the synthesised frequencies);
  // empty when the profile was generated with `slope: false`.
  std::array<std::vector<double>, kLines> slope;

  std::int64_t samples() const { return static_cast<std::int64_t>(r[0].size()); }
  double x_last_m() const { return x0_m + static_cast<double>(samples() - 1) * dx_m; }
  bool has_slope() const { return !slope[0].empty(); }

  // The line whose y is within `tolerance_m` of `y` (a wheel's SP y); throws
  // std::invalid_argument naming both lines when none is.
  int line_at(double y, double tolerance_m = 1e-3) const;

  // Elevation r and slope dr/dx of `line` at any x in [x0_m, x_last_m()]: a C1 cubic Hermite
  // interpolant through the samples and their slopes (the stored spectral slope, or centred
  // differences without it), so that the slope is the exact derivative of the elevation
  // returned. No allocation; throws std::out_of_range for x outside the profile.
  void evaluate(int line, double x, double& elevation, double& dr_dx) const;
  double elevation(int line, double x) const;
  double slope_at(int line, double x) const;

 private:
  double sample_slope(int line, std::int64_t k) const;
};

}  // namespace wvbi::road
