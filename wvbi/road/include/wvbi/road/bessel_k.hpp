#pragma once
// The modified Bessel function K_ν(x) of one fixed order ν at many arguments, for the coherence
// of two wheel lines (Eq. 16 in closed form, docs/road.md). std::cyl_bessel_k computes I_ν,
// K_ν and both derivatives together: its continued fraction for I_ν'/I_ν takes O(x) steps and
// each call evaluates two Γ functions, ~1-5 µs per call, which made ρ(n) of a 200,000-frequency
// road most of a one-shot `wvbi road`. This is the K_ν half of the same algorithm (libstdc++'s
// __bessel_ik: Temme's series for x < 2, Steed's continued fraction CF2 above, upward recurrence
// in the order), with the ν-only constants computed once: the same operations in the same order,
// so the same doubles as std::cyl_bessel_k (tests/road/test_road_spectrum.cpp checks it bit for
// bit), an order of magnitude faster.

namespace wvbi::road {

class BesselK {
 public:
  explicit BesselK(double nu);  // ν >= 0 and finite; throws std::domain_error otherwise
  double operator()(double x) const;  // x >= 0; K_ν(0) = +inf, x < 0 or NaN gives NaN
  double order() const { return nu_; }

 private:
  double nu_, mu_, mu2_;
  int nl_;  // ν = μ + nl with |μ| <= 1/2
  // Temme's Γ terms of μ (libstdc++ __gamma_temme) and π μ / sin(π μ).
  double gam1_, gam2_, gampl_, gammi_, fact_;
};

}  // namespace wvbi::road
