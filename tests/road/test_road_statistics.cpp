// Ensemble statistics of the synthesised wheel lines (docs/validation.md, "Road roughness"):
// band-averaged PSD of each line against Eq. (27), coherence of the two lines against the
// closed form of Eq. (16), and the mean square against the PSD's integral.
#include <fftw3.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <complex>
#include <mutex>
#include <vector>

#include "wvbi/road/road_generator.hpp"
#include "wvbi/road/road_spectrum.hpp"
#include "meshio/library_locks.hpp"

using namespace wvbi::road;

namespace {

// Frequencies on the DFT grid of one record (n1 = 5 Δn) and exactly one record length of
// samples, so that each synthesised frequency falls in one DFT bin: 1/Δn = 500 m at 0.05 m.
RoadConfig ensemble_config(LineCorrelation corr) {
  RoadConfig c;
  c.gd_n0_m3 = 64e-6;
  c.n_min_cpm = 0.01;
  c.n_max_cpm = 10.0;
  c.dn_cpm = 0.002;
  c.dx_m = 0.05;
  c.deck_x_start_m = 0;
  c.deck_x_end_m = 499.95;
  c.half_spacing_m = 1.1;
  c.correlation = corr;
  c.slope = false;
  return c;
}

struct Spectra {
  // Per DFT bin j (n = j Δn), summed over the records: one-sided auto and cross PSD estimates.
  std::vector<double> p0, p1, c01;
  std::vector<double> ms_window;  // per record: mean square of line 1 over x in [0, 200) m
  int records = 0;
};

Spectra ensemble(const RoadConfig& c, int records) {
  const std::int64_t N = c.fft_length();
  BOOST_TEST_REQUIRE(c.samples() == N);
  Spectra s;
  s.records = records;
  const std::size_t bins = static_cast<std::size_t>(N / 2 + 1);
  s.p0.assign(bins, 0.0);
  s.p1.assign(bins, 0.0);
  s.c01.assign(bins, 0.0);
  std::vector<double> in(static_cast<std::size_t>(N));
  std::vector<std::complex<double>> y0(bins), y1(bins);
  fftw_plan plan;
  {
    const std::lock_guard lock(wvbi::fftw_planner_mutex());
    plan = fftw_plan_dft_r2c_1d(static_cast<int>(N), in.data(),
                                reinterpret_cast<fftw_complex*>(y0.data()), FFTW_ESTIMATE);
  }
  const double scale = 2.0 / (static_cast<double>(N) * static_cast<double>(N) * c.dn_cpm);
  for (int rec = 0; rec < records; ++rec) {
    RoadConfig cr = c;
    cr.record = rec;
    const RoadProfile p = generate_road(cr, 2026, 2);
    in = p.r[0];
    fftw_execute_dft_r2c(plan, in.data(), reinterpret_cast<fftw_complex*>(y0.data()));
    in = p.r[1];
    fftw_execute_dft_r2c(plan, in.data(), reinterpret_cast<fftw_complex*>(y1.data()));
    for (std::size_t j = 0; j < bins; ++j) {
      s.p0[j] += scale * std::norm(y0[j]);
      s.p1[j] += scale * std::norm(y1[j]);
      s.c01[j] += scale * (y0[j] * std::conj(y1[j])).real();
    }
    double ms = 0;
    const std::size_t w = 4000;  // 200 m
    for (std::size_t k = 0; k < w; ++k) ms += p.r[1][k] * p.r[1][k];
    s.ms_window.push_back(ms / static_cast<double>(w));
  }
  {
    const std::lock_guard lock(wvbi::fftw_planner_mutex());
    fftw_destroy_plan(plan);
  }
  return s;
}

struct Band {
  std::size_t lo, hi;  // DFT bins [lo, hi)
};
std::vector<Band> log_bands(const RoadConfig& c, int count) {
  std::vector<Band> b;
  const double j0 = c.n_min_cpm / c.dn_cpm, j1 = c.n_max_cpm / c.dn_cpm;
  std::size_t prev = static_cast<std::size_t>(std::llround(j0));
  for (int i = 1; i <= count; ++i) {
    const auto next = static_cast<std::size_t>(std::llround(j0 * std::pow(j1 / j0, double(i) / count)));
    if (next > prev + 1) {
      b.push_back({prev, next});
      prev = next;
    }
  }
  return b;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(road_statistics)

BOOST_AUTO_TEST_CASE(psd_and_coherence_of_an_ensemble_match_eq27_and_eq16) {
  const int R = 100;
  const RoadConfig c = ensemble_config(LineCorrelation::isotropic);
  const Spectra s = ensemble(c, R);
  const auto rho = line_coherence(c, 1);
  double worst0 = 0, worst1_sigma = 0, worst1 = 0, worstc_sigma = 0, worstc = 0;
  for (const Band& b : log_bands(c, 20)) {
    double g = 0, p0 = 0, p1 = 0, c01 = 0, target_c = 0, var1 = 0, varc = 0;
    for (std::size_t j = b.lo; j < b.hi; ++j) {
      const double n = static_cast<double>(j) * c.dn_cpm;
      const double gd = displacement_psd(n, c.gd_n0_m3, c.n0_cpm, c.waviness);
      const double r = rho[j - 5];  // bin j is frequency index m = j - 5
      const LineOneWeights w = line_one_weights(c.correlation, r);
      g += gd;
      p0 += s.p0[j] / R;
      p1 += s.p1[j] / R;
      c01 += s.c01[j] / R;
      target_c += r * gd;
      // Per record and bin: P1 = G_d (1 + 2ab cos Δ), C01 = G_d (a + b cos Δ), Δ uniform.
      var1 += 2.0 * gd * gd * w.theta * w.theta * w.phi * w.phi / R;
      varc += 0.5 * gd * gd * w.phi * w.phi / R;
    }
    const double e0 = std::abs(p0 / g - 1.0), e1 = std::abs(p1 / g - 1.0);
    const double coh = c01 / std::sqrt(p0 * p1), tc = target_c / g;
    const double sigma1 = std::sqrt(var1) / g, sigmac = std::sqrt(varc) / g + 1e-12;
    worst0 = std::max(worst0, e0);
    worst1 = std::max(worst1, e1);
    worstc = std::max(worstc, std::abs(coh - tc));
    if (sigma1 > 1e-6) worst1_sigma = std::max(worst1_sigma, e1 / sigma1);
    worstc_sigma = std::max(worstc_sigma, std::abs(coh - tc) / sigmac);
    BOOST_TEST_MESSAGE("band " << b.lo * c.dn_cpm << "-" << b.hi * c.dn_cpm << " cycles/m ("
                               << b.hi - b.lo << " bins): PSD/Eq.(27) line 0 " << p0 / g
                               << ", line 1 " << p1 / g << " (sigma " << sigma1
                               << "); coherence " << coh << " vs x K1(x) " << tc << " (sigma "
                               << sigmac << ")");
    BOOST_TEST(e0 < 1e-10);  // line 0 has deterministic amplitudes: exact in every record
    BOOST_TEST(e1 < 5.0 * sigma1 + 1e-10);
    BOOST_TEST(std::abs(coh - tc) < 5.0 * sigmac + 1e-3 * tc);
  }
  BOOST_TEST_MESSAGE(R << " records: largest |PSD/target - 1|: line 0 " << worst0 << ", line 1 "
                       << worst1 << " (at most " << worst1_sigma << " sigma where sigma > 1e-6); largest |coherence - x K1(x)| "
                       << worstc << " (" << worstc_sigma << " sigma)");

  // Mean square over a 200 m window, ensemble mean vs Σ G_d Δn (the discrete PSD integral).
  double sum_gd = 0;
  for (std::int64_t m = 0; m < c.bins(); ++m)
    sum_gd += displacement_psd(c.n_min_cpm + static_cast<double>(m) * c.dn_cpm, c.gd_n0_m3,
                               c.n0_cpm, c.waviness) *
              c.dn_cpm;
  double mean = 0, var = 0;
  for (double v : s.ms_window) mean += v / R;
  for (double v : s.ms_window) var += (v - mean) * (v - mean) / (R - 1);
  const double sigma_mean = std::sqrt(var / R);
  const double integral = c.gd_n0_m3 * c.n0_cpm * c.n0_cpm * (1.0 / c.n_min_cpm - 1.0 / c.n_max_cpm);
  BOOST_TEST_MESSAGE("line 1 mean square over 200 m, mean of " << R << " records: " << mean
                     << " m^2 vs sum G_d dn " << sum_gd << " (ratio " << mean / sum_gd
                     << ", sigma of the mean " << sigma_mean / sum_gd
                     << "); rms " << std::sqrt(mean) << " vs " << std::sqrt(sum_gd)
                     << " m; the continuous integral of Eq. (27) over [n1, n2] is " << integral
                     << " (sum / integral = " << sum_gd / integral << ")");
  BOOST_TEST(std::abs(mean - sum_gd) < 5.0 * sigma_mean);
}

BOOST_AUTO_TEST_CASE(printed_eq15b_gives_the_square_root_coherence) {
  const int R = 100;
  const RoadConfig c = ensemble_config(LineCorrelation::paper_eq15b);
  const Spectra s = ensemble(c, R);
  const auto rho = line_coherence(c, 1);
  int bands_apart = 0;
  double worst = 0;
  for (const Band& b : log_bands(c, 20)) {
    double g = 0, p0 = 0, p1 = 0, c01 = 0, t_sqrt = 0, t_rho = 0, varc = 0;
    for (std::size_t j = b.lo; j < b.hi; ++j) {
      const double gd = displacement_psd(static_cast<double>(j) * c.dn_cpm, c.gd_n0_m3,
                                         c.n0_cpm, c.waviness);
      const double r = rho[j - 5];
      g += gd;
      p0 += s.p0[j] / R;
      p1 += s.p1[j] / R;
      c01 += s.c01[j] / R;
      t_sqrt += std::sqrt(r) * gd;
      t_rho += r * gd;
      varc += 0.5 * gd * gd * (1.0 - r) / R;
    }
    const double coh = c01 / std::sqrt(p0 * p1), sigmac = std::sqrt(varc) / g + 1e-12;
    worst = std::max(worst, std::abs(coh - t_sqrt / g) / sigmac);
    BOOST_TEST(std::abs(coh - t_sqrt / g) < 5.0 * sigmac + 1e-3 * t_sqrt / g);
    if (std::abs(coh - t_rho / g) > 6.0 * sigmac) ++bands_apart;
  }
  BOOST_TEST_MESSAGE("Eq. (15b) as printed: coherence matches sqrt(x K1(x)) within "
                     << worst << " sigma; " << bands_apart
                     << " bands differ from x K1(x) by more than 6 sigma");
  BOOST_TEST(bands_apart >= 5);
}

BOOST_AUTO_TEST_SUITE_END()
