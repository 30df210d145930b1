// A window holding one tight cluster is resolved whole by shift-invert subspace iteration
// (modal/src/eigensolver_cluster.cpp): an exactly 100-fold eigenvalue against its closed form,
// with the same bits for one and two threads, and a band of 40 nearly equal eigenvalues (chains
// coupled by weak springs) against a dense solve.
#include <Eigen/Dense>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <vector>

#include "eigen_test_pencils.hpp"
#include "modal/eigensolver.hpp"

using namespace wvbi::modal;
using namespace eigen_test;

namespace {

double orthonormality(const EigenResult& r, const SpMat& M) {
  const Eigen::MatrixXd G = r.phi.transpose() * (M * r.phi);
  return (G - Eigen::MatrixXd::Identity(G.rows(), G.cols())).cwiseAbs().maxCoeff();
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

BOOST_AUTO_TEST_SUITE_END()
