// Coupled against staggered integration (docs/validation.md, "vbi"): both converge to the same
// answer as Δt → 0; at a Δt where the staggered scheme (the bridge takes the previous step's
// contact forces, as MDyn's public code) diverges, the coupled one stays bounded.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <utility>

#include "vbi_test_models.hpp"
#include "wvbi/buffeting/modal_integration.hpp"
#include "wvbi/vbi/coupled_solver.hpp"

using namespace wvbi;
using vbi::test::BeamSpec;

namespace {

// Midspan deflection history (first 3 vertical modes) of a run.
Eigen::VectorXd midspan(const BeamSpec& s, const vbi::RunResult& r) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(r.steps);
  for (int k = 0; k < s.vertical_modes; ++k)
    w += std::sqrt(2 / (s.mass_per_m * s.L)) * std::sin((k + 1) * M_PI / 2) * r.q_b.col(k);
  return w;
}

vbi::RunResult run(const modal::ModalBasis& basis, const vehicle::VehicleModel& v, double speed, double dt,
                   vbi::Scheme scheme, double end = 0) {
  vbi::Scenario sc = vbi::test::one_lane(basis);
  sc.damping_ratio = {0.02};
  sc.vehicles.push_back({v, 0, speed, 0});
  vbi::SolverOptions opt;
  opt.dt_s = dt;
  opt.scheme = scheme;
  opt.end_time_s = end;
  return vbi::run_coupled(sc, opt);
}

}  // namespace

BOOST_AUTO_TEST_CASE(coupled_and_staggered_converge_to_the_same_answer) {
  BeamSpec s;
  s.vertical_modes = 3;
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  const vehicle::VehicleModel v = vbi::test::sprung_mass(5750, 1595e3, 1e4);
  const double speed = 100 / 3.6, T = s.L / speed;
  // Reference: the coupled run at Δt = 1/16 ms, sampled at every 4 ms.
  const double dref = 0.004 / 64;
  const Eigen::VectorXd wref = midspan(s, run(basis, v, speed, dref, vbi::Scheme::Coupled, T));
  double prev_gap = 1e300;
  for (int div : {1, 2, 4, 8, 16}) {
    const double dt = 0.004 / div;
    const Eigen::VectorXd wc = midspan(s, run(basis, v, speed, dt, vbi::Scheme::Coupled, T));
    const Eigen::VectorXd ws = midspan(s, run(basis, v, speed, dt, vbi::Scheme::Staggered, T));
    double ec = 0, es = 0, gap = 0;
    const double peak = wref.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i * 64 < wref.size() && i * div < wc.size(); ++i) {
      ec = std::max(ec, std::abs(wc[i * div] - wref[i * 64]));
      es = std::max(es, std::abs(ws[i * div] - wref[i * 64]));
      gap = std::max(gap, std::abs(wc[i * div] - ws[i * div]));
    }
    BOOST_TEST_MESSAGE("dt = " << dt * 1e3 << " ms: coupled error " << ec / peak * 100 << " %, staggered error "
                               << es / peak * 100 << " %, coupled - staggered " << gap / peak * 100 << " %");
    BOOST_TEST(gap < prev_gap);
    prev_gap = gap;
    if (div == 16) {
      BOOST_TEST(ec / peak < 1e-3);
      BOOST_TEST(es / peak < 1e-2);
    }
  }
}

BOOST_AUTO_TEST_CASE(coupled_is_stable_where_staggered_diverges) {
  // A heavy, stiffly sprung vehicle on a light span (mass ratio M_v / μL = 0.5): the lagged
  // contact force of the staggered scheme acts like an explicit stiffness k φ² and grows.
  BeamSpec s;
  s.L = 20;
  s.mass_per_m = 500;
  s.EI = 5e8;
  s.vertical_modes = 3;
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  const vehicle::VehicleModel v = vbi::test::sprung_mass(5000, 2e7, 0);
  const double speed = 10, dt = 0.01;
  const vbi::RunResult rc = run(basis, v, speed, dt, vbi::Scheme::Coupled);
  const vbi::RunResult rs = run(basis, v, speed, dt, vbi::Scheme::Staggered);
  const double peak_c = midspan(s, rc).cwiseAbs().maxCoeff();
  const double static_defl = 5000 * vbi::test::kG * std::pow(s.L, 3) / (48 * s.EI);
  const Eigen::VectorXd ws = midspan(s, rs);
  const double peak_s = ws.allFinite() ? ws.cwiseAbs().maxCoeff() : INFINITY;
  BOOST_TEST_MESSAGE("light span, k = 20 MN/m, dt = 10 ms: coupled peak midspan deflection " << peak_c * 1e3
                     << " mm (static " << static_defl * 1e3 << " mm), staggered " << peak_s * 1e3 << " mm");
  BOOST_TEST(peak_c < 3 * static_defl);
  BOOST_TEST(peak_s > 1e3 * peak_c);
}

