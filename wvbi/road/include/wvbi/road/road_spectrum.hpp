#pragma once
// Target spectra of the road surface: the one-sided displacement PSD of one wheel line (ISO 8608,
// paper Eq. 27) and the cross-PSD of two parallel lines of an isotropic surface (Eq. 16) in the
// closed form derived in docs/road.md.

#include <cmath>
#include <numbers>

#include "wvbi/road/bessel_k.hpp"

namespace wvbi::road {

// Eq. (27), generalised to a waviness w: G_d(n) = G_d(n0) (n/n0)^-w (m^3, n in cycles/m).
inline double displacement_psd(double n, double gd_n0, double n0, double w) {
  return gd_n0 * std::pow(n / n0, -w);
}

// Coherence ρ(n) = G_d,x(n)/G_d(n) of two parallel lines a distance d = 2b apart on an isotropic
// surface whose line PSD is ∝ n^-w (Eq. 16 evaluated in closed form, docs/road.md):
//   ρ = 2^(1-ν) x^ν K_ν(x) / Γ(ν),  ν = w/2,  x = 2π n d;   w = 2: ρ = x K1(x).
// ρ(0) = 1, decreasing to 0; clamped to [0, 1] against round-off. For many n at one (d, w):
// the constants of ν are computed once and K_ν by BesselK (the doubles of std::cyl_bessel_k,
// ~10x faster).
class IsotropicCoherence {
 public:
  IsotropicCoherence(double d, double w)
      : d_(d), nu_(0.5 * w), two_pow_(std::pow(2.0, 1.0 - nu_)), gamma_(std::tgamma(nu_)),
        k_(nu_) {}
  double operator()(double n) const {
    const double x = 2.0 * std::numbers::pi * n * d_;
    if (x <= 0.0) return 1.0;
    if (x > 700.0) return 0.0;  // K_ν(x) ~ e^-x underflows; ρ < 1e-300
    const double rho = nu_ == 1.0 ? x * k_(x) : two_pow_ * std::pow(x, nu_) * k_(x) / gamma_;
    return rho < 0.0 ? 0.0 : (rho > 1.0 ? 1.0 : rho);
  }

 private:
  double d_, nu_, two_pow_, gamma_;
  BesselK k_;
};

inline double isotropic_coherence(double n, double d, double w) {
  return IsotropicCoherence(d, w)(n);
}

}  // namespace wvbi::road
