// Closed form of the isotropic cross-PSD of two wheel lines (docs/road.md, "Two wheel lines")
// against a numerical evaluation of Eq. (16).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <numbers>

#include "wvbi/road/bessel_k.hpp"
#include "wvbi/road/road_config.hpp"
#include "wvbi/road/road_generator.hpp"
#include "wvbi/road/road_spectrum.hpp"

using namespace wvbi::road;

namespace {

// ∫_0^U f(u) du by 8-point Gauss-Legendre on panels no wider than h(u).
template <class F, class H>
double gauss_legendre(F&& f, double U, H&& h) {
  static const double xg[] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                              0.9602898564975363};
  static const double wg[] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                              0.1012285362903763};
  double s = 0, a = 0;
  while (a < U) {
    const double b = std::min(U, a + h(a));
    const double c = 0.5 * (a + b), r = 0.5 * (b - a);
    for (int i = 0; i < 4; ++i) s += wg[i] * r * (f(c - r * xg[i]) + f(c + r * xg[i]));
    a = b;
  }
  return s;
}

// Eq. (16) for the isotropic surface whose line PSD is ∝ n^-w, divided by G_d(n), with the
// distance along the lines scaled by d (u = δ/d) and x = 2π n d. For w = 2 the autocorrelation
// is R(r) = R(0) - π² G_d(n0) n0² r; two integrations by parts of Eq. (16) give
// G_d,x/G_d = ∫_0^∞ cos(x u) (1 + u²)^(-3/2) du; for any w the same steps (docs/road.md) give
// ∫_0^∞ cos(x u) (1 + u²)^(-(w+1)/2) du / ∫_0^∞ (1 + u²)^(-(w+1)/2) du.
double eq16_numerical(double x, double w) {
  const double p = -0.5 * (w + 1.0);
  auto g = [&](double u) { return std::pow(1 + u * u, p); };
  const double U = std::max(200.0, 2000.0 / x);
  // Panels: resolve the oscillation (period 2π/x) and the algebraic decay (scale u).
  auto h = [&](double u) { return std::min(0.4 / x, 0.05 + 0.05 * u); };
  const double num = gauss_legendre([&](double u) { return std::cos(x * u) * g(u); }, U, h);
  const double den = gauss_legendre(g, U, [](double u) { return 0.05 + 0.05 * u; });
  // Tails beyond U: ∫_U^∞ cos(xu) g du = -sin(xU) g(U)/x + O(g'(U)/x²) and
  // ∫_U^∞ g du = U^-w/w + p U^(-w-2)/(w+2) + O(U^(-w-4)).
  const double num_tail = -std::sin(x * U) * g(U) / x;
  const double den_tail = std::pow(U, -w) / w + p * std::pow(U, -w - 2) / (w + 2);
  return (num + num_tail) / (den + den_tail);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(road_spectrum)

BOOST_AUTO_TEST_CASE(iso8608_classes_and_eq27) {
  BOOST_TEST(iso8608_gd_n0("A") == 16e-6);
  BOOST_TEST(iso8608_gd_n0("B") == 64e-6);
  BOOST_TEST(std::abs(iso8608_gd_n0("H") - 16e-6 * 16384.0) < 1e-18);
  BOOST_TEST(iso8608_gd_n0("I") == 0.0);
  // Eq. (27): an octave up divides the PSD by 4 for w = 2.
  BOOST_TEST(std::abs(displacement_psd(0.2, 16e-6, 0.1, 2.0) - 4e-6) < 1e-20);
  BOOST_TEST(displacement_psd(0.1, 16e-6, 0.1, 2.0) == 16e-6);
}

BOOST_AUTO_TEST_CASE(closed_form_x_k1_matches_eq16_integral) {
  double worst = 0;
  for (double x : {1e-3, 0.01, 0.1, 0.3, 1.0, 2.0, 5.0, 10.0, 20.0}) {
    const double num = eq16_numerical(x, 2.0);
    const double closed = x * std::cyl_bessel_k(1.0, x);
    const double rho = isotropic_coherence(x / (2 * std::numbers::pi * 2.2), 2.2, 2.0);
    BOOST_TEST(std::abs(rho - closed) < 1e-14);
    worst = std::max(worst, std::abs(num - closed));
    BOOST_TEST_MESSAGE("w = 2, x = " << x << ": x K1(x) = " << closed << ", Eq. (16) numerical "
                                     << num << ", |difference| " << std::abs(num - closed));
  }
  BOOST_TEST_MESSAGE("w = 2: largest |x K1(x) - Eq. (16) numerical| = " << worst);
  BOOST_TEST(worst < 1e-8);
}

BOOST_AUTO_TEST_CASE(general_waviness_closed_form_matches_eq16_integral) {
  double worst = 0;
  for (double w : {1.5, 2.5, 3.0, 3.5})
    for (double x : {0.01, 0.3, 1.0, 3.0, 8.0}) {
      const double num = eq16_numerical(x, w);
      const double rho = isotropic_coherence(x / (2 * std::numbers::pi), 1.0, w);
      worst = std::max(worst, std::abs(num - rho));
      BOOST_TEST_MESSAGE("w = " << w << ", x = " << x << ": closed form " << rho
                                << ", numerical " << num);
    }
  BOOST_TEST_MESSAGE("w in {1.5, 2.5, 3, 3.5}: largest |closed form - numerical| = " << worst);
  BOOST_TEST(worst < 1e-7);
}

BOOST_AUTO_TEST_CASE(bessel_k_gives_the_doubles_of_std_cyl_bessel_k) {
  // The same algorithm as libstdc++'s (bessel_k.hpp); only the compiler's FMA contraction may
  // round differently, by an ulp.
  std::size_t count = 0, differ = 0;
  double worst = 0;
  for (double nu : {0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 3.0}) {
    const BesselK k(nu);
    for (double x = 1e-4; x < 700; x *= 1.003) {
      const double mine = k(x), ref = std::cyl_bessel_k(nu, x);
      ++count;
      if (mine != ref) ++differ;
      worst = std::max(worst, std::abs(mine - ref) / ref);
    }
  }
  BOOST_TEST_MESSAGE("BesselK vs std::cyl_bessel_k: " << differ << " of " << count
                                                      << " differ, largest relative difference "
                                                      << worst);
  BOOST_TEST(worst <= 4 * std::numeric_limits<double>::epsilon());
  BOOST_TEST(differ * 100 < count);
  const BesselK k1(1.0);
  BOOST_TEST(std::isinf(k1(0.0)));
  BOOST_TEST(std::isnan(k1(-1.0)));
  BOOST_CHECK_THROW(BesselK(-0.5), std::domain_error);
}

BOOST_AUTO_TEST_CASE(coherence_limits_and_monotonic) {
  BOOST_TEST(isotropic_coherence(0.0, 2.2, 2.0) == 1.0);
  BOOST_TEST(std::abs(isotropic_coherence(1e-9, 2.2, 2.0) - 1.0) < 1e-12);
  BOOST_TEST(isotropic_coherence(1e6, 2.2, 2.0) == 0.0);
  double prev = 1.0;
  for (double n = 1e-4; n < 30; n *= 1.1) {
    const double r = isotropic_coherence(n, 2.2, 2.0);
    BOOST_TEST(r <= prev);
    BOOST_TEST(std::isfinite(r));
    prev = r;
  }
}

BOOST_AUTO_TEST_CASE(line_one_weights_give_unit_power_and_the_target_cross_psd) {
  for (double rho : {0.0, 0.3, 0.9, 1.0}) {
    const auto iso = line_one_weights(LineCorrelation::isotropic, rho);
    BOOST_TEST(std::abs(iso.theta * iso.theta + iso.phi * iso.phi - 1.0) < 1e-15);
    BOOST_TEST(std::abs(iso.theta - rho) < 1e-15);  // E[r0 r1] = ρ G_d dn per frequency
    const auto paper = line_one_weights(LineCorrelation::paper_eq15b, rho);
    BOOST_TEST(std::abs(paper.theta * paper.theta + paper.phi * paper.phi - 1.0) < 1e-15);
    BOOST_TEST(std::abs(paper.theta - std::sqrt(rho)) < 1e-15);
  }
}

BOOST_AUTO_TEST_CASE(coherence_cutoff_changes_nothing_a_double_can_hold) {
  RoadConfig c;
  c.deck_x_end_m = 100;
  c.half_spacing_m = 1.1;
  const auto rho = line_coherence(c, 2);
  double worst = 0;
  for (std::int64_t m = 0; m < c.bins(); m += 7) {
    const double n = c.n_min_cpm + static_cast<double>(m) * c.dn_cpm;
    worst = std::max(worst, std::abs(rho[static_cast<std::size_t>(m)] -
                                     isotropic_coherence(n, 2.2, 2.0)));
  }
  BOOST_TEST_MESSAGE("largest change by the cutoff of negligible ρ: " << worst);
  BOOST_TEST(worst < 1e-18);
}

BOOST_AUTO_TEST_SUITE_END()
