// Assembly of vehicles from their YAML description: matrix properties, a closed-form quarter
// car, static wheel loads against the lever rule, the wind-load map, and the presets.
#include <boost/test/unit_test.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "vehicle_test_util.hpp"
#include "wvbi/vehicle/vehicle_aero.hpp"
#include "wvbi/vehicle/vehicle_modes.hpp"
#include "wvbi/vehicle/vehicle_wind.hpp"

using namespace wvbi::vehicle;
using wvbi::vehicle::test::assemble_text;

namespace {

double min_eig(const Eigen::MatrixXd& a) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().minCoeff();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(vehicle_assembly)

BOOST_AUTO_TEST_CASE(presets_are_symmetric_and_definite) {
  for (const auto& name : preset_names()) {
    const VehicleModel m = assemble_vehicle(test::preset(name));
    BOOST_TEST_CONTEXT(name) {
      BOOST_TEST(m.num_dofs() == 13);
      const double sym_k = (m.K - m.K.transpose()).norm() / m.K.norm();
      const double sym_c = (m.C - m.C.transpose()).norm() / m.C.norm();
      BOOST_TEST_MESSAGE(name << ": |K-K^T|/|K| = " << sym_k << ", |C-C^T|/|C| = " << sym_c
                              << ", min eig M = " << min_eig(m.M) << ", min eig K = " << min_eig(m.K)
                              << ", min eig C = " << min_eig(m.C));
      BOOST_TEST(sym_k == 0.0);
      BOOST_TEST(sym_c == 0.0);
      BOOST_TEST(min_eig(m.M) > 0);  // every DOF carries mass
      BOOST_TEST(min_eig(m.K) > 0);  // tyres on a fixed road: no rigid-body mode
      BOOST_TEST(min_eig(m.C) > -1e-9 * m.C.norm());  // dashpots dissipate: semi-definite
      BOOST_TEST(m.wheels.size() == 4u);
    }
  }
}

BOOST_AUTO_TEST_CASE(truck_preset_is_table_1) {
  const VehicleModel m = assemble_vehicle(test::preset("truck-13dof"));
  BOOST_TEST(m.total_mass_kg == 4480 + 2 * 800 + 2 * 710);
  BOOST_TEST(m.dof_names[0] == "body.heave");
  BOOST_TEST(m.dof_names[5] == "wheel.front-left.heave");
  BOOST_TEST(m.M(0, 0) == 4480);
  BOOST_TEST(m.M(2, 2) == 1349);    // roll
  BOOST_TEST(m.M(3, 3) == 5516);    // pitch
  BOOST_TEST(m.M(4, 4) == 100000);  // yaw
  // Body heave: four upper vertical springs of 399 kN/m.
  BOOST_TEST(m.K(0, 0) == 4 * 399e3, boost::test_tools::tolerance(1e-12));
  // Body pitch: 2·399e3·(3² + 5²); roll: 4·399e3·1.1² + 4·299e3·0.8² (lateral springs 0.8 m
  // below the centroid).
  BOOST_TEST(m.K(3, 3) == 2 * 399e3 * (9 + 25), boost::test_tools::tolerance(1e-12));
  BOOST_TEST(m.K(2, 2) == 4 * 399e3 * 1.21 + 4 * 299e3 * 0.64, boost::test_tools::tolerance(1e-12));
  // Sway-roll coupling of the low lateral springs: K(sway, roll) = 4·299e3·0.8.
  BOOST_TEST(std::abs(m.K(1, 2)) == 4 * 299e3 * 0.8, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(front_axle_offset_m(m) == 3.0);  // L_f
  const WheelContact& fl = m.wheels[0];
  BOOST_TEST(fl.k_vertical_n_per_m == 351e3);
  BOOST_TEST(fl.k_lateral_n_per_m == 121e3);
  BOOST_TEST(fl.c_vertical_ns_per_m == 800);
  BOOST_TEST(m.K(fl.dof_vertical, fl.dof_vertical) == 399e3 + 351e3);
  BOOST_TEST(m.C(fl.dof_lateral, fl.dof_lateral) == 23.21e3 + 800, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(static_wheel_loads_follow_the_lever_rule) {
  for (const auto& name : preset_names()) {
    const VehicleSpec spec = test::preset(name);
    const VehicleModel m = assemble_vehicle(spec);
    const auto& body = spec.bodies[0];
    const double lf = m.wheels[0].x_m, lr = -m.wheels[2].x_m, g = kGravity_mps2;
    const double front = body.mass_kg * g * lr / (lf + lr) / 2 + spec.bodies[1].mass_kg * g;
    const double rear = body.mass_kg * g * lf / (lf + lr) / 2 + spec.bodies[3].mass_kg * g;
    double worst = 0, sum = 0;
    for (std::size_t w = 0; w < 4; ++w) {
      const double want = w < 2 ? front : rear;
      worst = std::max(worst, std::abs(m.static_wheel_load_n[w] - want) / want);
      sum += m.static_wheel_load_n[w];
    }
    BOOST_TEST_MESSAGE(name << ": front wheel " << m.static_wheel_load_n[0] << " N (lever rule "
                            << front << "), rear " << m.static_wheel_load_n[2] << " N (" << rear
                            << "); worst relative error " << worst);
    BOOST_TEST(worst < 1e-12);
    BOOST_TEST(std::abs(sum - m.total_mass_kg * g) < 1e-9 * sum);
  }
}

BOOST_AUTO_TEST_CASE(quarter_car_frequencies_match_closed_form) {
  const double ms = 400, mu = 45, ks = 22e3, kt = 190e3;
  std::string msg;
  bool ok = false;
  const VehicleModel m = assemble_text(test::quarter_car(ms, mu, ks, kt), msg, ok);
  BOOST_TEST_REQUIRE(ok, msg);
  const VehicleModes modes = vehicle_modes(m);
  // ms·mu·λ² - (ms(ks+kt) + mu·ks)·λ + ks·kt = 0, λ = ω².
  const double b = ms * (ks + kt) + mu * ks, disc = std::sqrt(b * b - 4 * ms * mu * ks * kt);
  const double f1 = std::sqrt((b - disc) / (2 * ms * mu)) / (2 * std::numbers::pi);
  const double f2 = std::sqrt((b + disc) / (2 * ms * mu)) / (2 * std::numbers::pi);
  const double e1 = std::abs(modes.frequency_hz[0] - f1) / f1, e2 = std::abs(modes.frequency_hz[1] - f2) / f2;
  BOOST_TEST_MESSAGE("quarter car: " << modes.frequency_hz[0] << " Hz (closed form " << f1 << ", rel. error "
                                     << e1 << "), " << modes.frequency_hz[1] << " Hz (" << f2 << ", " << e2 << ")");
  BOOST_TEST(e1 < 1e-12);
  BOOST_TEST(e2 < 1e-12);
  BOOST_TEST(modes.dominant[0] == "body.heave");
  BOOST_TEST(modes.dominant[1] == "wheel.w.heave");
  // Static: tyre carries everything.
  BOOST_TEST(std::abs(m.static_wheel_load_n[0] - (ms + mu) * kGravity_mps2) < 1e-9 * ms * 10);
}

BOOST_AUTO_TEST_CASE(modal_damping_ratio_of_a_single_dof) {
  // A body on a tyre (1 DOF): ζ = c / (2 sqrt(k m)) exactly.
  const std::string text =
      "name: one\nsource: test\nbodies: []\n"
      "wheels:\n  - {name: w, mass_kg: 100, x_m: 0, y_m: 0, dofs: [heave], tyre: "
      "{k_vertical_n_per_m: 40000, c_vertical_ns_per_m: 400}}\n"
      "aerodynamics: {area_m2: 1, height_m: 1, body: w, model: eq2, sigma: [1, 0, 0, 0, 0, 0]}\n";
  std::string msg;
  bool ok = false;
  const VehicleModel m = assemble_text(text, msg, ok);
  BOOST_TEST_REQUIRE(ok, msg);
  const VehicleModes modes = vehicle_modes(m);
  const double zeta = 400 / (2 * std::sqrt(40000.0 * 100));
  BOOST_TEST_MESSAGE("one DOF: zeta = " << modes.damping_ratio[0] << " (closed form " << zeta << ")");
  BOOST_TEST(modes.damping_ratio[0] == zeta, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(wind_load_map_moves_forces_to_the_body_dofs) {
  // A side force at a reference point 0.5 m above and 1 m ahead of the centroid rolls and yaws
  // the body: M_x = -0.5·F_y... (r × F with r = (1, 0, 0.5), F = (0, F_y, 0)).
  VehicleSpec spec = test::preset("truck-13dof");
  spec.aero.reference_point_m = {1.0, 0.0, 0.5};
  const VehicleModel m = assemble_vehicle(spec);
  WindLoad6 f = WindLoad6::Zero();
  f[1] = 1000;
  const Eigen::VectorXd g = m.wind_load_map * f;
  BOOST_TEST(g[1] == 1000);   // sway
  BOOST_TEST(g[2] == -500);   // roll = r_y F_z - r_z F_y
  BOOST_TEST(g[3] == 0);      // pitch
  BOOST_TEST(g[4] == 1000);   // yaw = r_x F_y
  BOOST_TEST(g.tail(8).norm() == 0);  // nothing on the wheels
  f.setZero();
  f[5] = 7;  // a pure moment goes straight to its rotation
  BOOST_TEST((m.wind_load_map * f)[4] == 7);
}

BOOST_AUTO_TEST_CASE(truck_modes_are_printed_and_plausible) {
  const VehicleModel m = assemble_vehicle(test::preset("truck-13dof"));
  const VehicleModes modes = vehicle_modes(m);
  for (Eigen::Index k = 0; k < modes.frequency_hz.size(); ++k)
    BOOST_TEST_MESSAGE("truck mode " << k + 1 << ": " << modes.frequency_hz[k] << " Hz, "
                                     << modes.dominant[static_cast<std::size_t>(k)] << ", zeta "
                                     << modes.damping_ratio[k]);
  // Mass-normalised: Φᵀ M Φ = I.
  const Eigen::MatrixXd I = modes.shapes.transpose() * m.M * modes.shapes;
  BOOST_TEST((I - Eigen::MatrixXd::Identity(13, 13)).norm() < 1e-10);
  // Body bounce of a truck on 4 x (399 in series with 351 kN/m) springs: between 1 and 3 Hz.
  const double k_series = 399e3 * 351e3 / (399e3 + 351e3);
  const double bounce = std::sqrt(4 * k_series / 4480) / (2 * std::numbers::pi);
  BOOST_TEST_MESSAGE("uncoupled bounce estimate " << bounce << " Hz");
  bool found = false;
  for (Eigen::Index k = 0; k < 13; ++k)
    if (modes.dominant[static_cast<std::size_t>(k)] == "body.heave")
      found = found || std::abs(modes.frequency_hz[k] - bounce) < 0.35 * bounce;
  BOOST_TEST(found);
}

BOOST_AUTO_TEST_SUITE_END()
