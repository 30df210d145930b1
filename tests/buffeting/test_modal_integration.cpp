// Newmark average acceleration on the modal system: one mode under a harmonic force against the
// closed form (with its second-order convergence), and a coupled two-mode system against the
// closed-form steady state of its complex frequency response.
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <complex>

#include "wvbi/buffeting/modal_integration.hpp"

using namespace wvbi::buffeting;

namespace {

// x'' + 2ξω x' + ω² x = F sin(Ω t), x(0) = x'(0) = 0.
double closed_form(double w, double xi, double F, double W, double t) {
  const double wd = w * std::sqrt(1 - xi * xi);
  const double den = (w * w - W * W) * (w * w - W * W) + 4 * xi * xi * w * w * W * W;
  const double A = F * (w * w - W * W) / den, B = -F * 2 * xi * w * W / den;  // xp = A sin + B cos
  // Homogeneous part cancels x(0) = B and x'(0) = A Ω.
  const double c1 = -B, c2 = (-A * W + xi * w * c1) / wd;
  return A * std::sin(W * t) + B * std::cos(W * t) + std::exp(-xi * w * t) * (c1 * std::cos(wd * t) + c2 * std::sin(wd * t));
}

double max_error_one_mode(double dt, double& amplitude) {
  const double f = 0.8, w = 2 * M_PI * f, xi = 0.02, F = 3.0, W = 2 * M_PI * 0.7;
  const double T = 60.0;
  const auto nt = static_cast<Eigen::Index>(std::llround(T / dt)) + 1;
  ModalWindLoads L;
  L.dt_s = dt;
  L.Q.resize(1, nt);
  for (Eigen::Index k = 0; k < nt; ++k) L.Q(0, k) = F * std::sin(W * dt * static_cast<double>(k));
  L.C_ae = Eigen::MatrixXd::Zero(1, 1);
  L.K_ae = Eigen::MatrixXd::Zero(1, 1);
  const ModalResponse r = integrate_newmark(Eigen::VectorXd::Constant(1, w), Eigen::VectorXd::Constant(1, xi), std::move(L));
  double err = 0;
  amplitude = 0;
  for (Eigen::Index k = 0; k < nt; ++k) {
    const double x = closed_form(w, xi, F, W, dt * static_cast<double>(k));
    err = std::max(err, std::abs(r.q(0, k) - x));
    amplitude = std::max(amplitude, std::abs(x));
  }
  return err;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(buffeting_integration)

BOOST_AUTO_TEST_CASE(one_mode_harmonic_force_against_closed_form) {
  double amp = 0;
  const double e1 = max_error_one_mode(0.01, amp) / amp;
  const double e2 = max_error_one_mode(0.005, amp) / amp;
  const double order = std::log2(e1 / e2);
  BOOST_TEST_MESSAGE("one mode f = 0.8 Hz, xi = 2 %, F sin(2 pi 0.7 t), 60 s: max error / peak = "
                     << e1 << " (dt = 0.01 s), " << e2 << " (dt = 0.005 s), observed order " << order);
  // A priori bound: the trapezoidal rule's relative period error (ωΔt)²/12 accumulated over the
  // transient's decay time 1/(ξω) gives a phase (hence amplitude-relative) error (ωΔt)²/(12ξ).
  const double w = 2 * M_PI * 0.8, bound = (w * 0.01) * (w * 0.01) / (12 * 0.02);
  BOOST_TEST_MESSAGE("a priori bound (w dt)^2 / (12 xi) = " << bound);
  BOOST_TEST(e1 < bound);
  BOOST_TEST(order > 1.9);
  BOOST_TEST(order < 2.1);
}

BOOST_AUTO_TEST_CASE(coupled_system_steady_state_against_frequency_response) {
  // Two modes coupled by non-symmetric C_ae, K_ae (as the self-excited terms are): after the
  // transient the response to Q = F e^{iΩt} is Re(H(Ω) F e^{iΩt}), H = (K − Ω² + iΩC)⁻¹.
  // Dynamic sizes: GCC 12 warns falsely on AVX-512 loads of fixed 2x2 matrices.
  Eigen::VectorXd w(2), xi(2), F(2);
  w << 2 * M_PI * 0.5, 2 * M_PI * 0.9;
  xi << 0.03, 0.03;
  F << 1.0, -0.6;
  Eigen::MatrixXd Cae(2, 2), Kae(2, 2);
  Cae << 0.05, 0.02, -0.03, 0.04;
  Kae << 0.3, -0.4, 0.2, -0.5;
  const double W = 2 * M_PI * 0.62, dt = 0.005, T = 400;
  const auto nt = static_cast<Eigen::Index>(std::llround(T / dt)) + 1;
  ModalWindLoads L;
  L.dt_s = dt;
  L.Q.resize(2, nt);
  for (Eigen::Index k = 0; k < nt; ++k) L.Q.col(k) = F * std::cos(W * dt * static_cast<double>(k));
  L.C_ae = Cae;
  L.K_ae = Kae;
  const ModalResponse r = integrate_newmark(w, xi, std::move(L));
  Eigen::MatrixXcd D(2, 2);
  const std::complex<double> I(0, 1);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      D(a, b) = Kae(a, b) + I * W * Cae(a, b) + (a == b ? w(a) * w(a) - W * W + I * W * 2.0 * xi(a) * w(a) : 0.0);
  const Eigen::VectorXcd X = D.inverse() * F.cast<std::complex<double>>();
  double err = 0, amp = 0;
  for (Eigen::Index k = nt - 4000; k < nt; ++k) {
    const double t = dt * static_cast<double>(k);
    const Eigen::VectorXd ref = (X * std::exp(I * W * t)).real();
    err = std::max(err, (r.q.col(k) - ref).cwiseAbs().maxCoeff());
    amp = std::max(amp, ref.cwiseAbs().maxCoeff());
  }
  BOOST_TEST_MESSAGE("coupled 2 modes, non-symmetric C_ae/K_ae, steady state: max error / amplitude = " << err / amp);
  BOOST_TEST(err / amp < 1e-3);
}

// The wind speed ramp (paper Sect. 5.3): q̈ + (C + r C_ae) q̇ + (K + r² K_ae) q = r² F(t) with
// r = min(1, t/T). Reference: classical RK4 on the first-order form at Δt = 1e-4 s with the
// forces evaluated exactly at every stage.
namespace {
struct RampCase {
  Eigen::VectorXd w{2}, xi{2}, F0{2}, F1{2};
  Eigen::MatrixXd Cae{2, 2}, Kae{2, 2};
  double W = 2 * M_PI * 0.62, ramp = 10, T = 20;
  RampCase() {
    w << 2 * M_PI * 0.5, 2 * M_PI * 0.9;
    xi << 0.01, 0.01;
    F0 << 2.0, -1.0;
    F1 << 1.0, -0.6;
    Cae << 0.4, 0.2, -0.3, 0.5;  // strong aeroelastic terms, so that ignoring r shows
    Kae << 1.5, -2.0, 1.0, -2.5;
  }
  double r(double t) const { return std::min(1.0, t / ramp); }
  Eigen::VectorXd force(double t) const { return r(t) * r(t) * (F0 + F1 * std::cos(W * t)); }
  Eigen::VectorXd rhs(double t, const Eigen::VectorXd& y) const {  // y = [q; v]
    const double rr = r(t);
    Eigen::MatrixXd C = rr * Cae, K = rr * rr * Kae;
    C.diagonal() += (2.0 * xi.array() * w.array()).matrix();
    K.diagonal() += w.array().square().matrix();
    Eigen::VectorXd d(4);
    d.head(2) = y.tail(2);
    d.tail(2) = force(t) - C * y.tail(2) - K * y.head(2);
    return d;
  }
  Eigen::MatrixXd reference(double dt_out) const {  // q at every dt_out
    const double h = 1e-4;
    const auto every = static_cast<long>(std::llround(dt_out / h));
    const auto n_out = static_cast<Eigen::Index>(std::llround(T / dt_out)) + 1;
    Eigen::MatrixXd q(2, n_out);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(4);
    q.col(0) = y.head(2);
    for (Eigen::Index k = 1; k < n_out; ++k)
      for (long s = 0; s < every; ++s) {
        const double t = h * static_cast<double>((k - 1) * every + s);
        const Eigen::VectorXd k1 = rhs(t, y), k2 = rhs(t + h / 2, y + h / 2 * k1),
                              k3 = rhs(t + h / 2, y + h / 2 * k2), k4 = rhs(t + h, y + h * k3);
        y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        if (s + 1 == every) q.col(k) = y.head(2);
      }
    return q;
  }
  ModalResponse newmark(double dt, double ramp_s) const {
    const auto nt = static_cast<Eigen::Index>(std::llround(T / dt)) + 1;
    ModalWindLoads L;
    L.dt_s = dt;
    L.ramp_s = ramp_s;
    L.Q.resize(2, nt);
    for (Eigen::Index k = 0; k < nt; ++k) L.Q.col(k) = force(dt * static_cast<double>(k));
    L.C_ae = Cae;
    L.K_ae = Kae;
    return integrate_newmark(w, xi, std::move(L));
  }
};
double max_abs(const Eigen::MatrixXd& a) { return a.cwiseAbs().maxCoeff(); }
}  // namespace

BOOST_AUTO_TEST_CASE(wind_speed_ramp_against_rk4_on_the_time_varying_system) {
  const RampCase c;
  const Eigen::MatrixXd ref = c.reference(0.01);
  const double peak = max_abs(ref);
  const ModalResponse r1 = c.newmark(0.01, c.ramp), r2 = c.newmark(0.005, c.ramp);
  Eigen::MatrixXd r2_at_01(2, ref.cols());
  for (Eigen::Index k = 0; k < ref.cols(); ++k) r2_at_01.col(k) = r2.q.col(2 * k);
  const double e1 = max_abs(r1.q - ref) / peak, e2 = max_abs(r2_at_01 - ref) / peak;
  // The same loads with the aeroelastic terms at full wind from t = 0 (the ramp ignored).
  const double e_frozen = max_abs(c.newmark(0.01, 0).q - ref) / peak;
  const double order = std::log2(e1 / e2);
  BOOST_TEST_MESSAGE("wind ramp 10 s, 2 coupled modes: max error / peak " << e1 << " (dt = 0.01 s), " << e2
                                                                          << " (0.005 s), observed order " << order
                                                                          << "; with C_ae, K_ae frozen at full wind: "
                                                                          << e_frozen);
  BOOST_TEST(e1 < 2e-3);
  BOOST_TEST(order > 1.8);
  BOOST_TEST(order < 2.2);
  BOOST_TEST(e_frozen > 20 * e1);
  // q̈ of the ramp's columns is that of the ramped system.
  double eacc = 0;
  for (Eigen::Index k = 0; k < r1.q.cols(); k += 37) {
    const Eigen::VectorXd y = (Eigen::VectorXd(4) << r1.q.col(k), r1.qd.col(k)).finished();
    eacc = std::max(eacc, (c.rhs(0.01 * static_cast<double>(k), y).tail(2) - r1.qdd.col(k)).cwiseAbs().maxCoeff());
  }
  BOOST_TEST_MESSAGE("q'' = Q - C(t) q' - K(t) q on the samples: max residual " << eacc);
  BOOST_TEST(eacc < 1e-9 * max_abs(r1.qdd));
}

BOOST_AUTO_TEST_CASE(static_response_solves_the_coupled_stiffness) {
  Eigen::VectorXd w(2), Q(2), w0(2);
  w << 2.0, 3.0;
  Q << 1.0, 2.0;
  w0 << 0.0, 1.0;
  Eigen::MatrixXd Kae(2, 2);
  Kae << 0.5, -0.2, 0.1, 0.3;
  const Eigen::VectorXd q = static_response(w, Kae, Q);
  Eigen::MatrixXd K = Kae;
  K.diagonal() += w.array().square().matrix();
  BOOST_TEST((K * q - Q).norm() < 1e-14);
  BOOST_CHECK_THROW(static_response(w0, Eigen::MatrixXd::Zero(2, 2), Q), std::runtime_error);
}

BOOST_AUTO_TEST_SUITE_END()
