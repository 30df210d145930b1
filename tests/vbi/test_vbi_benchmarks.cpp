// The coupled solver against closed forms and published benchmarks (docs/validation.md, "vbi"):
// a moving constant force on a simply supported beam (Frýba's modal solution), the moving
// sprung mass of Yang & Yau (1997) (Biggs' one-mode formulation), static wheel loads on a rigid
// deck (lever rule of L_f, L_r).
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "vbi_test_models.hpp"
#include "wvbi/vbi/coupled_solver.hpp"

using namespace wvbi;
using vbi::test::BeamSpec;

namespace {

// Midspan deflection from the modal coordinates of the vertical modes 1..n of ss_beam_basis.
double midspan(const BeamSpec& s, const Eigen::VectorXd& q, int n) {
  double w = 0;
  for (int k = 0; k < n; ++k) w += std::sqrt(2 / (s.mass_per_m * s.L)) * std::sin((k + 1) * M_PI / 2) * q[k];
  return w;
}

}  // namespace

BOOST_AUTO_TEST_CASE(moving_force_matches_frybas_modal_solution) {
  BeamSpec s;
  s.vertical_modes = 5;
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  const double P = 100e3;
  double worst = 0;
  for (double v : {5.0, 15.0, 27.78, 50.0, 80.0, 120.0}) {
    vbi::Scenario sc = vbi::test::one_lane(basis);
    sc.vehicles.push_back({vbi::test::moving_force(P), 0, v, 0});
    vbi::SolverOptions opt;
    opt.dt_s = std::min(1e-3, s.L / v / 2000);
    const vbi::RunResult r = vbi::run_coupled(sc, opt);
    // q_n = -P A / (ω² - Ω²) (sin Ωt - Ω/ω sin ωt), Ω = nπv/L, while the force is on the span.
    double err = 0, peak = 0;
    for (int i = 0; i < r.steps; ++i) {
      const double t = r.t_s[i];
      if (t > s.L / v) break;
      Eigen::VectorXd qe(5);
      for (int n = 1; n <= 5; ++n) {
        const double w = basis.omega_rad_s[n - 1], W = n * M_PI * v / s.L, A = std::sqrt(2 / (s.mass_per_m * s.L));
        qe[n - 1] = -P * A / (w * w - W * W) * (std::sin(W * t) - W / w * std::sin(w * t));
      }
      const double we = midspan(s, qe, 5), wn = midspan(s, r.q_b.row(i).transpose(), 5);
      err = std::max(err, std::abs(wn - we));
      peak = std::max(peak, std::abs(we));
    }
    BOOST_TEST_MESSAGE("moving force v = " << v << " m/s, dt = " << opt.dt_s << " s: peak midspan deflection "
                                           << peak * 1e3 << " mm, max error " << err / peak * 100 << " % of it");
    worst = std::max(worst, err / peak);
  }
  BOOST_TEST(worst < 0.01);
}

