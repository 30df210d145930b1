// A window holding one tight cluster is resolved whole by shift-invert subspace iteration
// (modal/src/eigensolver_cluster.cpp): an exactly 100-fold eigenvalue against its closed form,
// with the same bits for one and two threads, and a band of 40 nearly equal eigenvalues (chains
// coupled by weak springs) against a dense solve, and thirty free parts (a 30-fold zero).
#include <spdlog/spdlog.h>

#include <Eigen/Dense>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "eigen_test_pencils.hpp"
#include "eigensolver_window.hpp"  // private: solve_window() with a deliberately wrong plan
#include "modal/eigensolver.hpp"

using namespace wvbi::modal;
using namespace eigen_test;

namespace {

double orthonormality(const EigenResult& r, const SpMat& M) {
  return m_orthonormality_error(r.phi, M);
}

// `copies` chains of n masses (eigen_test::spring_chain, k = 1e4, m = 1) whose free ends are joined
// in a line by springs `coupling`: the lowest eigenvalue of one chain becomes a band of `copies`
// nearly equal ones.
void coupled_chains(int n, int copies, double coupling, SpMat& K, SpMat& M) {
  repeated_chains(n, copies, K, M);
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c + 1 < copies; ++c) {
    const int a = c * n + n - 1, b = (c + 1) * n + n - 1;
    t.emplace_back(a, a, coupling);
    t.emplace_back(b, b, coupling);
    t.emplace_back(a, b, -coupling);
    t.emplace_back(b, a, -coupling);
  }
  SpMat C = from_triplets(n * copies, t);
  K = (K + C).pruned();
  K.makeCompressed();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(eigensolver_cluster)

struct DebugLog {  // WVBI_DEBUG=1: the solver's debug lines (windows, iterations, residuals)
  DebugLog() {
    if (std::getenv("WVBI_DEBUG")) spdlog::set_level(spdlog::level::debug);
  }
};
BOOST_GLOBAL_FIXTURE(DebugLog);

BOOST_AUTO_TEST_CASE(a_100_fold_eigenvalue_is_one_invariant_subspace) {
  const int n = 30, copies = 100;
  SpMat K, M;
  repeated_chains(n, copies, K, M);
  const double ref = spring_chain_lambda(n, 1e4, 1.0, 1);
  EigenOptions o;
  o.num_modes = copies;
  o.threads = 2;
  const EigenResult r = solve_eigenproblem(K, M, o);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), copies);
  double err = 0;
  for (int i = 0; i < copies; ++i) err = std::max(err, std::abs(r.omega2[i] - ref) / ref);
  BOOST_TEST_MESSAGE("100-fold eigenvalue: max relative ω² error "
                     << err << ", M-orthonormality " << orthonormality(r, M) << ", residual "
                     << r.max_relative_residual << ", cluster windows " << r.cluster_windows << " ("
                     << r.cluster_iterations << " Rayleigh–Ritz steps)"
                     << ", block runs " << r.block_runs);
  BOOST_TEST(err < 1e-9);
  BOOST_TEST(orthonormality(r, M) < 1e-9);
  BOOST_TEST(r.max_relative_residual < 1e-8);
  BOOST_TEST(r.cluster_windows == 1);  // the path under test, not the block Lanczos fallback
  BOOST_TEST(r.block_runs == 0);

  // Fixed column chunks and row blocks: one thread gives the same bits.
  o.threads = 1;
  const EigenResult one = solve_eigenproblem(K, M, o);
  BOOST_TEST((one.omega2.array() == r.omega2.array()).all());
  BOOST_TEST((one.phi.array() == r.phi.array()).all());
}

