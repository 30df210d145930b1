// Welch estimates (wvbi/wind/welch.hpp) against closed forms: the flat spectrum of white noise,
// the spectrum of an AR(1) process, the coherence 1/sqrt(1 + r) of a signal and itself plus
// independent noise of r times its variance, a pure delay removed; then a generated field of the
// paper's four-node case (Sect. 5.2) against its Kaimal targets and Eq. (8).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <complex>
#include <filesystem>
#include <numbers>
#include <random>
#include <vector>

#include "wind_test_util.hpp"
#include "wvbi/wind/welch.hpp"
#include "wvbi/wind/wind_generator.hpp"
#include "wvbi/wind/wind_h5.hpp"

using namespace wvbi;
using namespace wvbi::wind;

namespace {

std::vector<double> white(std::size_t n, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> x(n);
  for (auto& v : x) v = g(rng);
  return x;
}

std::vector<double> ar1(std::size_t n, double phi, double sigma, std::uint64_t seed) {
  auto e = white(n + 1000, sigma, seed);
  std::vector<double> x(n);
  double prev = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    prev = phi * prev + e[i];
    if (i >= 1000) x[i - 1000] = prev;  // past the start-up transient
  }
  return x;
}

}  // namespace

BOOST_AUTO_TEST_CASE(default_segment_is_a_power_of_two_of_a_quarter_record) {
  BOOST_TEST(default_welch_segment(6000) == 1024u);
  BOOST_TEST(default_welch_segment(4096) == 1024u);
  BOOST_TEST(default_welch_segment(40) == 8u);
  BOOST_CHECK_THROW(default_welch_segment(7), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(white_noise_has_the_flat_one_sided_spectrum_2_sigma2_dt) {
  const double dt = 0.05, sigma = 1.7;
  const auto x = white(1 << 16, sigma, 11);
  const auto s = welch_psd(x.data(), x.size(), dt, {256, 0.5});
  const double target = 2.0 * sigma * sigma * dt;
  double mean = 0, worst = 0;
  for (std::size_t m = 0; m + 1 < s.psd.size(); ++m) {  // the Nyquist bin is one-sided
    mean += s.psd[m] / target;
    worst = std::max(worst, std::abs(s.psd[m] / target - 1));
  }
  mean /= static_cast<double>(s.psd.size() - 1);
  BOOST_TEST_MESSAGE("white noise, " << s.segments << " segments: mean G/(2 sigma^2 dt) - 1 = "
                                     << mean - 1 << ", worst bin " << worst);
  BOOST_TEST(s.segments == 511u);
  BOOST_TEST(std::abs(s.f_hz[0] - 1.0 / (256 * dt)) < 1e-12);
  BOOST_TEST(std::abs(mean - 1) < 0.01);
  BOOST_TEST(worst < 0.3);  // 6 standard deviations of a bin averaged over ~511·(a bit less)
}

BOOST_AUTO_TEST_CASE(ar1_process_matches_its_closed_form_spectrum) {
  const double dt = 0.1, phi = 0.6, sigma = 0.8;
  const auto x = ar1(1 << 17, phi, sigma, 5);
  const auto s = welch_psd(x.data(), x.size(), dt, {512, 0.5});
  double worst_mean = 0, sum_log = 0;
  std::size_t count = 0;
  for (std::size_t m = 0; m + 1 < s.psd.size(); ++m) {
    const std::complex<double> d =
        1.0 - phi * std::exp(std::complex<double>(0, -2.0 * std::numbers::pi * s.f_hz[m] * dt));
    const double target = 2.0 * dt * sigma * sigma / std::norm(d);
    sum_log += std::log(s.psd[m] / target);
    worst_mean = std::max(worst_mean, std::abs(s.psd[m] / target - 1));
    ++count;
  }
  const double mean_log = sum_log / static_cast<double>(count);
  BOOST_TEST_MESSAGE("AR(1) phi = 0.6: mean log(G/G_exact) = " << mean_log << ", worst bin "
                                                                << worst_mean);
  BOOST_TEST(std::abs(mean_log) < 0.02);
  BOOST_TEST(worst_mean < 0.3);
  // Parseval: Σ G Δf is the variance σ²/(1 − φ²) of the process.
  double var = 0;
  for (double g : s.psd) var += g / (512 * dt);
  const double exact = sigma * sigma / (1 - phi * phi);
  BOOST_TEST_MESSAGE("AR(1) variance from the spectrum: " << var << " vs " << exact);
  BOOST_TEST(std::abs(var / exact - 1) < 0.02);
}

BOOST_AUTO_TEST_CASE(signal_plus_noise_has_coherence_one_over_sqrt_one_plus_r) {
  const double dt = 0.1;
  for (double r : {0.25, 1.0, 4.0}) {
    const auto a = ar1(1 << 16, 0.5, 1.0, 21);
    auto b = a;
    // noise of r times the variance of a at every frequency: filter the noise like a
    const auto shaped = ar1(b.size(), 0.5, std::sqrt(r), 23);
    for (std::size_t i = 0; i < b.size(); ++i) b[i] += shaped[i];
    const auto c = welch_coherence(a.data(), b.data(), a.size(), dt, 0.0, {256, 0.5});
    double mean = 0;
    for (double g : c.coherence) mean += g;
    mean /= static_cast<double>(c.coherence.size());
    const double exact = 1.0 / std::sqrt(1.0 + r);
    BOOST_TEST_MESSAGE("coherence with noise ratio " << r << ": " << mean << " vs " << exact
                                                     << " (error " << mean - exact << ")");
    BOOST_TEST(std::abs(mean - exact) < 0.02);
  }
}

BOOST_AUTO_TEST_CASE(a_declared_delay_is_removed_and_an_undeclared_one_lowers_the_coherence) {
  const double dt = 0.1;
  const std::size_t n = 1 << 15, lag = 37;
  const auto c = ar1(n + lag, 0.3, 1.0, 31);
  std::vector<double> a(c.begin(), c.begin() + static_cast<long>(n));   // a(t) = c(t)
  std::vector<double> b(c.begin() + static_cast<long>(lag), c.end());  // b(t) = c(t + lag): a is b delayed
  const auto with = welch_coherence(a.data(), b.data(), n, dt, lag * dt, {256, 0.5});
  const auto without = welch_coherence(a.data(), b.data(), n, dt, 0.0, {256, 0.5});
  double min_with = 1, mean_without = 0;
  for (double g : with.coherence) min_with = std::min(min_with, g);
  for (double g : without.coherence) mean_without += g / static_cast<double>(without.coherence.size());
  BOOST_TEST_MESSAGE("delay 3.7 s removed: min coherence " << min_with << "; not removed: mean "
                                                           << mean_without);
  BOOST_TEST(min_with > 0.999);
  BOOST_TEST(mean_without < 0.9);
  // The wrong sign is as bad as none.
  const auto wrong = welch_coherence(a.data(), b.data(), n, dt, -(lag * dt), {256, 0.5});
  BOOST_TEST(wrong.coherence[10] < 0.9);
}

BOOST_AUTO_TEST_CASE(bad_options_are_refused) {
  const auto x = white(100, 1.0, 1);
  BOOST_CHECK_THROW(welch_psd(x.data(), x.size(), 0.1, {4, 0.5}), std::invalid_argument);
  BOOST_CHECK_THROW(welch_psd(x.data(), x.size(), 0.1, {128, 0.5}), std::invalid_argument);
  BOOST_CHECK_THROW(welch_psd(x.data(), x.size(), 0.1, {32, 0.95}), std::invalid_argument);
  BOOST_CHECK_THROW(welch_psd(x.data(), x.size(), 0.0, {32, 0.5}), std::invalid_argument);
  BOOST_CHECK_THROW(welch_coherence(x.data(), x.data(), x.size(), 0.1, 20.0, {32, 0.5}),
                    std::invalid_argument);
}

// One record of the paper's four-node field (Sect. 5.2) at β = 45°: the Welch spectra of û, v̂, ŵ
// at midspan follow the Kaimal targets (Eq. 23) and the coherence of the close midspan pair
// follows Eq. (8) with the projected distance, above the coherence for β = 90°.
BOOST_AUTO_TEST_CASE(generated_field_follows_its_targets) {
  const auto cfg = wind_test::parse(wind_test::four_nodes_yaml(45, 0.1, 1200));
  const WindPoints pts = resolve_points(cfg.points, {});
  WindField field = generate_gp_field(cfg, pts, 7, 1);
  const auto path = std::filesystem::temp_directory_path() / "wvbi_test_welch_wind.h5";
  write_wind_file(path.string(), field, cfg, 7, {"test", "test", {}});
  const WindFile w = read_wind_file(path.string());
  std::filesystem::remove(path);
  const std::size_t len = static_cast<std::size_t>(w.u_tot.cols());
  const WelchOptions o{default_welch_segment(len), 0.5};

  const NodeSpectra s = node_spectra(w, 1, o);
  for (int c = 0; c < kComponents; ++c) {
    const auto k = static_cast<std::size_t>(c);
    double sum_log = 0;
    std::size_t count = 0;
    for (std::size_t m = 0; m < s.measured[k].f_hz.size(); ++m) {
      const double f = s.measured[k].f_hz[m];
      if (f < 0.02 || f > 2.0) continue;  // the lowest bins hold few cycles; Hann leakage at the top
      sum_log += std::log(s.measured[k].psd[m] / s.target[k][m]);
      ++count;
    }
    const double mean_log = sum_log / static_cast<double>(count);
    BOOST_TEST_MESSAGE("component " << "uvw"[c] << " at midspan: mean log(G_Welch / G_Kaimal) over "
                                    << count << " bins, 0.02-2 Hz: " << mean_log);
    BOOST_TEST(std::abs(mean_log) < 0.15);
  }

  const PairCoherence p = pair_coherence(w, 1, 2, o);
  BOOST_TEST(std::abs(p.distance_m - 10.0) < 1e-9);
  // A Welch root coherence of K segments scatters by about (1 − γ²)/sqrt(2K) around γ (the random
  // error of coherence estimates, J. S. Bendat, A. G. Piersol, Random Data, ch. 9): the bias over many bins must be small, and nearly
  // every bin must lie within 3 such deviations.
  const double K = static_cast<double>(p.gp_u.segments);
  double bias = 0, above = 0;
  std::size_t count = 0, inside = 0;
  for (std::size_t m = 0; m < p.gp_u.f_hz.size(); ++m) {
    if (p.gp_u.f_hz[m] > 0.3) break;  // where the target is still well above the estimate's bias
    const double g = p.target_projected[m];
    bias += p.gp_u.coherence[m] - g;
    if (std::abs(p.gp_u.coherence[m] - g) <= 3 * (1 - g * g) / std::sqrt(2 * K)) ++inside;
    above += p.target_projected[m] - p.target_normal[m];
    ++count;
  }
  bias /= static_cast<double>(count);
  const double fraction = static_cast<double>(inside) / static_cast<double>(count);
  BOOST_TEST_MESSAGE("GP u-hat coherence of nodes 2-3 (10 m), " << K << " segments, f <= 0.3 Hz, "
                     << count << " bins: mean (measured - Eq. 8) = " << bias
                     << ", bins within 3 standard errors: " << fraction);
  BOOST_TEST(std::abs(bias) < 0.03);
  BOOST_TEST(fraction >= 0.95);
  BOOST_TEST(above > 0);  // γ̂ > γ for β ≠ 90° (paper Sect. 5.2)
}
