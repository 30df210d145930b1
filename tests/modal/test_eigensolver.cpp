// Verification of the sparse shift-invert eigensolver and its Sturm-count completeness proof.
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <cmath>

#include "eigen_test_pencils.hpp"
#include "modal/eigensolver.hpp"

using namespace wvbi::modal;
using namespace eigen_test;

namespace {
double max_rel_error(const Eigen::VectorXd& got, const Eigen::VectorXd& ref) {
  double e = 0;
  for (Eigen::Index i = 0; i < got.size(); ++i)
    e = std::max(e, std::abs(got[i] - ref[i]) / std::max(std::abs(ref[i]), 1e-300));
  return e;
}
double mass_orthonormality(const EigenResult& r, const SpMat& M) {
  const Eigen::MatrixXd G = r.phi.transpose() * (M * r.phi);
  return (G - Eigen::MatrixXd::Identity(G.rows(), G.cols())).cwiseAbs().maxCoeff();
}
}  // namespace

BOOST_AUTO_TEST_SUITE(eigensolver)

BOOST_AUTO_TEST_CASE(spring_chain_lowest_modes_match_closed_form) {
  const int n = 400;
  SpMat K, M;
  spring_chain(n, 1e4, 2.0, K, M);
  EigenOptions o;
  o.num_modes = 60;
  const EigenResult r = solve_eigenproblem(K, M, o);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), 60);
  Eigen::VectorXd ref(60);
  for (int j = 1; j <= 60; ++j) ref[j - 1] = spring_chain_lambda(n, 1e4, 2.0, j);
  const double err = max_rel_error(r.omega2, ref);
  BOOST_TEST_MESSAGE("spring chain n=400, 60 lowest: max relative eigenvalue error " << err
                     << ", slices " << r.slices << ", M-orthonormality " << mass_orthonormality(r, M));
  BOOST_TEST(err < 1e-9);
  BOOST_TEST(mass_orthonormality(r, M) < 1e-10);
}

BOOST_AUTO_TEST_CASE(random_spd_pencils_match_dense_eigen) {
  for (unsigned seed : {1u, 2u, 3u}) {
    SpMat K, M;
    random_pencil(300, seed, K, M);
    const Eigen::VectorXd ref = dense_eigenvalues(K, M);
    EigenOptions o;
    o.num_modes = 40;
    const EigenResult r = solve_eigenproblem(K, M, o);
    BOOST_REQUIRE_EQUAL(r.omega2.size(), 40);
    const double err = max_rel_error(r.omega2, ref.head(40));
    BOOST_TEST_MESSAGE("random SPD pencil n=300 seed " << seed << ": max rel error " << err
                       << ", residual " << r.max_relative_residual);
    BOOST_TEST(err < 1e-9);
    BOOST_TEST(r.orthonormality_error < 1e-10);
    BOOST_TEST(mass_orthonormality(r, M) < 1e-10);
  }
}

BOOST_AUTO_TEST_CASE(fmax_returns_every_mode_below_and_sturm_agrees) {
  SpMat K, M;
  random_pencil(300, 11, K, M);
  const Eigen::VectorXd ref = dense_eigenvalues(K, M);
  const double fmax = std::sqrt(ref[70] * 0.5 + ref[71] * 0.5) / (2 * M_PI);
  EigenOptions o;
  o.fmax_hz = fmax;
  o.modes_per_slice = 15;  // force several windows
  o.threads = 2;
  const EigenResult r = solve_eigenproblem(K, M, o);
  BOOST_TEST(r.sturm_count == 71);
  BOOST_TEST(r.found_below_fmax == 71);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), 71);
  const double err = max_rel_error(r.omega2, ref.head(71));
  BOOST_TEST_MESSAGE("fmax window (" << r.slices << " slices, 2 threads): found " << r.found_below_fmax
                     << " of " << r.sturm_count << ", max rel error " << err);
  BOOST_TEST(err < 1e-9);
}