BOOST_AUTO_TEST_CASE(a_band_of_nearly_equal_eigenvalues_matches_a_dense_solve) {
  // Band width ~1e-5 relative, the next band 9x higher: tight against its gap, not degenerate,
  // so σ beside it sees its members at distances differing by up to 2x.
  const int n = 20, copies = 40;
  SpMat K, M;
  coupled_chains(n, copies, 1e-2, K, M);
  const Eigen::VectorXd dense = dense_eigenvalues(K, M);
  const double width = (dense[copies - 1] - dense[0]) / dense[0];
  EigenOptions o;
  o.fmax_hz = std::sqrt(0.5 * (dense[copies - 1] + dense[copies])) / (2 * M_PI);
  o.modes_per_slice = 64;  // one window for the band: no slicing into it
  o.threads = 2;
  const EigenResult r = solve_eigenproblem(K, M, o);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), copies);
  double err = 0;
  for (int i = 0; i < copies; ++i) err = std::max(err, std::abs(r.omega2[i] - dense[i]) / dense[i]);
  BOOST_TEST_MESSAGE(
      "band of " << copies << " in relative width " << width
                 << " (gap to the next: " << (dense[copies] - dense[copies - 1]) / dense[copies - 1]
                 << "): max relative ω² error against dense " << err << ", M-orthonormality "
                 << orthonormality(r, M) << ", cluster windows " << r.cluster_windows << " ("
                 << r.cluster_iterations << " Rayleigh–Ritz steps), block runs " << r.block_runs);
  BOOST_TEST(width > 1e-7);  // a band, not a multiple eigenvalue
  BOOST_TEST(err < 1e-9);
  BOOST_TEST(orthonormality(r, M) < 1e-9);
  BOOST_TEST(r.cluster_windows == 1);
}

BOOST_AUTO_TEST_CASE(thirty_free_parts_give_a_30_fold_zero_eigenvalue) {
  // Thirty chains with no spring to ground: thirty rigid-body modes (ω² = 0 to rounding) in
  // the lowest window, and above them thirty copies of each elastic mode.
  const int n = 25, copies = 30;
  SpMat K1, M1;
  spring_chain(n, 1e4, 1.0, K1, M1, false);
  const SpMat K = block_diagonal(std::vector<SpMat>(copies, K1));
  const SpMat M = block_diagonal(std::vector<SpMat>(copies, M1));
  const Eigen::VectorXd dense = dense_eigenvalues(K, M);
  EigenOptions o;
  o.num_modes = 2 * copies;  // the rigid-body cluster and the first elastic one
  o.threads = 2;
  const EigenResult r = solve_eigenproblem(K, M, o);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), 2 * copies);
  const double scale = dense[dense.size() - 1];
  double zero = 0, err = 0;
  for (int i = 0; i < copies; ++i) zero = std::max(zero, std::abs(r.omega2[i]) / scale);
  for (int i = copies; i < 2 * copies; ++i)
    err = std::max(err, std::abs(r.omega2[i] - dense[i]) / dense[i]);
  BOOST_TEST_MESSAGE("30 free parts: max |ω²| of the rigid-body modes "
                     << zero << " of the largest eigenvalue, max "
                     << "relative ω² error of the next 30 " << err << ", M-orthonormality "
                     << orthonormality(r, M) << ", rigid-body modes " << r.rigid_body_modes
                     << ", cluster windows " << r.cluster_windows << ", block runs "
                     << r.block_runs);
  BOOST_TEST(zero < 1e-12);
  BOOST_TEST(err < 1e-9);
  BOOST_TEST(orthonormality(r, M) < 1e-9);
  BOOST_TEST(r.rigid_body_modes == copies);
  BOOST_TEST(r.cluster_windows == 2);  // the rigid-body cluster too, judged by its own bar
}

BOOST_AUTO_TEST_CASE(the_result_is_built_in_the_cluster_window_storage) {
  // One softer chain below 100 identical ones: its lowest mode (half the cluster's ω²) comes
  // from another window and goes first, so the cluster's columns move right inside their own
  // storage, which becomes the result (gather's in-place path). A misplaced column would pair
  // an eigenvalue with another's vector: the residuals and M-orthonormality would show it.
  const int n = 30, copies = 100;
  SpMat Kc, Mc, Ks, Ms;
  repeated_chains(n, copies, Kc, Mc);
  spring_chain(n, 0.5e4, 1.0, Ks, Ms);
  const SpMat K = block_diagonal({Ks, Kc}), M = block_diagonal({Ms, Mc});
  EigenOptions o;
  o.num_modes = 60;  // the soft mode and 59 of the cluster (which is computed whole)
  o.threads = 2;
  const EigenResult r = solve_eigenproblem(K, M, o);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), 60);
  const double soft = spring_chain_lambda(n, 0.5e4, 1.0, 1),
               ref = spring_chain_lambda(n, 1e4, 1.0, 1);
  double err = std::abs(r.omega2[0] - soft) / soft;
  for (int i = 1; i < 60; ++i) err = std::max(err, std::abs(r.omega2[i] - ref) / ref);
  BOOST_TEST_MESSAGE("soft mode + 59 of a 100-fold cluster: max relative ω² error "
                     << err << ", residual " << r.max_relative_residual << ", M-orthonormality "
                     << orthonormality(r, M) << ", cluster windows " << r.cluster_windows);
  BOOST_TEST(err < 1e-9);
  BOOST_TEST(r.max_relative_residual < 1e-8);
  BOOST_TEST(orthonormality(r, M) < 1e-9);
  BOOST_TEST(r.cluster_windows == 1);
}

