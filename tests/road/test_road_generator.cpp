// The inverse-FFT synthesis against the cosine sums of Eq. (15), the (seed, record) streams,
// and the evaluation of the profiles between samples.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "road_test_util.hpp"
#include "wvbi/road/road_generator.hpp"
#include "wvbi/road/road_profile.hpp"
#include "meshio/random_phases.hpp"

using namespace wvbi::road;
using wvbi::road::test::direct_sum;
using wvbi::road::test::small_config;

namespace {
double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}
}  // namespace

BOOST_AUTO_TEST_SUITE(road_generator)

BOOST_AUTO_TEST_CASE(fft_reproduces_the_cosine_sums_of_eq15_to_round_off) {
  for (LineCorrelation corr : {LineCorrelation::isotropic, LineCorrelation::paper_eq15b}) {
    RoadConfig c = small_config();
    c.correlation = corr;
    const RoadProfile p = generate_road(c, 7, 2);
    const RoadPhases ph = road_phases(7, c.record, c.n_min_cpm, c.dn_cpm, c.bins());
    const auto rho = line_coherence(c, 1);
    BOOST_TEST_REQUIRE(p.samples() == 1401);
    BOOST_TEST(p.x0_m == -5.0);
    double err[2] = {0, 0}, serr[2] = {0, 0};
    for (std::int64_t k = 0; k < p.samples(); k += 3) {
      const double x = p.x0_m + static_cast<double>(k) * p.dx_m;
      const auto d = direct_sum(c, ph, rho, x);
      for (int j = 0; j < 2; ++j) {
        err[j] = std::max(err[j], std::abs(p.r[j][static_cast<std::size_t>(k)] - d.r[j]));
        serr[j] = std::max(serr[j], std::abs(p.slope[j][static_cast<std::size_t>(k)] - d.slope[j]));
      }
    }
    for (int j = 0; j < 2; ++j) {
      const double scale = rms(p.r[j]), sscale = rms(p.slope[j]);
      BOOST_TEST_MESSAGE(correlation_name(corr)
                         << ": line " << j << ": max |FFT - Eq. (15) sum| = " << err[j]
                         << " m (rms " << scale << " m, relative " << err[j] / scale
                         << "); slope " << serr[j] / sscale << " relative");
      BOOST_TEST(err[j] < 1e-12 * scale * static_cast<double>(c.bins()));
      BOOST_TEST(err[j] / scale < 1e-10);
      BOOST_TEST(serr[j] / sscale < 1e-10);
    }
  }
}

BOOST_AUTO_TEST_CASE(same_seed_same_profile_whatever_else_changes) {
  const RoadConfig base = small_config();
  const RoadProfile a = generate_road(base, 11, 1);
  // Longer approaches and deck, another spacing, more threads, another correlation model for
  // line 1 (line 0 is unchanged), a wider band: the common x and frequencies agree.
  RoadConfig longer = base;
  longer.approach_before_m = 12.5;
  longer.deck_x_end_m = 75;
  const RoadProfile b = generate_road(longer, 11, 2);
  const std::int64_t shift = 150;  // (12.5 - 5) / 0.05
  double worst = 0;
  for (std::int64_t k = 0; k < a.samples(); ++k)
    for (int j = 0; j < 2; ++j)
      worst = std::max(worst, std::abs(a.r[j][static_cast<std::size_t>(k)] -
                                       b.r[j][static_cast<std::size_t>(k + shift)]));
  BOOST_TEST_MESSAGE("longer approach and deck: max difference at the same x " << worst << " m");
  BOOST_TEST(worst < 1e-12 * rms(a.r[0]));

  RoadConfig fine = base;
  fine.dx_m = 0.025;
  const RoadProfile f = generate_road(fine, 11, 1);
  worst = 0;
  for (std::int64_t k = 0; k < a.samples(); ++k)
    for (int j = 0; j < 2; ++j)
      worst = std::max(worst, std::abs(a.r[j][static_cast<std::size_t>(k)] -
                                       f.r[j][static_cast<std::size_t>(2 * k)]));
  BOOST_TEST_MESSAGE("half the spacing: max difference at the common x " << worst << " m");
  BOOST_TEST(worst < 1e-12 * rms(a.r[0]));

  const RoadProfile t = generate_road(base, 11, 4);
  BOOST_TEST(t.r[0] == a.r[0]);  // bitwise, whatever the thread count
  BOOST_TEST(t.r[1] == a.r[1]);
  // The FFT buffers are reused from call to call (dirty): after a slope-on call of the same
  // length has used four of them, the profile is still the same bits.
  RoadConfig with_slope = base;
  with_slope.slope = true;
  const RoadProfile ws = generate_road(with_slope, 12, 2);
  BOOST_TEST(ws.r[0] != a.r[0]);
  const RoadProfile again = generate_road(base, 11, 2);
  BOOST_TEST(again.r[0] == a.r[0]);
  BOOST_TEST(again.r[1] == a.r[1]);

  // Same phases at the same frequency whatever the band (indexed by round(n/dn)).
  const RoadPhases p1 = road_phases(11, 0, 0.063, 0.01, 10);
  const RoadPhases p2 = road_phases(11, 0, 0.033, 0.01, 13);
  for (int m = 0; m < 10; ++m) BOOST_TEST(p1.theta[static_cast<std::size_t>(m)] == p2.theta[static_cast<std::size_t>(m + 3)]);

  RoadConfig other = base;
  other.record = 1;
  const RoadProfile o = generate_road(other, 11, 1);
  const RoadProfile s = generate_road(base, 12, 1);
  BOOST_TEST(std::abs(o.r[0][700] - a.r[0][700]) > 1e-9);
  BOOST_TEST(std::abs(s.r[0][700] - a.r[0][700]) > 1e-9);
}

