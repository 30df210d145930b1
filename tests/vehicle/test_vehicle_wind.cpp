// Wind on vehicles: relative wind Eq. (3)-(4), coefficient rule ψ -> 180° - ψ and its signs,
// actions Eq. (1), interpolation and shielding ramp, and the off-bridge finding of Fig. 3.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>

#include "vehicle_test_util.hpp"
#include "wvbi/vehicle/vehicle_aero.hpp"
#include "wvbi/vehicle/vehicle_wind.hpp"

using namespace wvbi::vehicle;

namespace {
constexpr double kPi = std::numbers::pi;
double deg(double r) { return r * 180 / kPi; }
double rad(double d) { return d * kPi / 180; }

AeroSpec eq2(std::array<double, 6> sigma) {
  AeroSpec a;
  a.area_m2 = 10.5;
  a.height_m = 1.0;
  a.sigma = sigma;
  return a;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(vehicle_wind)

BOOST_AUTO_TEST_CASE(relative_wind_is_eq_3_and_4) {
  // Driving in -x (paper Fig. 2b, V_d < 0): ψ is Eq. (4) itself.
  const double U = 20, b = rad(50), vd = -30;
  const RelativeWind w = relative_wind(U * std::sin(b), U * std::cos(b), vd);
  const double ur = std::sqrt(std::pow(U * std::cos(b) - vd, 2) + std::pow(U * std::sin(b), 2));
  const double psi = std::atan(U * std::sin(b) / (U * std::cos(b) - vd));
  BOOST_TEST_MESSAGE("U_r = " << w.speed_mps << " (Eq. 3: " << ur << "), psi = " << deg(w.psi_rad)
                              << " deg (Eq. 4: " << deg(psi) << ")");
  BOOST_TEST(w.speed_mps == ur, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(w.psi_rad == psi, boost::test_tools::tolerance(1e-14));
  // Air moves towards +y (SP), which is -y_v for a vehicle heading -x: wind from its left.
  BOOST_TEST(w.side == -1);
  // Pure cross-wind on a vehicle at rest: ψ = 90°; pure headwind: 0; pure tailwind: 180°.
  BOOST_TEST(deg(relative_wind(10, 0, 0).psi_rad) == 90.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(relative_wind(0, 0, 30).psi_rad == 0.0);
  BOOST_TEST(deg(relative_wind(0, 40, 30).psi_rad) == 180.0, boost::test_tools::tolerance(1e-12));
  // Mirror: the same wind seen by a vehicle driving +x with the mirrored wind gives the same ψ.
  const RelativeWind m = relative_wind(U * std::sin(b), -U * std::cos(b), -vd);
  BOOST_TEST(m.psi_rad == w.psi_rad, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(m.side == 1);
  // Tailwind stronger than the vehicle: ψ beyond 90° (Eq. 4 with the quadrant).
  BOOST_TEST(deg(relative_wind(10, -40, -30).psi_rad) > 90.0);
}

BOOST_AUTO_TEST_CASE(eq2_values_and_the_mirror_rule) {
  const AeroCoefficients c(eq2({2, 0.3, 0.2, 0.5, 0.4, 1.5}));
  const double p = rad(35);
  const auto a = c.at(p);
  BOOST_TEST(a[kSide] == 2 * std::pow(p, 0.382), boost::test_tools::tolerance(1e-14));
  BOOST_TEST(a[kLift] == 0.3 * (1 + std::sin(3 * p)), boost::test_tools::tolerance(1e-14));
  BOOST_TEST(a[kDrag] == 0.2 * (1 + 2 * std::sin(3 * p)), boost::test_tools::tolerance(1e-14));
  BOOST_TEST(a[kYaw] == -0.5 * std::pow(p, 1.77), boost::test_tools::tolerance(1e-14));
  BOOST_TEST(a[kPitch] == 0.4 * std::pow(p, 1.32), boost::test_tools::tolerance(1e-14));
  BOOST_TEST(a[kRoll] == 1.5 * std::pow(p, 0.924), boost::test_tools::tolerance(1e-14));
  // ψ > 90°: same magnitudes at 180° - ψ; drag, yaw and pitch change sign. (π - (π - p)
  // differs from p by an ulp, hence the tolerance.)
  const auto b = c.at(kPi - p);
  const auto tol = boost::test_tools::tolerance(1e-14);
  BOOST_TEST(b[kSide] == a[kSide], tol);
  BOOST_TEST(b[kLift] == a[kLift], tol);
  BOOST_TEST(b[kRoll] == a[kRoll], tol);
  BOOST_TEST(b[kDrag] == -a[kDrag], tol);
  BOOST_TEST(b[kYaw] == -a[kYaw], tol);
  BOOST_TEST(b[kPitch] == -a[kPitch], tol);
}

BOOST_AUTO_TEST_CASE(eq1_actions_and_their_signs) {
  const AeroCoefficients c(eq2({2, 0.3, 0.2, 0.5, 0.4, 1.5}));
  RelativeWind w{25.0, rad(60), 1};
  const WindLoad6 f = wind_load(c, w);
  const double q = 0.5 * 1.225 * 25 * 25 * 10.5;
  const auto k = c.at(w.psi_rad);
  BOOST_TEST(f[1] == q * k[kSide], boost::test_tools::tolerance(1e-14));  // Eq. (1a), to the lee (+y_v)
  BOOST_TEST(f[3] == -q * 1.0 * k[kRoll], boost::test_tools::tolerance(1e-14));  // overturns to +y_v
  w.side = -1;  // the same wind from the other side: side force, roll and yaw change sign
  const WindLoad6 g = wind_load(c, w);
  BOOST_TEST(g[1] == -f[1]);
  BOOST_TEST(g[3] == -f[3]);
  BOOST_TEST(g[5] == -f[5]);
  BOOST_TEST(g[0] == f[0]);
  BOOST_TEST(g[2] == f[2]);
  BOOST_TEST(g[4] == f[4]);
}

BOOST_AUTO_TEST_CASE(table_model_interpolates_and_mirrors) {
  AeroSpec a = eq2({});
  a.model = CoefficientModel::Table;
  a.table_psi_deg = {0, 45, 90};
  a.table = {{{0, 2, 4}, {0, 0, 0}, {1, 1, 1}, {0, 0, 0}, {0, 0, 0}, {0, 1, 2}}};
  const AeroCoefficients c(a);
  BOOST_TEST(c.at(rad(22.5))[kSide] == 1.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c.at(rad(135))[kSide] == 2.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(c.at(rad(135))[kDrag] == -1.0, boost::test_tools::tolerance(1e-12));
  // A table to 180° is used as given, without the mirror.
  a.table_psi_deg = {0, 90, 180};
  a.table = {{{0, 4, 3}, {0, 0, 0}, {1, 0, 1}, {0, 0, 0}, {0, 0, 0}, {0, 1, 2}}};
  BOOST_TEST(AeroCoefficients(a).at(rad(180))[kDrag] == 1.0);
  BOOST_TEST(AeroCoefficients(a).at(rad(135))[kSide] == 3.5, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(side_force_peaks_for_headwinds_between_40_and_60_deg) {
  // Paper Sect. 2, Fig. 3: V_d = -30 m/s, mean wind only. The argmax of the side force depends on
  // the shape of Eq. (2a) alone (σ1 scales it), so this holds for any preset.
  const AeroCoefficients c(test::preset("truck-13dof").aero);
  for (double ratio : {0.5, 1.0, 1.5, 2.0}) {
    const double U = ratio * 30;
    double best = -1, best_beta = -1;
    for (int b10 = 0; b10 <= 1800; ++b10) {
      const double b = rad(b10 / 10.0);
      const WindLoad6 f = wind_load(c, relative_wind(U * std::sin(b), U * std::cos(b), -30));
      if (std::abs(f[1]) > best) {
        best = std::abs(f[1]);
        best_beta = b10 / 10.0;
      }
    }
    BOOST_TEST_MESSAGE("U/|V_d| = " << ratio << ": side force peaks at beta = " << best_beta
                                    << " deg (" << best / 1000 << " kN)");
    BOOST_TEST(best_beta >= 40.0);
    BOOST_TEST(best_beta <= 60.0);
  }
}

BOOST_AUTO_TEST_CASE(interpolation_and_shielding_ramp) {
  // Approach slab from x = 1100 to the deck joint at x = 1000; the vehicle drives in -x.
  const VehicleWindLoads loads(AeroCoefficients(eq2({2, 0, 0, 0, 0, 1})), {900, 1000, 1100},
                               ShieldingRamp{1100, 1000});
  Eigen::VectorXd u(3), v(3);
  u << 10, 20, 30;
  v << 1, 2, 3;
  BOOST_TEST(loads.interpolate(950, u) == 15.0);
  BOOST_TEST(loads.interpolate(2000, u) == 30.0);  // clamped at the end point
  // Front wheels at the start of the approach: no wind at all.
  VehicleWindState s = loads.evaluate(1103, 1100, -30, u, v);
  BOOST_TEST(s.ramp == 0.0);
  BOOST_TEST(s.u_tot_mps == 0.0);
  BOOST_TEST(s.relative.psi_rad == 0.0);  // only the driving wind
  // Half-way: half the wind; on the deck: full.
  s = loads.evaluate(1053, 1050, -30, u, v);
  BOOST_TEST(s.ramp == 0.5);
  BOOST_TEST(s.u_tot_mps == 0.5 * loads.interpolate(1053, u), boost::test_tools::tolerance(1e-14));
  s = loads.evaluate(998, 995, -30, u, v);
  BOOST_TEST(s.ramp == 1.0);
  // Driving in -x, wind towards +y: it blows towards the vehicle's right (-y_v).
  BOOST_TEST(s.across_wind_local_mps == -s.u_tot_mps);
  BOOST_TEST(s.relative.side == -1);
  BOOST_TEST(s.u_tot_mps == loads.interpolate(998, u));
  // A strided view (a column of a row-major node x time record) works without a copy.
  Eigen::Matrix<double, 3, 4, Eigen::RowMajor> rec;
  rec.setZero();
  rec.col(2) = u;
  const NodeValues col(Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<>>(rec.data() + 2, 3,
                                                                                   Eigen::InnerStride<>(4)));
  BOOST_TEST(loads.interpolate(950, col) == 15.0);
}

BOOST_AUTO_TEST_SUITE_END()
