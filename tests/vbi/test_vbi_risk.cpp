// Risk ratios of Eq. (28) and the symmetries of the coupled run (docs/validation.md, "vbi"): no
// wind on a smooth road gives η = 0 to round-off; the mirrored wind angle with the opposite
// driving direction gives the mirrored run.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>

#include "vbi_test_models.hpp"
#include "wvbi/vbi/coupled_solver.hpp"
#include "wvbi/vbi/risk.hpp"

using namespace wvbi;
using vbi::test::BeamSpec;

namespace {

BeamSpec deck_spec() {
  BeamSpec s;
  s.L = 60;
  s.elements = 60;
  s.mass_per_m = 8000;
  s.EI = 4e10;
  s.vertical_modes = 4;
  s.lateral_modes = 3;
  s.EI_lateral = 2e11;
  s.torsion_modes = 3;
  s.GJ = 3e10;
  s.polar_mass_per_m = 8000 * 4.0;
  return s;
}

// A mean wind Û at angle β (no turbulence) seen by a vehicle with speed V (Eq. 3, 4), with a
// side force, lift and roll moment of made-up coefficients: the test needs a wind load that
// depends on the relative wind, not the paper's vehicle data.
vbi::VehicleWindSource steady_wind(double U, double beta_deg, double V) {
  return [=](int, double, double, vbi::VehicleWindSample& s) {
    const double b = beta_deg * M_PI / 180, dir = V > 0 ? 1 : -1;
    const double u_loc = dir * U * std::sin(b);              // across the vehicle, + to its left
    const double v_rel = dir * U * std::cos(b) - std::abs(V);  // along it, + from behind
    s.relative_speed_mps = std::hypot(u_loc, v_rel);
    s.relative_angle_rad = std::atan2(std::abs(u_loc), -v_rel);
    s.across_wind_local_mps = u_loc;
    const double qA = 0.5 * 1.225 * s.relative_speed_mps * s.relative_speed_mps * 10.5;
    const double side = qA * 5.0 * std::pow(std::min(s.relative_angle_rad, M_PI - s.relative_angle_rad), 0.382);
    s.side_force_n = side;
    s.load_local.setZero();
    s.load_local[1] = u_loc >= 0 ? side : -side;                 // blows the vehicle to its leeward side
    s.load_local[2] = qA * 0.3;                                  // lift
    s.load_local[3] = -1.0 * s.load_local[1];                    // side force 1 m above the centroid
  };
}

vbi::RoadLine road(double x0, double x1, double phase) {
  vbi::RoadLine r;
  r.x0_m = x0;
  r.dx_m = 0.01;
  const auto n = static_cast<std::size_t>(std::llround((x1 - x0) / r.dx_m)) + 1;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = x0 + static_cast<double>(i) * r.dx_m;
    r.r_m.push_back(0.004 * std::sin(2 * M_PI * x / 7.3 + phase) + 0.002 * std::sin(2 * M_PI * x / 1.9 + 2 * phase));
  }
  return r;
}

vbi::RoadLine reversed(vbi::RoadLine r) {
  std::reverse(r.r_m.begin(), r.r_m.end());
  return r;
}

}  // namespace

BOOST_AUTO_TEST_CASE(no_wind_and_a_smooth_road_give_zero_risk) {
  const BeamSpec s = deck_spec();
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  vbi::Scenario sc = vbi::test::one_lane(basis, 0.0);
  sc.approach_length_m = 20;
  sc.damping_ratio = {0.01};
  const vehicle::VehicleModel truck = vbi::test::truck13();
  sc.vehicles.push_back({truck, 0, 64.4 / 3.6, 0});
  vbi::SolverOptions opt;
  const vbi::RunResult r = vbi::run_coupled(sc, opt);
  const vbi::RiskHistory risk = vbi::risk_ratios(truck, r.vehicles[0]);
  const double eo = risk.eta_o.cwiseAbs().maxCoeff(), es = risk.eta_s.cwiseAbs().maxCoeff(),
               ey = risk.eta_y.cwiseAbs().maxCoeff();
  const double deflection = r.q_b.col(0).cwiseAbs().maxCoeff();
  BOOST_TEST_MESSAGE("no wind, smooth road, lane on the centroid: max |eta_o| " << eo << ", |eta_s| " << es
                                                                                 << ", |eta_y| " << ey
                                                                                 << " (first-mode amplitude "
                                                                                 << deflection << ")");
  BOOST_TEST(deflection > 0);  // the deck did move
  BOOST_TEST(eo < 1e-12);
  BOOST_TEST(es == 0);
  BOOST_TEST(ey < 1e-12);
  BOOST_TEST(!risk.lift_off);
  BOOST_TEST(risk.peak_y.found);
}