BOOST_AUTO_TEST_CASE(results_do_not_depend_on_thread_count) {
  SpMat K, M;
  random_pencil(300, 5, K, M);
  EigenOptions o;
  o.num_modes = 50;
  o.modes_per_slice = 12;
  o.threads = 1;
  const EigenResult a = solve_eigenproblem(K, M, o);
  o.threads = 2;
  const EigenResult b = solve_eigenproblem(K, M, o);
  BOOST_TEST((a.omega2.array() == b.omega2.array()).all());
  BOOST_TEST((a.phi.array() == b.phi.array()).all());
}

BOOST_AUTO_TEST_CASE(singular_mass_massless_rotations) {
  SpMat K, M;
  BeamProps p;
  euler_beam_3d(30, p, K, M, /*clamp_first=*/true, /*rotary_mass=*/false);
  // Remove the remaining rotary mass entries: the consistent bending mass still couples
  // rotations, so make M truly singular by lumping translations only.
  std::vector<Eigen::Triplet<double>> tm;
  for (int k = 0; k < M.outerSize(); ++k)
    for (SpMat::InnerIterator it(M, k); it; ++it)
      if (it.row() == it.col() && it.row() % 6 < 3) tm.emplace_back(it.row(), it.col(), M.coeff(it.row(), it.row()) +
                                                                   0.0);
  SpMat Ml = from_triplets(static_cast<int>(M.rows()), tm);
  const Eigen::VectorXd ref = dense_finite_eigenvalues(K, Ml);
  EigenOptions o;
  o.num_modes = 20;
  const EigenResult r = solve_eigenproblem(K, Ml, o);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), 20);
  const double err = max_rel_error(r.omega2, ref.head(20));
  BOOST_TEST_MESSAGE("singular M (rotations massless), 20 lowest: max rel error " << err
                     << ", M-orthonormality " << mass_orthonormality(r, Ml));
  BOOST_TEST(err < 1e-8);
  BOOST_TEST(mass_orthonormality(r, Ml) < 1e-10);
}

BOOST_AUTO_TEST_CASE(free_free_beam_has_six_rigid_body_modes) {
  SpMat K, M;
  BeamProps p;
  euler_beam_3d(40, p, K, M);
  EigenOptions o;
  o.num_modes = 12;
  const EigenResult r = solve_eigenproblem(K, M, o);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), 12);
  const double first_elastic = r.omega2[6];
  for (int i = 0; i < 6; ++i) BOOST_TEST(std::abs(r.omega2[i]) < 1e-6 * first_elastic);
  // Free-free bending: βL = 4.730040745, ω = (βL)² sqrt(EI/(ρA L⁴)); the weaker plane (Iy).
  const double bl = 4.730040745;
  const double w_ref = bl * bl * std::sqrt(p.E * p.Iy / (p.rho * p.A * std::pow(p.L, 4)));
  const double err = std::abs(std::sqrt(first_elastic) - w_ref) / w_ref;
  BOOST_TEST_MESSAGE("free-free 3-D beam: rigid-body |ω²| max "
                     << r.omega2.head(6).cwiseAbs().maxCoeff() << ", first elastic ω error " << err);
  BOOST_TEST(err < 1e-4);
  BOOST_TEST(mass_orthonormality(r, M) < 1e-9);
  // With an explicit negative shift as well.
  o.shift_hz = -0.5;
  o.num_modes = 6;
  const EigenResult s = solve_eigenproblem(K, M, o);
  BOOST_REQUIRE_EQUAL(s.omega2.size(), 6);
  BOOST_TEST(s.omega2.cwiseAbs().maxCoeff() < 1e-6 * first_elastic);
}

BOOST_AUTO_TEST_CASE(sturm_count_matches_known_spectrum) {
  const int n = 200;
  SpMat K, M;
  spring_chain(n, 3e3, 1.5, K, M);
  for (int j : {1, 10, 57, 150, 199}) {
    const double between = 0.5 * (spring_chain_lambda(n, 3e3, 1.5, j) + spring_chain_lambda(n, 3e3, 1.5, j + 1));
    BOOST_TEST(count_eigenvalues_below(K, M, between) == j);
  }
  BOOST_TEST(count_eigenvalues_below(K, M, -1.0) == 0);
  BOOST_TEST(count_eigenvalues_below(K, M, 1e9) == n);
}