BOOST_AUTO_TEST_CASE(per_mode_damping_list) {
  BeamSpec s;
  s.vertical_modes = 3;
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  const vehicle::VehicleModel v = vbi::test::sprung_mass(5750, 1595e3, 1e4);
  vbi::SolverOptions opt;
  opt.dt_s = 0.002;
  opt.end_time_s = 2 * s.L / 25.0;  // the vehicle leaves; the deck then rings freely
  auto with = [&](std::vector<double> zeta) {
    vbi::Scenario sc = vbi::test::one_lane(basis);
    sc.damping_ratio = std::move(zeta);
    sc.vehicles.push_back({v, 0, 25.0, 0});
    return vbi::run_coupled(sc, opt);
  };
  const std::size_t m = basis.num_modes_stored();
  // One value per mode, all equal: exactly the run with the single value.
  const vbi::RunResult one = with({0.02}), list = with(std::vector<double>(m, 0.02));
  BOOST_TEST((one.q_b - list.q_b).cwiseAbs().maxCoeff() == 0.0);
  // More damping on mode 1 only: mode 1's free vibration at the end is smaller, mode 2's the same
  // to within what the (weak) vehicle coupling of the modes makes of it.
  std::vector<double> zeta(m, 0.02);
  zeta[0] = 0.2;
  const vbi::RunResult damped = with(zeta);
  const Eigen::Index tail = one.steps / 4;
  const double a1 = one.q_b.col(0).tail(tail).cwiseAbs().maxCoeff();
  const double d1 = damped.q_b.col(0).tail(tail).cwiseAbs().maxCoeff();
  BOOST_TEST_MESSAGE("mode 1 free-vibration amplitude: zeta 2 %: " << a1 << ", zeta 20 %: " << d1);
  BOOST_TEST(d1 < 0.2 * a1);
  // A list of the wrong length is refused, saying both numbers.
  try {
    with(std::vector<double>(m + 1, 0.02));
    BOOST_FAIL("a list of m + 1 ratios was accepted");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find(std::to_string(m + 1) + " values") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(deck_wind_ramp_agrees_with_the_buffeting_integrator) {
  // No vehicles: vbi integrates the same modal system as `buffeting`, both by the trapezoidal
  // rule. Inside the wind ramp buffeting refactors its matrix per step; vbi keeps the full-wind
  // C_ae, K_ae in its matrix and solves for the surplus by fixed point: the same equations, so
  // the two agree to round-off, and a run with the aeroelastic terms frozen differs.
  BeamSpec s;
  s.vertical_modes = 3;
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  const auto m = static_cast<Eigen::Index>(basis.num_modes_stored());
  const double dt = 0.01, T = 20, W = 2 * M_PI * 1.3;
  const auto nt = static_cast<Eigen::Index>(std::llround(T / dt)) + 1;
  buffeting::ModalWindLoads L;
  L.dt_s = dt;
  L.Q.resize(m, nt);
  L.C_ae.resize(m, m);
  L.K_ae.resize(m, m);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {  // non-symmetric, of the size of the structural terms
      L.C_ae(i, j) = 0.3 * basis.omega_rad_s[i] * (i == j ? 0.2 : 0.05 * static_cast<double>(i - j));
      L.K_ae(i, j) = 0.2 * basis.omega_rad_s[i] * basis.omega_rad_s[j] * (i == j ? 0.3 : 0.04 * static_cast<double>(j - i));
    }
  auto run_with = [&](double ramp_s) {
    buffeting::ModalWindLoads Lr = L;
    Lr.ramp_s = ramp_s;
    for (Eigen::Index k = 0; k < nt; ++k) {
      const double t = dt * static_cast<double>(k), r = buffeting::wind_ramp_factor(t, ramp_s);
      for (Eigen::Index i = 0; i < m; ++i) Lr.Q(i, k) = r * r * (50.0 + 20.0 * std::cos(W * t + static_cast<double>(i)));
    }
    vbi::Scenario sc = vbi::test::one_lane(basis);
    sc.damping_ratio = {0.01};
    sc.deck_wind = &Lr;
    vbi::SolverOptions opt;
    opt.dt_s = dt;
    opt.end_time_s = T;
    opt.bridge_static_start = false;
    const vbi::RunResult rv = vbi::run_coupled(sc, opt);
    const Eigen::VectorXd xi = Eigen::VectorXd::Constant(m, 0.01);
    const buffeting::ModalResponse rb = buffeting::integrate_newmark(basis.omega_rad_s, xi, std::move(Lr));
    return std::make_pair(Eigen::MatrixXd(rv.q_b.transpose()), rb.q);
  };
  const auto [v0, b0] = run_with(0);
  const auto [v1, b1] = run_with(10);
  const double peak = b1.cwiseAbs().maxCoeff();
  const double e0 = (v0 - b0).cwiseAbs().maxCoeff() / b0.cwiseAbs().maxCoeff();
  const double e1 = (v1 - b1).cwiseAbs().maxCoeff() / peak;
  // The buffeting integrator on the ramped loads but with the aeroelastic terms frozen.
  buffeting::ModalWindLoads Lf = L;
  Lf.Q.resize(m, nt);
  for (Eigen::Index k = 0; k < nt; ++k) {
    const double t = dt * static_cast<double>(k), r = buffeting::wind_ramp_factor(t, 10);
    for (Eigen::Index i = 0; i < m; ++i) Lf.Q(i, k) = r * r * (50.0 + 20.0 * std::cos(W * t + static_cast<double>(i)));
  }
  const Eigen::MatrixXd bf = buffeting::integrate_newmark(basis.omega_rad_s, Eigen::VectorXd::Constant(m, 0.01),
                                                          std::move(Lf)).q;
  const double efrozen = (bf - b1).cwiseAbs().maxCoeff() / peak;
  BOOST_TEST_MESSAGE("vbi vs buffeting, no vehicle, " << m << " modes: no ramp " << e0 << ", wind ramp 10 s " << e1
                                                      << " (frozen aero differs by " << efrozen << ")");
  BOOST_TEST(e0 < 1e-10);
  BOOST_TEST(e1 < 1e-10);
  BOOST_TEST(efrozen > 1e-3);
}