BOOST_AUTO_TEST_CASE(identical_cantilevers_with_consistent_mass_match_a_dense_solve) {
  // 40 identical clamped 3-D beams with consistent (non-diagonal) mass: every eigenvalue
  // 40-fold, and the Gram matrices and residuals go through a sparse M, not a scaling.
  const int elements = 12, copies = 40;
  SpMat K1, M1;
  euler_beam_3d(elements, BeamProps{}, K1, M1, true);
  const SpMat K = block_diagonal(std::vector<SpMat>(copies, K1));
  const SpMat M = block_diagonal(std::vector<SpMat>(copies, M1));
  const Eigen::VectorXd one = dense_eigenvalues(K1, M1);
  EigenOptions o;
  o.num_modes = 4 * copies;  // the four lowest eigenvalues of one beam, each 40-fold
  o.threads = 2;
  const EigenResult r = solve_eigenproblem(K, M, o);
  BOOST_REQUIRE_GE(r.omega2.size(), 4 * copies);
  double err = 0;
  for (int i = 0; i < 4 * copies; ++i)
    err = std::max(err, std::abs(r.omega2[i] - one[i / copies]) / one[i / copies]);
  BOOST_TEST_MESSAGE("40 identical cantilevers, consistent mass: max relative ω² error "
                     << err << ", residual " << r.max_relative_residual << ", M-orthonormality "
                     << orthonormality(r, M) << ", cluster windows " << r.cluster_windows
                     << ", block runs " << r.block_runs);
  BOOST_TEST(err < 1e-9);
  BOOST_TEST(orthonormality(r, M) < 1e-9);
  BOOST_TEST(r.cluster_windows >= 1);
}

BOOST_AUTO_TEST_CASE(a_wrong_plan_costs_time_never_modes) {
  // The 100-fold window handed to solve_window() with a plan that claims it tight but puts σ
  // nearer the next 100-fold eigenvalue than this one: the subspace iteration converges to the
  // wrong cluster (outside the window, never accepted) and stalls, and the block Lanczos runs
  // behind it must still deliver all 100.
  const int n = 30, copies = 100;
  SpMat K, M;
  repeated_chains(n, copies, K, M);
  const double ref = spring_chain_lambda(n, 1e4, 1.0, 1),
               next = spring_chain_lambda(n, 1e4, 1.0, 2);
  const wvbi::modal::detail::ShiftedPencil pencil(K, M);
  wvbi::modal::detail::Window w;
  w.lo = 0.5 * ref;
  w.hi = 0.5 * (ref + next);
  w.expected = copies;
  w.sigma = 0.5 * (w.lo + w.hi);
  w.cluster.planned = w.cluster.tight = true;
  w.cluster.hull_lo = w.cluster.hull_hi = ref;
  w.cluster.sigma = 0.51 * (ref + next);
  w.cluster.width = 1e-3 * ref;
  w.cluster.rate_bound = 0.01;  // the lie
  wvbi::modal::detail::LanczosWorkspace workspace;
  const auto r = wvbi::modal::detail::solve_window(
      pencil, w, 1e-10, 7, wvbi::modal::detail::basis_cap(n * copies, 1), workspace, 2);
  BOOST_REQUIRE_EQUAL(r.pairs.lambda.size(), copies);
  double err = 0;
  for (int i = 0; i < copies; ++i) err = std::max(err, std::abs(r.pairs.lambda[i] - ref) / ref);
  BOOST_TEST_MESSAGE("wrong plan: " << r.cluster_iterations << " subspace steps, then "
                                    << r.block_runs << " block runs; max relative ω² error " << err
                                    << ", M-orthonormality "
                                    << m_orthonormality_error(r.pairs.phi, pencil.M()));
  BOOST_TEST(!r.cluster_solved);
  BOOST_TEST(r.block_runs > 0);
  BOOST_TEST(err < 1e-9);
  BOOST_TEST(m_orthonormality_error(r.pairs.phi, pencil.M()) < 1e-9);
}

BOOST_AUTO_TEST_SUITE_END()