BOOST_AUTO_TEST_CASE(repeated_eigenvalues_are_never_missed) {
  // Three identical decoupled chains: every eigenvalue has multiplicity exactly 3, which a
  // single-vector Lanczos run cannot see; the Sturm count forces the deflated reruns.
  const int n = 120, copies = 3;
  SpMat K, M;
  repeated_chains(n, copies, K, M);
  const double fmax = std::sqrt(0.5 * (spring_chain_lambda(n, 1e4, 1.0, 10) + spring_chain_lambda(n, 1e4, 1.0, 11))) / (2 * M_PI);
  EigenOptions o;
  o.fmax_hz = fmax;
  const EigenResult r = solve_eigenproblem(K, M, o);
  BOOST_TEST_MESSAGE("3-fold repeated spectrum: found " << r.found_below_fmax << " of " << r.sturm_count
                     << " after " << r.reruns << " deflated reruns");
  BOOST_TEST(r.sturm_count == 30);
  BOOST_REQUIRE_EQUAL(r.omega2.size(), 30);
  for (int j = 1; j <= 10; ++j)
    for (int c = 0; c < copies; ++c)
      BOOST_TEST(std::abs(r.omega2[3 * (j - 1) + c] - spring_chain_lambda(n, 1e4, 1.0, j)) <
                 1e-8 * spring_chain_lambda(n, 1e4, 1.0, j));
  BOOST_TEST(mass_orthonormality(r, M) < 1e-9);
  // The N lowest too.
  EigenOptions o2;
  o2.num_modes = 14;
  const EigenResult r2 = solve_eigenproblem(K, M, o2);
  BOOST_REQUIRE_EQUAL(r2.omega2.size(), 14);
  BOOST_TEST(std::abs(r2.omega2[13] - spring_chain_lambda(n, 1e4, 1.0, 5)) < 1e-8 * r2.omega2[13]);
}

BOOST_AUTO_TEST_CASE(cap_and_shift_semantics) {
  SpMat K, M;
  random_pencil(250, 21, K, M);
  const Eigen::VectorXd ref = dense_eigenvalues(K, M);
  EigenOptions o;
  o.fmax_hz = std::sqrt(0.5 * (ref[40] + ref[41])) / (2 * M_PI);
  o.num_modes = 10;
  const EigenResult capped = solve_eigenproblem(K, M, o);
  BOOST_TEST(capped.capped_by_num_modes);
  BOOST_TEST(capped.sturm_count == 41);
  BOOST_REQUIRE_EQUAL(capped.omega2.size(), 10);
  BOOST_TEST(max_rel_error(capped.omega2, ref.head(10)) < 1e-9);
  // Nearest the shift: the 8 eigenvalues around ref[100].
  EigenOptions s;
  s.shift_hz = std::sqrt(ref[100]) / (2 * M_PI) * (1 + 1e-7);
  s.num_modes = 8;
  const EigenResult near = solve_eigenproblem(K, M, s);
  BOOST_REQUIRE_EQUAL(near.omega2.size(), 8);
  const double sigma = hz_to_lambda(*s.shift_hz);
  std::vector<double> d;
  for (Eigen::Index i = 0; i < ref.size(); ++i) d.push_back(std::abs(ref[i] - sigma));
  std::sort(d.begin(), d.end());
  for (Eigen::Index i = 0; i < 8; ++i) BOOST_TEST(std::abs(near.omega2[i] - sigma) <= d[7] * (1 + 1e-9));
}

BOOST_AUTO_TEST_CASE(bad_requests_are_refused) {
  SpMat K, M;
  spring_chain(20, 1, 1, K, M);
  EigenOptions none;
  BOOST_CHECK_THROW(solve_eigenproblem(K, M, none), std::invalid_argument);
  EigenOptions too_many;
  too_many.num_modes = 20;
  BOOST_CHECK_THROW(solve_eigenproblem(K, M, too_many), std::invalid_argument);
  EigenOptions negative;
  negative.fmax_hz = -1;
  BOOST_CHECK_THROW(solve_eigenproblem(K, M, negative), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