BOOST_AUTO_TEST_CASE(sprung_mass_matches_biggs_one_mode_solution) {
  // Yang & Yau (1997): L = 25 m, EI = 2.87e9 x 2.9, μ = 2303 kg/m; M_v = 5750 kg,
  // k_v = 1595 kN/m, v = 100 km/h. Biggs' formulation: the first mode and the sprung mass,
  //   q̈ + ω² q = φ(vt) k (y − φ(vt) q),  M ÿ = −M g − k (y − φ(vt) q),
  // integrated here with RK4 at h = 1e-5 s as the reference.
  BeamSpec s;
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  const double Mv = 5750, kv = 1595e3, v = 100 / 3.6, A = std::sqrt(2 / (s.mass_per_m * s.L)), w = basis.omega_rad_s[0];
  vbi::Scenario sc = vbi::test::one_lane(basis);
  sc.vehicles.push_back({vbi::test::sprung_mass(Mv, kv, 0), 0, v, 0});
  vbi::SolverOptions opt;
  opt.dt_s = 1e-3;
  const vbi::RunResult r = vbi::run_coupled(sc, opt);
  const vbi::VehicleHistory& h = r.vehicles[0];

  using S = Eigen::Vector4d;  // q, q̇, y, ẏ
  auto f = [&](double t, const S& x) {
    const double phi = t * v <= s.L ? A * std::sin(M_PI * v * t / s.L) : 0;
    const double T = kv * (x[2] - phi * x[0]);
    return S(x[1], -w * w * x[0] + phi * T, x[3], -vbi::test::kG - T / Mv);
  };
  S x(0, 0, -Mv * vbi::test::kG / kv, 0);
  const double hstep = 1e-5;
  double t = 0, err_w = 0, err_y = 0, peak_w = 0, peak_y = 0;
  const double y0 = x[2];
  for (int i = 1; i < r.steps && r.t_s[i] <= s.L / v; ++i) {
    while (t < r.t_s[i] - 1e-12) {
      const S k1 = f(t, x), k2 = f(t + hstep / 2, x + hstep / 2 * k1), k3 = f(t + hstep / 2, x + hstep / 2 * k2),
              k4 = f(t + hstep, x + hstep * k3);
      x += hstep / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += hstep;
    }
    const double wn = midspan(s, r.q_b.row(i).transpose(), 1), we = midspan(s, Eigen::VectorXd::Constant(1, x[0]), 1);
    err_w = std::max(err_w, std::abs(wn - we));
    peak_w = std::max(peak_w, std::abs(we));
    err_y = std::max(err_y, std::abs((h.q(i, 0) - y0) - (x[2] - y0)));
    peak_y = std::max(peak_y, std::abs(x[2] - y0));
  }
  BOOST_TEST_MESSAGE("sprung mass (Yang & Yau 1997), dt = 1 ms: peak midspan deflection " << peak_w * 1e3
                     << " mm, error " << err_w / peak_w * 100 << " %; peak mass displacement " << peak_y * 1e3
                     << " mm, error " << err_y / peak_y * 100 << " %");
  BOOST_TEST(err_w / peak_w < 0.01);
  BOOST_TEST(err_y / peak_y < 0.01);
}

BOOST_AUTO_TEST_CASE(static_wheel_loads_on_a_rigid_deck_follow_the_lever_rule) {
  BeamSpec s;
  s.vertical_modes = 0;  // no modes: a rigid deck
  s.L = 40;
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  for (bool lateral : {false, true}) {
    vbi::Scenario sc = vbi::test::one_lane(basis, 0.73);
    sc.approach_length_m = 10;
    const vehicle::VehicleModel truck = vbi::test::truck13(lateral);
    sc.vehicles.push_back({truck, 0, -64.4 / 3.6, 0});
    vbi::SolverOptions opt;
    opt.dt_s = 0.01;
    const vbi::RunResult r = vbi::run_coupled(sc, opt);
    const vbi::VehicleHistory& h = r.vehicles[0];
    double err = 0;
    for (int i = 0; i < h.steps; ++i)
      for (int w = 0; w < 4; ++w)
        err = std::max(err, std::abs(h.Fz_n(i, w) - truck.static_wheel_load_n[static_cast<std::size_t>(w)]) /
                                truck.static_wheel_load_n[static_cast<std::size_t>(w)]);
    BOOST_TEST_MESSAGE(truck.name << " on a rigid deck, " << h.steps
                                  << " steps: max relative deviation of the wheel loads from the lever rule " << err);
    BOOST_TEST(err < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(a_run_too_long_for_memory_or_an_int_is_refused_with_its_figure) {
  // issue 10: refused up front with the figure, never an int wrapped around or std::bad_alloc.
  BeamSpec s;
  s.vertical_modes = 2;
  s.L = 40;
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  vbi::Scenario sc = vbi::test::one_lane(basis, 0.73);
  sc.vehicles.push_back({vbi::test::truck13(false), 0, -64.4 / 3.6, 0});
  const auto message = [&](double dt) {
    vbi::SolverOptions opt;
    opt.dt_s = dt;
    try {
      (void)vbi::run_coupled(sc, opt);
    } catch (const std::exception& e) {
      BOOST_TEST_MESSAGE("dt = " << dt << " s: " << e.what());
      return std::string(e.what());
    }
    return std::string();
  };
  BOOST_TEST(message(1e-12).find("at most 1e+09 steps") != std::string::npos);
  BOOST_TEST(message(3e-9).find("of memory, more than the") != std::string::npos);
}
