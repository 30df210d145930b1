// Config reading, profile, lags Eq. (10) of the four-node case (paper Sect. 5.2), phases.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "wind_test_util.hpp"
#include "meshio/random_phases.hpp"
#include "wvbi/wind/site_model.hpp"

using namespace wvbi;
using namespace wvbi::wind;

BOOST_AUTO_TEST_SUITE(wind_geometry)

BOOST_AUTO_TEST_CASE(four_node_lags_follow_eq10) {
  // Paper's printed lags: β = 45°: 0, 20.3, 20.6, 49.0 s; β = 135°: 48.5, 25.2, 24.8, 0 s.
  const double paper45[] = {0, 20.3, 20.6, 49.0}, paper135[] = {48.5, 25.2, 24.8, 0};
  for (double beta : {45.0, 90.0, 135.0}) {
    const WindConfig c = wind_test::parse(wind_test::four_nodes_yaml(beta, 0.01, 600));
    const SiteModel s = build_site_model(c, resolve_points(c.points));
    const double xr = beta < 90 ? 0.0 : (beta > 90 ? 1307.0 : 0.0);
    for (std::size_t j = 0; j < 4; ++j) {
      // Closed form: Eq. (21) U = U_b ln(z/z0)/ln(29.5/z0), Eq. (10) Δt = (x - x_r) cos β / U.
      const double U = 20.0 * std::log(s.z[j] / 0.05) / std::log(29.5 / 0.05);
      const double lag = beta == 90.0 ? 0.0 : (s.x[j] - xr) * std::cos(beta * M_PI / 180) / U;
      BOOST_TEST(s.U[j] == U, boost::test_tools::tolerance(1e-12));
      BOOST_TEST(s.lag_s[j] == lag, boost::test_tools::tolerance(1e-9));
      BOOST_TEST(s.lag_s[j] >= 0.0);
      const double paper = beta == 45 ? paper45[j] : (beta == 135 ? paper135[j] : 0.0);
      BOOST_TEST_MESSAGE("beta " << beta << " node " << j + 1 << ": U = " << s.U[j]
                                 << " m/s, lag Eq.(10) = " << s.lag_s[j] << " s, paper " << paper
                                 << " s, difference " << s.lag_s[j] - paper << " s");
    }
    BOOST_TEST(s.reference == (beta < 90 ? 0 : (beta > 90 ? 3 : -1)));
    if (beta == 45.0) {
      // The two midspan lags agree with the paper's 20.3 and 20.6 s, which are Eq. (10)'s
      // 20.34 and 20.67 s cut (not rounded) to 0.1 s.
      BOOST_TEST((s.lag_s[1] >= 20.3 && s.lag_s[1] < 20.4));
      BOOST_TEST((s.lag_s[2] >= 20.6 && s.lag_s[2] < 20.7));
    }
  }
}