BOOST_AUTO_TEST_CASE(road_and_wind_streams_never_share_random_numbers) {
  // Wind streams: phase_stream(seed, record, component 0..2, node j); road: the ROAD tag.
  std::size_t compared = 0;
  for (std::uint64_t seed : {0ull, 1ull, 42ull, 2024ull, 0xFFFFFFFFull})
    for (std::uint64_t rec : {0ull, 1ull, 9ull}) {
      std::set<std::uint64_t> wind_keys;
      for (std::uint64_t comp = 0; comp < 3; ++comp)
        for (std::uint64_t node = 0; node < 2000; ++node)
          wind_keys.insert(wvbi::phase_stream(seed, rec, comp, node));
      for (std::uint64_t set = 0; set < 2; ++set) {
        const auto road = wvbi::phase_stream(seed, rec, kRoadStreamTag, set);
        BOOST_TEST(wind_keys.count(road) == 0u);
        ++compared;
      }
    }
  // No uniform variate of the road phases is one of the wind's (same seed and record).
  std::vector<double> wind_u;
  for (std::uint64_t comp = 0; comp < 3; ++comp)
    for (std::uint64_t node = 0; node < 20; ++node) {
      const auto s = wvbi::phase_stream(42, 0, comp, node);
      for (std::uint64_t m = 0; m < 30000; ++m) wind_u.push_back(wvbi::phase_fraction(s, m));
    }
  std::sort(wind_u.begin(), wind_u.end());
  const RoadPhases ph = road_phases(42, 0, 6.3e-4, 1e-4, 200000);
  std::size_t shared = 0;
  for (std::size_t m = 0; m < ph.theta.size(); ++m)
    shared += std::binary_search(wind_u.begin(), wind_u.end(), ph.theta[m]) +
              std::binary_search(wind_u.begin(), wind_u.end(), ph.phi[m]);
  BOOST_TEST_MESSAGE(compared << " road stream keys differ from 6000 wind keys each; "
                              << shared << " of 400000 road variates found among "
                              << wind_u.size() << " wind variates");
  BOOST_TEST(shared == 0u);
}

BOOST_AUTO_TEST_CASE(evaluation_between_samples_matches_the_series) {
  const RoadConfig c = small_config();
  RoadConfig no_slope = c;
  no_slope.slope = false;
  const RoadProfile p = generate_road(c, 5, 1);
  const RoadProfile q = generate_road(no_slope, 5, 1);
  BOOST_TEST(p.r[0] == q.r[0]);
  BOOST_TEST(!q.has_slope());
  const RoadPhases ph = road_phases(5, 0, c.n_min_cpm, c.dn_cpm, c.bins());
  const auto rho = line_coherence(c, 1);
  double e_spec = 0, s_spec = 0, e_fd = 0, s_fd = 0, r_scale = rms(p.r[1]), s_scale = rms(p.slope[1]);
  for (double x = -4.987; x < 64.9; x += 0.1013) {
    const auto d = direct_sum(c, ph, rho, x);
    double e = 0, s = 0;
    p.evaluate(1, x, e, s);
    e_spec = std::max(e_spec, std::abs(e - d.r[1]));
    s_spec = std::max(s_spec, std::abs(s - d.slope[1]));
    q.evaluate(1, x, e, s);
    e_fd = std::max(e_fd, std::abs(e - d.r[1]));
    s_fd = std::max(s_fd, std::abs(s - d.slope[1]));
  }
  BOOST_TEST_MESSAGE("between samples (dx = 0.05 m, n_max = 5 cycles/m): elevation error "
                     << e_spec / r_scale << " (spectral slopes) / " << e_fd / r_scale
                     << " (centred differences) of the rms; slope error " << s_spec / s_scale
                     << " / " << s_fd / s_scale << " of the slope rms");
  BOOST_TEST(e_spec / r_scale < 2e-3);
  BOOST_TEST(s_spec / s_scale < 0.1);
  BOOST_TEST(e_spec < e_fd);
  BOOST_TEST(s_spec < s_fd);
  // At the samples the interpolant is the sample; the slope is the stored one.
  BOOST_TEST(p.elevation(0, p.x0_m + 100 * p.dx_m) == p.r[0][100]);
  BOOST_TEST(std::abs(p.slope_at(0, p.x0_m + 100 * p.dx_m) - p.slope[0][100]) < 1e-12 * s_scale);
  BOOST_TEST(std::isfinite(p.elevation(0, p.x_last_m())));
  BOOST_CHECK_THROW(p.elevation(0, p.x0_m - 0.01), std::out_of_range);
  BOOST_CHECK_THROW(p.elevation(0, p.x_last_m() + 0.01), std::out_of_range);
  BOOST_TEST(p.line_at(-1.1) == 0);
  BOOST_TEST(p.line_at(1.1) == 1);
  BOOST_CHECK_THROW(p.line_at(0.5), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
