// The generator against closed forms: Eq. (9) summed directly, the β = 90° identity, thread
// independence, the paper's truncation, semi-definite matrices, mirror symmetry, HDF5 output.
#include <unistd.h>

#include <Eigen/Cholesky>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "wind_test_util.hpp"
#include "wvbi/wind/envelope_ldlt.hpp"
#include "meshio/random_phases.hpp"
#include "wvbi/wind/wind_check.hpp"
#include "wvbi/wind/wind_generator.hpp"
#include "wvbi/wind/wind_h5.hpp"

using namespace wvbi;
using namespace wvbi::wind;
namespace fs = std::filesystem;

namespace {
WindField make(const WindConfig& c, int threads = 1) {
  return generate_gp_field(c, resolve_points(c.points), c.seed, threads);
}
double max_abs_diff(const WindField& a, const WindField& b, int comp) {
  double d = 0;
  for (std::size_t j = 0; j < a.site.x.size(); ++j)
    for (std::int64_t k = 0; k < a.length(); ++k)
      d = std::max(d, std::abs(a.series(comp, j)[k] - b.series(comp, j)[k]));
  return d;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

BOOST_AUTO_TEST_SUITE(wind_generator)

BOOST_AUTO_TEST_CASE(fft_synthesis_equals_eq9_cosine_sum_with_lags) {
  // Two nodes, N = 64: the generated samples must be Eq. (9) evaluated at t - Δt_j (Eq. 11),
  // with the 2x2 Cholesky factor in closed form: [1 0; γ sqrt(1-γ²)].
  const WindConfig c = wind_test::parse(
      "points: [[0, 20], [30, 25]]\nbeta_deg: 45\n"
      "profile: {model: log, z0_m: 0.05, reference_speed_mps: 20, reference_height_m: 20}\n"
      "dt_s: 0.5\nduration_s: 32\nseed: 11\nrecord: 2\ntruncation_tolerance: 0\n");
  const WindField f = make(c);
  const SiteModel& s = f.site;
  const SpectrumModel g(c.spectrum, s);
  const std::int64_t N = 64;
  const double df = 1.0 / 32;
  double err = 0, scale = 0;
  for (int comp = 0; comp < 3; ++comp) {
    const auto s0 = phase_stream(11, 2, static_cast<std::uint64_t>(comp), 0);
    const auto s1 = phase_stream(11, 2, static_cast<std::uint64_t>(comp), 1);
    for (std::int64_t n = 0; n < N; ++n) {
      double u[2] = {0, 0};
      for (std::int64_t m = 1; m <= N / 2; ++m) {
        const double fm = static_cast<double>(m) * df;
        const double gamma = target_coherence(c, s, comp, 0, 1, fm);
        const std::complex<double> x0 = std::polar(1.0, phase(s0, static_cast<std::uint64_t>(m)));
        const std::complex<double> x1 = std::polar(1.0, phase(s1, static_cast<std::uint64_t>(m)));
        const std::complex<double> X[2] = {
            std::sqrt(g(comp, 0, fm) * df) * x0,
            std::sqrt(g(comp, 1, fm) * df) * (gamma * x0 + std::sqrt(1 - gamma * gamma) * x1)};
        for (int j = 0; j < 2; ++j) {
          const double t = static_cast<double>(n) * 0.5 - s.lag_s[static_cast<std::size_t>(j)];
          u[j] += std::numbers::sqrt2 * (X[j] * std::polar(1.0, 2 * M_PI * fm * t)).real();
        }
      }
      for (int j = 0; j < 2; ++j) {
        err = std::max(err, std::abs(f.series(comp, static_cast<std::size_t>(j))[n] - u[j]));
        scale = std::max(scale, std::abs(u[j]));
      }
    }
  }
  BOOST_TEST_MESSAGE("FFT vs direct Eq. (9) with lags (" << s.lag_s[1] << " s): max error " << err
                                                         << " m/s of max " << scale << " m/s");
  BOOST_TEST(s.lag_s[1] > 0.5);
  BOOST_TEST(err < 1e-12 * scale);
}

BOOST_AUTO_TEST_CASE(cross_wind_reduces_exactly_to_the_conventional_field) {
  const WindConfig c = wind_test::parse(wind_test::four_nodes_yaml(90, 0.05, 120));
  WindField f = make(c);
  WindField gp = make(c);
  for (double l : f.site.lag_s) BOOST_TEST(l == 0.0);
  // Conventional field: coherence Eq. (8) with the SP distance (sin 90° = 1 exactly).
  BOOST_TEST(f.site.sin_beta == 1.0);
  to_structural_axes(f);
  bool identical = true;
  for (std::size_t j = 0; j < 4; ++j)
    for (std::int64_t k = 0; k < f.length(); ++k) {
      identical = identical && f.series(0, j)[k] == f.site.U[j] + gp.series(0, j)[k];
      identical = identical && f.series(1, j)[k] == gp.series(1, j)[k];
      identical = identical && f.series(2, j)[k] == gp.series(2, j)[k];
    }
  BOOST_TEST(identical, "u_tot = U + u, v_tot = v, w_tot = w bit for bit");
}

BOOST_AUTO_TEST_CASE(result_does_not_depend_on_thread_count) {
  const WindConfig c = wind_test::parse(wind_test::four_nodes_yaml(45, 0.02, 100));
  const WindField a = make(c, 1), b = make(c, 2), d = make(c, 3);
  for (int comp = 0; comp < 3; ++comp) {
    BOOST_TEST(max_abs_diff(a, b, comp) == 0.0);
    BOOST_TEST(max_abs_diff(a, d, comp) == 0.0);
  }
}

BOOST_AUTO_TEST_CASE(truncated_lags_keep_the_paper_window) {
  const WindConfig exact = wind_test::parse(wind_test::four_nodes_yaml(45, 0.05, 200));
  const WindConfig trunc =
      wind_test::parse(wind_test::four_nodes_yaml(45, 0.05, 200, "lags: truncate\n"));
  const WindField a = make(exact), b = make(trunc);
  const double maxlag = *std::max_element(a.site.lag_s.begin(), a.site.lag_s.end());
  BOOST_TEST(b.first == static_cast<std::int64_t>(std::ceil(maxlag / 0.05 - 1e-9)));
  BOOST_TEST(b.length() == 4000 - b.first);
  BOOST_TEST_MESSAGE("truncate: largest lag " << maxlag << " s, kept " << b.length() * 0.05
                                              << " s of 200 s");
  // The kept samples are those of the full-length field, where no wrap-around reached.
  for (std::size_t j = 0; j < 4; ++j) BOOST_TEST(b.series(0, j)[0] == a.series(0, j)[b.first]);
}

BOOST_AUTO_TEST_CASE(envelope_ldlt_matches_dense_cholesky) {
  const std::size_t n = 30;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  std::vector<std::size_t> lo(n);
  for (std::size_t i = 0; i < n; ++i) {
    lo[i] = i >= 4 ? i - 4 : 0;
    for (std::size_t j = lo[i]; j <= i; ++j)
      A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          A(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) =
              std::exp(-0.7 * static_cast<double>(i - j));
  }
  EnvelopeLdlt f(n);
  f.set_envelope(lo.data());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = lo[i]; j <= i; ++j)
      f.row(i)[j - lo[i]] = A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  const FactorChange ch = f.factorize(1e-12);
  BOOST_TEST(ch.clipped == 0);
  // Columns of L D^{1/2} from unit vectors; compare L D Lᵀ with A.
  Eigen::MatrixXd H(n, n);
  std::vector<std::complex<double>> e(n), y(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::fill(e.begin(), e.end(), 0.0);
    e[k] = 1.0;
    f.apply(e.data(), y.data());
    for (std::size_t i = 0; i < n; ++i)
      H(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = y[i].real();
  }
  const double err = (H * H.transpose() - A).norm() / A.norm();
  BOOST_TEST_MESSAGE("envelope LDL^T reconstruction error " << err);
  BOOST_TEST(err < 1e-14);
}

BOOST_AUTO_TEST_CASE(clipped_pivot_change_is_reported_exactly) {
  // Exponential coherence of 5 points, two of them 1e-11 apart (in units of the decay length):
  // the second pivot ~2e-11 is below the tolerance 1e-10 and is set to zero. The reported
  // ||A - L D L^T||_F must equal the change measured by reconstructing the factor.
  const std::vector<double> x = {0.0, 1.0, 1.0 + 1e-11, 1.7, 3.0};
  const std::size_t n = x.size();
  Eigen::MatrixXd A(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          std::exp(-std::abs(x[i] - x[j]));
  std::vector<std::size_t> lo(n, 0);
  EnvelopeLdlt f(n);
  f.set_envelope(lo.data());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j <= i; ++j)
      f.row(i)[j] = A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
  const FactorChange ch = f.factorize(1e-10);
  Eigen::MatrixXd H(n, n);
  std::vector<std::complex<double>> e(n), y(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::fill(e.begin(), e.end(), 0.0);
    e[k] = 1.0;
    f.apply(e.data(), y.data());
    for (std::size_t i = 0; i < n; ++i)
      H(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = y[i].real();
  }
  const double actual = (H * H.transpose() - A).norm();
  const double reported = std::sqrt(ch.changed_fro2);
  BOOST_TEST_MESSAGE("clipped " << ch.clipped << " pivot(s): reported change " << reported
                                << ", measured " << actual << " (relative "
                                << reported / std::sqrt(ch.matrix_fro2) << ")");
  BOOST_TEST(ch.clipped == 1);
  BOOST_TEST(std::abs(reported - actual) < 1e-12);
  BOOST_TEST(reported < 1e-9);
}

BOOST_AUTO_TEST_CASE(coincident_nodes_are_handled_and_the_change_reported) {
  // Nodes 2 and 3 at the same point: the coherence matrix is singular at every frequency.
  const WindConfig c = wind_test::parse(
      "points: [[0, 30], [100, 40], [100, 40], [200, 30]]\nbeta_deg: 60\n"
      "profile: {model: log, z0_m: 0.05, reference_speed_mps: 20, reference_height_m: lowest}\n"
      "dt_s: 0.05\nduration_s: 60\nseed: 3\n");
  const WindField f = make(c);
  for (int comp = 0; comp < 3; ++comp) {
    const auto& r = f.report.component[static_cast<std::size_t>(comp)];
    BOOST_TEST_MESSAGE("component " << comp << ": " << r.clipped_pivots
                                    << " pivots clipped, change " << r.max_change_rel
                                    << " (relative Frobenius)");
    BOOST_TEST(r.clipped_pivots == 600);  // one per frequency
    BOOST_TEST(r.max_change_rel < 1e-7);
    double d = 0;
    for (std::int64_t k = 0; k < f.length(); ++k) {
      BOOST_TEST_REQUIRE(std::isfinite(f.series(comp, 1)[k]));
      d = std::max(d, std::abs(f.series(comp, 1)[k] - f.series(comp, 2)[k]));
    }
    BOOST_TEST(d < 1e-6, "coincident nodes get the same history (difference " << d << " m/s)");
  }
}

BOOST_AUTO_TEST_CASE(beta_beyond_180_is_the_mirror_image) {
  const WindConfig a = wind_test::parse(wind_test::four_nodes_yaml(60, 0.05, 60));
  const WindConfig b = wind_test::parse(wind_test::four_nodes_yaml(300, 0.05, 60));
  WindField fa = make(a), fb = make(b);
  to_structural_axes(fa);
  to_structural_axes(fb);
  double du = 0, dv = 0, dw = 0;
  for (std::size_t j = 0; j < 4; ++j)
    for (std::int64_t k = 0; k < fa.length(); ++k) {
      du = std::max(du, std::abs(fa.series(0, j)[k] + fb.series(0, j)[k]));
      dv = std::max(dv, std::abs(fa.series(1, j)[k] - fb.series(1, j)[k]));
      dw = std::max(dw, std::abs(fa.series(2, j)[k] - fb.series(2, j)[k]));
    }
  BOOST_TEST_MESSAGE("beta 300 vs mirrored 60: |u+u'| " << du << ", |v-v'| " << dv << ", |w-w'| "
                                                        << dw);
  BOOST_TEST(du < 1e-12);
  BOOST_TEST(dv < 1e-12);
  BOOST_TEST(dw == 0.0);
}

BOOST_AUTO_TEST_CASE(hdf5_output_is_reproducible_and_obeys_the_cosine_rule) {
  const WindConfig c =
      wind_test::parse(wind_test::four_nodes_yaml(45, 0.05, 120, "write_gp: true\n"));
  const fs::path p1 =
      fs::temp_directory_path() / ("wvbi_wind_a_" + std::to_string(::getpid()) + ".h5");
  const fs::path p2 =
      fs::temp_directory_path() / ("wvbi_wind_b_" + std::to_string(::getpid()) + ".h5");
  for (const auto& p : {p1, p2}) {
    WindField f = make(c, p == p1 ? 1 : 2);
    write_wind_file(p.string(), f, c, c.seed, {"0.1.0", "test", {}});
  }
  BOOST_TEST((slurp(p1) == slurp(p2)), "identical inputs give identical bytes");
  const WindFile w = read_wind_file(p1.string());
  BOOST_TEST(w.u_tot.rows() == 4);
  BOOST_TEST(w.u_tot.cols() == 2400);
  BOOST_TEST(w.config.beta_deg == 45.0);
  const WindCheckReport r = check_wind(w, {{1, 2}}, 5);
  for (const auto& s : r.stats) {
    // The synthesis has no DC term: the record mean is the mean speed exactly (Eq. 25).
    BOOST_TEST_MESSAGE("node " << s.node + 1 << ": mean u_tot " << s.mean_u_tot << " vs "
                               << s.target_u_tot << ", mean v_tot " << s.mean_v_tot << " vs "
                               << s.target_v_tot);
    BOOST_TEST(s.mean_u_tot == s.target_u_tot, boost::test_tools::tolerance(1e-10));
    BOOST_TEST(s.mean_v_tot == s.target_v_tot, boost::test_tools::tolerance(1e-10));
  }
  // The stored GP components agree with those recovered by inverting Eq. (12).
  const h5::RowMatrix& v_hat = w.gp_hat[1];
  BOOST_TEST_REQUIRE(v_hat.rows() == w.u_tot.rows());
  const auto rec = gp_components(w);
  BOOST_TEST((rec[1] - v_hat).cwiseAbs().maxCoeff() < 1e-12);
  fs::remove(p1);
  fs::remove(p2);
}

BOOST_AUTO_TEST_SUITE_END()