BOOST_AUTO_TEST_CASE(mirrored_wind_angle_and_direction_mirror_the_run) {
  const BeamSpec s = deck_spec();
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  const vehicle::VehicleModel truck = vbi::test::truck13();
  const double V = 20, L = s.L, app = 15;
  vbi::RunResult runs[2];
  vbi::RiskHistory risks[2];
  for (int k = 0; k < 2; ++k) {
    vbi::Scenario sc = vbi::test::one_lane(basis, 0.73);
    sc.approach_length_m = app;
    sc.damping_ratio = {0.01};
    vbi::RoadLine minus = road(-app - 20, L + app + 20, 0.3), plus = road(-app - 20, L + app + 20, 1.7);
    sc.lanes[0].road_minus_y = k == 0 ? minus : reversed(minus);
    sc.lanes[0].road_plus_y = k == 0 ? plus : reversed(plus);
    const double v = k == 0 ? V : -V;
    sc.vehicles.push_back({truck, 0, v, 0});
    sc.vehicle_wind = steady_wind(25, k == 0 ? 50 : 130, v);
    vbi::SolverOptions opt;
    runs[k] = vbi::run_coupled(sc, opt);
    risks[k] = vbi::risk_ratios(truck, runs[k].vehicles[0]);
  }
  const vbi::VehicleHistory &a = runs[0].vehicles[0], &b = runs[1].vehicles[0];
  BOOST_TEST_REQUIRE(a.steps == b.steps);
  // Wheels 0, 1 (left) of A are wheels 2, 3 (right) of B; lateral forces change sign.
  const int mirror[4] = {2, 3, 0, 1};
  double fz = 0, fy = 0, fscale = 0, eta = 0, deck = 0, dscale = 0;
  for (int i = 0; i < a.steps; ++i) {
    for (int w = 0; w < 4; ++w) {
      fz = std::max(fz, std::abs(a.Fz_n(i, w) - b.Fz_n(i, mirror[w])));
      fy = std::max(fy, std::abs(a.Fy_n(i, w) + b.Fy_n(i, mirror[w])));
      fscale = std::max(fscale, std::abs(a.Fz_n(i, w)));
    }
    eta = std::max({eta, std::abs(risks[0].eta_o[i] - risks[1].eta_o[i]), std::abs(risks[0].eta_s[i] - risks[1].eta_s[i]),
                    std::abs(risks[0].eta_y[i] - risks[1].eta_y[i])});
  }
  // Mode n of each family is symmetric (n odd) or antisymmetric (n even) about midspan.
  int k = 0;
  for (int fam : {s.vertical_modes, s.lateral_modes, s.torsion_modes})
    for (int n = 1; n <= fam; ++n, ++k) {
      const double sign = n % 2 ? 1 : -1;
      deck = std::max(deck, (runs[0].q_b.col(k) - sign * runs[1].q_b.col(k)).cwiseAbs().maxCoeff());
      dscale = std::max(dscale, runs[0].q_b.col(k).cwiseAbs().maxCoeff());
    }
  BOOST_TEST_MESSAGE("mirror beta 50/130 deg, V = +-20 m/s: wheel F_Z difference " << fz / fscale << " (relative), F_Y "
                                                                                   << fy / fscale << ", eta " << eta
                                                                                   << ", deck modes " << deck / dscale
                                                                                   << "; peak eta_o "
                                                                                   << risks[0].peak_o.value << ", eta_s "
                                                                                   << risks[0].peak_s.value << ", eta_y "
                                                                                   << risks[0].peak_y.value);
  BOOST_TEST(risks[0].peak_y.value > 0.01);  // the wind did act
  BOOST_TEST(fz / fscale < 1e-9);
  BOOST_TEST(fy / fscale < 1e-9);
  BOOST_TEST(eta < 1e-9);
  BOOST_TEST(deck / dscale < 1e-9);
}

