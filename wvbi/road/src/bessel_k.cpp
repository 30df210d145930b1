// K_ν(x) at a fixed order: the K half of libstdc++'s __bessel_ik (bits/specfun /
// tr1/modified_bessel_func.tcc), operation for operation, so that the results are the doubles
// std::cyl_bessel_k returns (see bessel_k.hpp for why it exists).
#include "wvbi/road/bessel_k.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace wvbi::road {

namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kMaxIter = 15000;
constexpr double kEulerGamma = 0.5772156649015328606065120900824024;
}  // namespace

BesselK::BesselK(double nu) : nu_(nu) {
  if (!(nu >= 0.0) || !std::isfinite(nu))
    throw std::domain_error("BesselK: the order must be finite and >= 0");
  nl_ = static_cast<int>(nu + 0.5);
  mu_ = nu - nl_;
  mu2_ = mu_ * mu_;
  // __gamma_temme(μ).
  gampl_ = 1.0 / std::tgamma(1.0 + mu_);
  gammi_ = 1.0 / std::tgamma(1.0 - mu_);
  gam1_ = std::abs(mu_) < kEps ? -kEulerGamma : (gammi_ - gampl_) / (2.0 * mu_);
  gam2_ = (gammi_ + gampl_) / 2.0;
  const double pimu = std::numbers::pi * mu_;
  fact_ = std::abs(pimu) < kEps ? 1.0 : pimu / std::sin(pimu);
}

double BesselK::operator()(double x) const {
  if (std::isnan(x) || x < 0.0) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return std::numeric_limits<double>::infinity();
  const double xi = 1.0 / x, xi2 = 2.0 * xi;
  double kmu = 0, knu1 = 0;
  if (x < 2.0) {
    // Temme's series for K_μ and K_μ+1.
    const double x2 = x / 2.0;
    double d = -std::log(x2);
    double e = mu_ * d;
    const double fact2 = std::abs(e) < kEps ? 1.0 : std::sinh(e) / e;
    double ff = fact_ * (gam1_ * std::cosh(e) + gam2_ * fact2 * d);
    double sum = ff;
    e = std::exp(e);
    double p = e / (2.0 * gampl_);
    double q = 1.0 / (2.0 * e * gammi_);
    double c = 1.0;
    d = x2 * x2;
    double sum1 = p;
    int i = 1;
    for (; i <= kMaxIter; ++i) {
      ff = (i * ff + p + q) / (i * i - mu2_);
      c *= d / i;
      p /= i - mu_;
      q /= i + mu_;
      const double del = c * ff;
      sum += del;
      const double del1 = c * (p - i * ff);
      sum1 += del1;
      if (std::abs(del) < kEps * std::abs(sum)) break;
    }
    if (i > kMaxIter) return std::numeric_limits<double>::quiet_NaN();
    kmu = sum;
    knu1 = sum1 * xi2;
  } else {
    // Steed's method for the continued fraction CF2.
    double b = 2.0 * (1.0 + x);
    double d = 1.0 / b;
    double delh = d;
    double h = delh;
    double q1 = 0.0, q2 = 1.0;
    const double a1 = 0.25 - mu2_;
    double c = a1;
    double q = c;
    double a = -a1;
    double s = 1.0 + q * delh;
    int i = 2;
    for (; i <= kMaxIter; ++i) {
      a -= 2 * (i - 1);
      c = -a * c / i;
      const double qnew = (q1 - b * q2) / a;
      q1 = q2;
      q2 = qnew;
      q += c * qnew;
      b += 2.0;
      d = 1.0 / (b + a * d);
      delh = (b * d - 1.0) * delh;
      h += delh;
      const double dels = q * delh;
      s += dels;
      if (std::abs(dels / s) < kEps) break;
    }
    if (i > kMaxIter) return std::numeric_limits<double>::quiet_NaN();
    h = a1 * h;
    kmu = std::sqrt(std::numbers::pi / (2.0 * x)) * std::exp(-x) / s;
    knu1 = kmu * (mu_ + x + 0.5 - h) * xi;
  }
  // Upward recurrence K_μ+i+1 = 2(μ+i)/x K_μ+i + K_μ+i-1.
  for (int i = 1; i <= nl_; ++i) {
    const double knutemp = (mu_ + i) * xi2 * knu1 + kmu;
    kmu = knu1;
    knu1 = knutemp;
  }
  return kmu;
}

}  // namespace wvbi::road
