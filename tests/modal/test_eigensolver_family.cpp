// Robustness of the default eigensolver on the spectra that break a single-vector Lanczos
// (issue 11): exact k-fold multiplicities (k = 2…20) against a closed form, a narrow band
// holding hundreds of eigenvalues, and the generated deck family of bench/modal
// (viaduct_generator.hpp: identical spans tied by *EQUATION, twin bridges, random spans,
// free-free, massless rotations) against the Spectra backend to 1e-9 relative in ω².
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <spdlog/spdlog.h>
#include <string>

#include "eigen_test_pencils.hpp"
#include "meshio/inp_reader.hpp"
#include "modal/eigensolver.hpp"
#include "modal/fe_system.hpp"
#include "viaduct_generator.hpp"

using namespace wvbi::modal;
using namespace eigen_test;

namespace {

double orthonormality(const EigenResult& r, const SpMat& M) { return m_orthonormality_error(r.phi, M); }

}  // namespace

BOOST_AUTO_TEST_SUITE(eigensolver_family)

BOOST_AUTO_TEST_CASE(k_fold_repeated_eigenvalues_match_closed_form) {
  // λ_j of the chain (eigen_test_pencils.hpp), each exactly k-fold: the 3 lowest distinct
  // eigenvalues (3k modes) asked both as "N lowest" and as "all below fmax".
  const int n = 60;
  if (std::getenv("WVBI_DEBUG")) spdlog::set_level(spdlog::level::debug);
  const int k_only = std::getenv("WVBI_K") ? std::atoi(std::getenv("WVBI_K")) : 0;
  for (int k = 2; k <= 20; ++k) {
    if (k_only && k != k_only) continue;
    SpMat K, M;
    repeated_chains(n, k, K, M);
    for (bool by_fmax : {false, true}) {
      EigenOptions o;
      if (by_fmax)
        o.fmax_hz = std::sqrt(0.5 * (spring_chain_lambda(n, 1e4, 1.0, 3) + spring_chain_lambda(n, 1e4, 1.0, 4))) /
                    (2 * M_PI);
      else
        o.num_modes = 3 * k;
      const EigenResult r = solve_eigenproblem(K, M, o);
      BOOST_REQUIRE_EQUAL(r.omega2.size(), 3 * k);
      double err = 0;
      for (int j = 1; j <= 3; ++j)
        for (int c = 0; c < k; ++c) {
          const double ref = spring_chain_lambda(n, 1e4, 1.0, j);
          err = std::max(err, std::abs(r.omega2[(j - 1) * k + c] - ref) / ref);
        }
      BOOST_TEST_MESSAGE(k << "-fold, " << (by_fmax ? "fmax" : "lowest") << ": max relative ω² error " << err
                           << ", M-orthonormality " << orthonormality(r, M) << ", block runs " << r.block_runs
                           << " (block size up to " << r.max_block_size << "), new shifts " << r.new_shifts);
      BOOST_TEST(err < 1e-9);
      BOOST_TEST(orthonormality(r, M) < 1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE(narrow_band_of_hundreds_of_modes) {
  // n masses m, each on a ground spring k0, neighbours coupled by kc ≪ k0, free ends:
  // λ_j = (k0 + 4 kc sin²((j−1)π/(2n)))/m, j = 1..n: all n in a band of relative width 4kc/k0.
  const int n = 300;
  const double k0 = 1e6, kc = 2.5e2, m = 1.0;
  std::vector<Eigen::Triplet<double>> tk, tm;
  for (int i = 0; i < n; ++i) {
    tk.emplace_back(i, i, k0);
    tm.emplace_back(i, i, m);
    if (i + 1 < n) {
      tk.emplace_back(i, i, kc);
      tk.emplace_back(i + 1, i + 1, kc);
      tk.emplace_back(i, i + 1, -kc);
      tk.emplace_back(i + 1, i, -kc);
    }
  }
  // A stiff second family far above, so that the band is not the whole spectrum.
  for (int i = 0; i < n; ++i) {
    tk.emplace_back(n + i, n + i, 1e9);
    tm.emplace_back(n + i, n + i, 1.0);
  }
  const SpMat K = from_triplets(2 * n, tk), M = from_triplets(2 * n, tm);
  EigenOptions o;
  o.fmax_hz = std::sqrt(2 * k0 / m) / (2 * M_PI);
  const EigenResult r = solve_eigenproblem(K, M, o);
  BOOST_REQUIRE_EQUAL(r.sturm_count, n);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), n);
  double err = 0;
  for (int j = 1; j <= n; ++j) {
    const double s = std::sin((j - 1) * M_PI / (2.0 * n));
    const double ref = (k0 + 4 * kc * s * s) / m;
    err = std::max(err, std::abs(r.omega2[j - 1] - ref) / ref);
  }
  BOOST_TEST_MESSAGE("narrow band: " << n << " modes in a relative width " << 4 * kc / k0 << ": max relative ω² error "
                                     << err << ", windows " << r.slices << ", block runs " << r.block_runs);
  BOOST_TEST(err < 1e-9);
  BOOST_TEST(orthonormality(r, M) < 1e-9);
}

namespace {

// Both backends on one generated deck: the same count, ω² within 1e-9 relative.
void deck_agrees_with_spectra(const std::string& what, const wvbi::bench::ViaductSpec& spec, int modes) {
  const auto model = wvbi::meshio::parse_inp_string(wvbi::bench::viaduct_inp(spec), what + ".inp");
  const FeSystem sys = assemble(model);
  EigenOptions o;
  o.num_modes = modes;
  o.threads = 2;
  const EigenResult a = solve_eigenproblem(sys.K, sys.M, o);
  o.backend = EigenOptions::Backend::Spectra;
  const EigenResult b = solve_eigenproblem(sys.K, sys.M, o);
  BOOST_REQUIRE_EQUAL(a.omega2.size(), modes);
  BOOST_REQUIRE_EQUAL(b.omega2.size(), modes);
  const double top = a.omega2.cwiseAbs().maxCoeff();
  double max_rel = 0;
  for (int i = 0; i < modes; ++i)
    max_rel = std::max(max_rel, std::abs(a.omega2[i] - b.omega2[i]) / std::max(std::abs(b.omega2[i]), 1e-9 * top));
  BOOST_TEST_MESSAGE(what << ": " << sys.K.rows() << " DOF, " << modes << " modes (f1 = "
                          << std::sqrt(std::max(a.omega2[0], 0.0)) / (2 * M_PI) << " Hz): max relative ω² difference "
                          << "Lanczos vs Spectra " << max_rel << ", residual " << a.max_relative_residual
                          << ", M-orthonormality " << a.orthonormality_error << ", windows " << a.slices
                          << ", block runs " << a.block_runs << ", new shifts " << a.new_shifts);
  BOOST_TEST(max_rel < 1e-9);
  BOOST_TEST(a.orthonormality_error < 1e-8);
  BOOST_TEST(a.max_relative_residual < 1e-6);
}

wvbi::bench::ViaductSpec coarse(int spans) {
  wvbi::bench::ViaductSpec s;
  s.spans = spans;
  s.element_length_m = 6.0;
  s.pier_elements = 4;
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(deck_family_agrees_with_spectra) {
  deck_agrees_with_spectra("10 identical spans", coarse(10), 40);
  deck_agrees_with_spectra("50 identical spans", coarse(50), 60);
  auto twin = coarse(6);
  twin.copies = 2;
  deck_agrees_with_spectra("twin bridges (2-fold)", twin, 40);
  auto random = coarse(12);
  random.random_seed = 11;
  deck_agrees_with_spectra("12 random spans", random, 40);
  auto massless = coarse(8);
  massless.massless_rotations = true;
  deck_agrees_with_spectra("massless girder rotations", massless, 30);
}

BOOST_AUTO_TEST_CASE(free_free_deck_reports_rigid_body_modes) {
  auto spec = coarse(4);
  spec.free_free = true;
  const auto model = wvbi::meshio::parse_inp_string(wvbi::bench::viaduct_inp(spec), "free.inp");
  const FeSystem sys = assemble(model);
  EigenOptions o;
  o.num_modes = 3;
  const EigenResult r = solve_eigenproblem(sys.K, sys.M, o);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), 3);
  const double scale = sys.K.diagonal().maxCoeff() / sys.M.diagonal().maxCoeff();
  BOOST_TEST_MESSAGE("free-free deck, 3 lowest: ω² = " << r.omega2.transpose() << ", rigid-body modes reported "
                                                       << r.rigid_body_modes);
  for (int i = 0; i < 3; ++i) BOOST_TEST(std::abs(r.omega2[i]) < 1e-8 * scale);
  BOOST_TEST(r.rigid_body_modes >= 3);
}

BOOST_AUTO_TEST_SUITE_END()