// The two lateral contacts of an axle share one column of the contact coupling (docs/vbi.md,
// "Solution per step"): the same update, not an approximation. Against the run whose front-right
// lateral damper is 1e-9 larger (so that no column is shared): two trucks in opposite directions,
// entering and leaving at different times, with wind and a rough road.
BOOST_AUTO_TEST_CASE(axle_columns_give_the_unshared_solution) {
  const BeamSpec s = deck_spec();
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  const vehicle::VehicleModel truck = vbi::test::truck13();
  vehicle::VehicleModel split = truck;
  const double delta = 1e-9;
  vehicle::WheelContact& w = split.wheels[2];
  split.C(w.dof_lateral, w.dof_lateral) += delta * w.c_lateral_ns_per_m;
  w.c_lateral_ns_per_m *= 1 + delta;
  const double app = 15;
  vbi::RunResult runs[2];
  for (int k = 0; k < 2; ++k) {
    vbi::Scenario sc = vbi::test::one_lane(basis, 0.73);
    sc.approach_length_m = app;
    sc.damping_ratio = {0.01};
    sc.lanes[0].road_minus_y = road(-app - 20, s.L + app + 20, 0.3);
    sc.lanes[0].road_plus_y = road(-app - 20, s.L + app + 20, 1.7);
    sc.vehicles.push_back({k == 0 ? truck : split, 0, 20, 0});
    sc.vehicles.push_back({k == 0 ? truck : split, 0, -15, 1.5});
    sc.vehicle_wind = steady_wind(25, 50, 20);
    runs[k] = vbi::run_coupled(sc, vbi::SolverOptions{});
  }
  BOOST_TEST(runs[0].max_coupled_contacts == 16);
  BOOST_TEST(runs[0].max_coupled_columns == 12);  // 2 x (4 vertical + 2 lateral pairs)
  BOOST_TEST(runs[1].max_coupled_columns == 14);  // the split pair of each truck is not shared
  BOOST_TEST(runs[0].capacitance_factorisations > 2);  // entries and exits refactor
  double deck = 0, dscale = 0, force = 0, fscale = 0;
  deck = (runs[0].q_b - runs[1].q_b).cwiseAbs().maxCoeff();
  dscale = runs[0].q_b.cwiseAbs().maxCoeff();
  for (int v = 0; v < 2; ++v) {
    const vbi::VehicleHistory &a = runs[0].vehicles[static_cast<std::size_t>(v)], &b = runs[1].vehicles[static_cast<std::size_t>(v)];
    BOOST_TEST_REQUIRE(a.steps == b.steps);
    force = std::max({force, (a.Fz_n - b.Fz_n).cwiseAbs().maxCoeff(), (a.Fy_n - b.Fy_n).cwiseAbs().maxCoeff()});
    fscale = std::max(fscale, a.Fz_n.cwiseAbs().maxCoeff());
  }
  BOOST_TEST_MESSAGE("shared axle columns against unshared (lateral damper + " << delta << "): deck modes "
                     << deck / dscale << ", wheel forces " << force / fscale << " (relative); "
                     << runs[0].capacitance_factorisations << " factorisations, " << runs[0].capacitance_iterations
                     << " sweeps");
  BOOST_TEST(dscale > 0);
  BOOST_TEST(deck / dscale < 1e-8);
  BOOST_TEST(force / fscale < 1e-8);
}

BOOST_AUTO_TEST_CASE(risk_ratios_follow_eq_28_on_given_forces) {
  const vehicle::VehicleModel truck = vbi::test::truck13();
  vbi::VehicleHistory h;
  h.steps = 2;
  h.t_s.resize(2);
  h.t_s << 0, 1;
  h.x_ref_m.resize(2);
  h.x_ref_m << 5, 6;
  h.Fz_n.resize(2, 4);
  h.Fy_n.resize(2, 4);
  // Wheels: front-left, rear-left, front-right, rear-right.
  h.Fz_n << 30e3, 20e3, 10e3, 5e3,  //
      30e3, 20e3, 10e3, -1e3;
  h.Fy_n << 3e3, 4e3, 2e3, 1e3,  //
      0, 0, 0, 0;
  h.side_force_n.resize(2);
  h.side_force_n << 7e3, 0;
  h.across_wind_local_mps.resize(2);
  h.across_wind_local_mps << 4, -4;  // from the right, then from the left
  h.on_deck = {1, 1};
  const vbi::RiskHistory r = vbi::risk_ratios(truck, h, 0.7);
  BOOST_TEST(r.eta_o[0] == (50e3 - 15e3) / 65e3, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(r.eta_s[0] == 7e3 / (0.7 * 65e3), boost::test_tools::tolerance(1e-14));
  BOOST_TEST(r.eta_y[0] == std::max(5e3 / (0.7 * 40e3), 5e3 / (0.7 * 25e3)), boost::test_tools::tolerance(1e-14));
  BOOST_TEST(r.eta_o[1] == (9e3 - 50e3) / 59e3, boost::test_tools::tolerance(1e-14));  // left is windward now
  BOOST_TEST(r.lift_off);
  BOOST_TEST(r.lift_off_wheel == "rear-right");
  BOOST_TEST(r.lift_off_t_s == 1.0);
  BOOST_TEST(r.peak_o.x_ref_m == 5.0);
  BOOST_TEST(!r.accident_y);
}