BOOST_AUTO_TEST_CASE(exact_trigonometry_at_right_angles) {
  double s = 0, c = 0;
  sincos_deg(90, s, c);
  BOOST_TEST((s == 1.0 && c == 0.0));
  sincos_deg(180, s, c);
  BOOST_TEST((s == 0.0 && c == -1.0));
  sincos_deg(270, s, c);
  BOOST_TEST((s == -1.0 && c == 0.0));
  sincos_deg(45, s, c);
  BOOST_TEST(s == std::sqrt(0.5), boost::test_tools::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(en1991_profile_and_length_scale) {
  const std::string y =
      "points: [[0, 10], [100, 48.1]]\nbeta_deg: 90\n"
      "profile: {model: en1991, terrain_category: II, basic_speed_mps: 25}\n"
      "length_scales: {model: en1991}\ndt_s: 0.1\nduration_s: 100\nseed: 1\n";
  const WindConfig c = wind_test::parse(y);
  const SiteModel s = build_site_model(c, resolve_points(c.points));
  // EN 1991-1-4: k_r = 0.19 for category II, v_m(10) = 0.19 ln(10/0.05) 25 = 25.17 m/s.
  BOOST_TEST(s.U[0] == 0.19 * std::log(10 / 0.05) * 25, boost::test_tools::tolerance(1e-12));
  // L(z) = 300 (z/200)^(0.67 + 0.05 ln 0.05): 143 m at 48.1 m (the paper quotes 139 m).
  const double L = 300 * std::pow(48.1 / 200, 0.67 + 0.05 * std::log(0.05));
  BOOST_TEST(s.length[0][1] == L, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.length[1][1] == 0.25 * L, boost::test_tools::tolerance(1e-12));
  BOOST_TEST_MESSAGE("EN 1991-1-4 L_u(48.1 m) = " << L
                                                  << " m; I_u(10 m) = " << s.sigma[0][0] / s.U[0]);
  BOOST_TEST(s.sigma[0][0] / s.U[0] == 1 / std::log(10 / 0.05),
             boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(kaimal_spectrum_integrates_to_the_variance) {
  const WindConfig c = wind_test::parse(wind_test::four_nodes_yaml(90, 0.01, 600));
  const SiteModel s = build_site_model(c, resolve_points(c.points));
  const SpectrumModel g(c.spectrum, s);
  for (int comp = 0; comp < 3; ++comp) {
    // ∫ G df over a log grid from 1e-6 to 1e4 Hz: Eq. (23) is normalised to σ².
    double var = 0;
    const int steps = 200000;
    for (int k = 0; k < steps; ++k) {
      const double f0 = std::pow(10.0, -6 + 10.0 * k / steps),
                   f1 = std::pow(10.0, -6 + 10.0 * (k + 1) / steps);
      var += 0.5 * (g(comp, 1, f0) + g(comp, 1, f1)) * (f1 - f0);
    }
    const double target =
        s.sigma[static_cast<std::size_t>(comp)][1] * s.sigma[static_cast<std::size_t>(comp)][1];
    BOOST_TEST_MESSAGE("component " << comp << ": integral " << var << " vs sigma^2 " << target);
    BOOST_TEST(var == target, boost::test_tools::tolerance(2e-3));
  }
}

BOOST_AUTO_TEST_CASE(config_errors_point_at_the_file) {
  Diagnostics diag;
  parse_wind_config(YAML::Load("points: [[0, 10]]\nbeta_deg: 400\nprofile: {model: lg}\n"
                               "dt_s: 0.01\nduration_s: 600\ndf_hz: 0.001\nbogus: 1\n"),
                    "w.yaml", ".", diag);
  std::string all;
  for (const auto& d : diag.all()) all += d.str() + "\n";
  BOOST_TEST_MESSAGE(all);
  BOOST_TEST(all.find("w.yaml:2:11: error: wind: 'beta_deg'") != std::string::npos);
  BOOST_TEST(all.find("did you mean 'log'") != std::string::npos);
  BOOST_TEST(all.find("duration = 1/df") != std::string::npos);
  BOOST_TEST(all.find("unknown key 'bogus'") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(phases_are_a_pure_function_of_their_indices) {
  const auto s1 = phase_stream(7, 0, 1, 3), s2 = phase_stream(7, 0, 1, 3);
  BOOST_TEST(phase(s1, 12345) == phase(s2, 12345));
  BOOST_TEST(phase(s1, 1) != phase(phase_stream(7, 1, 1, 3), 1));
  double mean = 0, mean2 = 0;
  const int n = 100000;
  for (int m = 0; m < n; ++m) {
    const double t = phase(s1, static_cast<std::uint64_t>(m)) / (2 * M_PI);
    BOOST_TEST_REQUIRE((t >= 0 && t < 1));
    mean += t / n;
    mean2 += t * t / n;
  }
  BOOST_TEST_MESSAGE("uniform phases: mean " << mean << " (0.5), second moment " << mean2
                                             << " (1/3)");
  BOOST_TEST(std::abs(mean - 0.5) < 0.005);
  BOOST_TEST(std::abs(mean2 - 1.0 / 3) < 0.005);
}

BOOST_AUTO_TEST_SUITE_END()
