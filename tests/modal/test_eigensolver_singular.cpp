// The default Lanczos on singular mass matrices (massless rotations, issue 3): free-free and
// supported beams with a negative shift, the default shift and f_max, against a dense reference
// on the statically condensed pencil and against the Spectra backend; and the one case without
// eigenvalues, K and M sharing a null vector, refused with a message that names it.
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "eigen_test_pencils.hpp"
#include "modal/eigensolver.hpp"

using namespace wvbi::modal;
using namespace eigen_test;

namespace {

// Translational mass lumped by row sums; the torsional DOF keeps a lumped polar mass if asked,
// the bending rotations carry none (M singular, as B31 lumped with rotary inertia off).
SpMat lumped_mass(const SpMat& M, const BeamProps& p, int elements, bool polar_mass) {
  std::vector<Eigen::Triplet<double>> t;
  const Eigen::VectorXd row_sum = M * Eigen::VectorXd::Ones(M.cols());
  const double node_polar = p.rho * (p.Iy + p.Iz) * p.L / elements;
  for (int i = 0; i < M.rows(); ++i) {
    if (i % 6 < 3) t.emplace_back(i, i, row_sum[i]);
    // (End nodes get the full nodal share too: any positive polar mass makes the pencil regular.)
    if (i % 6 == 3 && polar_mass) t.emplace_back(i, i, node_polar);
  }
  return from_triplets(static_cast<int>(M.rows()), t);
}

// The finite eigenvalues of (K, M) with M singular, by static condensation of the massless
// DOFs (zero mass row): K_cc = K_mm − K_m0 K_00⁻¹ K_0m, then the dense generalised solver.
Eigen::VectorXd condensed_eigenvalues(const SpMat& K, const SpMat& M) {
  const Eigen::MatrixXd Kd(K), Md(M);
  std::vector<Eigen::Index> mass, none;
  for (Eigen::Index i = 0; i < Md.rows(); ++i) (Md.row(i).cwiseAbs().maxCoeff() > 0 ? mass : none).push_back(i);
  const Eigen::MatrixXd Kmm = Kd(mass, mass), Km0 = Kd(mass, none), K00 = Kd(none, none);
  const Eigen::MatrixXd Kcc = Kmm - Km0 * K00.ldlt().solve(Km0.transpose());
  const Eigen::MatrixXd Kc = 0.5 * (Kcc + Kcc.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kc, Md(mass, mass));
  return es.eigenvalues();
}

// Max relative eigenvalue error. Rigid-body modes (|λ| < 1e-6 of the largest) are defined only
// to the rounding of K: their error is taken relative to the largest eigenvalue compared.
double max_error(const Eigen::VectorXd& got, const Eigen::VectorXd& ref) {
  const double top = ref.head(got.size()).cwiseAbs().maxCoeff();
  double e = 0;
  for (Eigen::Index i = 0; i < got.size(); ++i)
    e = std::max(e, std::abs(got[i] - ref[i]) / (std::abs(ref[i]) < 1e-6 * top ? top : std::abs(ref[i])));
  return e;
}

double mass_orthonormality(const EigenResult& r, const SpMat& M) {
  const Eigen::MatrixXd G = r.phi.transpose() * (M * r.phi);
  return (G - Eigen::MatrixXd::Identity(G.rows(), G.cols())).cwiseAbs().maxCoeff();
}

// Lanczos (default) and Spectra on one request, both against the condensed dense reference.
void check_both(const std::string& what, const SpMat& K, const SpMat& M, EigenOptions o, Eigen::Index expected) {
  const Eigen::VectorXd ref = condensed_eigenvalues(K, M);
  const EigenResult a = solve_eigenproblem(K, M, o);
  o.backend = EigenOptions::Backend::Spectra;
  const EigenResult b = solve_eigenproblem(K, M, o);
  BOOST_REQUIRE_EQUAL(a.omega2.size(), expected);
  BOOST_REQUIRE_EQUAL(b.omega2.size(), expected);
  const double ea = max_error(a.omega2, ref), eb = max_error(b.omega2, ref);
  const double ab = max_error(a.omega2, b.omega2);
  BOOST_TEST_MESSAGE(what << ": " << expected << " modes, max rel ω² error Lanczos " << ea << ", Spectra " << eb
                          << ", Lanczos vs Spectra " << ab << ", M-orthonormality " << mass_orthonormality(a, M)
                          << ", residual " << a.max_relative_residual);
  BOOST_TEST(ea < 1e-8);
  BOOST_TEST(eb < 1e-8);
  BOOST_TEST(ab < 1e-8);
  BOOST_TEST(mass_orthonormality(a, M) < 1e-9);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(eigensolver_singular_mass)

BOOST_AUTO_TEST_CASE(free_free_beam_massless_bending_rotations) {
  const BeamProps p;
  SpMat K, M;
  euler_beam_3d(40, p, K, M, false, false);
  const SpMat Ml = lumped_mass(M, p, 40, true);
  EigenOptions o;
  o.num_modes = 20;
  o.shift_hz = -1;
  check_both("free-free, massless bending rotations, 20 nearest -1 Hz", K, Ml, o, 20);
  o.shift_hz.reset();
  check_both("free-free, massless bending rotations, 20 lowest (default shift)", K, Ml, o, 20);
  const Eigen::VectorXd ref = condensed_eigenvalues(K, Ml);
  EigenOptions f;
  f.fmax_hz = std::sqrt(0.5 * (ref[24] + ref[25])) / (2 * M_PI);
  check_both("free-free, massless bending rotations, 25 below fmax", K, Ml, f, 25);
  f.shift_hz = -1;
  check_both("free-free, massless bending rotations, 25 below fmax, shift -1 Hz", K, Ml, f, 25);
}

BOOST_AUTO_TEST_CASE(cantilever_all_rotations_massless) {
  const BeamProps p;
  SpMat K, M;
  euler_beam_3d(30, p, K, M, true, false);
  const SpMat Ml = lumped_mass(M, p, 30, false);  // rx, ry, rz all massless
  EigenOptions o;
  o.num_modes = 20;
  o.shift_hz = -1;
  check_both("cantilever, all rotations massless, 20 nearest -1 Hz", K, Ml, o, 20);
  o.shift_hz.reset();
  check_both("cantilever, all rotations massless, 20 lowest", K, Ml, o, 20);
  const Eigen::VectorXd ref = condensed_eigenvalues(K, Ml);
  EigenOptions f;
  f.fmax_hz = std::sqrt(0.5 * (ref[14] + ref[15])) / (2 * M_PI);
  check_both("cantilever, all rotations massless, 15 below fmax", K, Ml, f, 15);
}

BOOST_AUTO_TEST_CASE(more_modes_than_finite_eigenvalues_are_refused_with_the_count) {
  // Massless rotations leave fewer finite eigenvalues than free DOFs: asking for all of them
  // works, one more is refused with the number there is (it said "cannot bracket the requested
  // modes" before).
  const BeamProps p;
  SpMat K, M;
  euler_beam_3d(30, p, K, M, true, false);
  const SpMat Ml = lumped_mass(M, p, 30, false);
  const auto finite = static_cast<long long>(condensed_eigenvalues(K, Ml).size());
  BOOST_TEST_MESSAGE(K.rows() << " free DOFs, " << finite << " finite eigenvalues");
  BOOST_TEST_REQUIRE(finite < K.rows() - 1);
  EigenOptions o;
  o.num_modes = finite;
  BOOST_TEST(solve_eigenproblem(K, Ml, o).omega2.size() == finite);
  o.num_modes = finite + 1;
  const std::string expected = "only " + std::to_string(finite) + " finite eigenvalues";
  BOOST_CHECK_EXCEPTION(solve_eigenproblem(K, Ml, o), std::runtime_error, [&](const std::runtime_error& e) {
    BOOST_TEST_MESSAGE("refused: " << e.what());
    return std::string(e.what()).find(expected) != std::string::npos;
  });
}

BOOST_AUTO_TEST_CASE(massless_free_torsion_is_refused_by_name) {
  // euler_beam_3d(..., rotary_mass = false) gives the torsional DOFs no mass at all: on a
  // free-free beam the uniform twist has K z = 0 and M z = 0, so K − σM is singular for every σ
  // (a singular pencil: no static condensation exists, K_00 is singular too). The solver must
  // say so, whatever is asked, instead of failing deep inside Lanczos.
  SpMat K, M;
  euler_beam_3d(40, {}, K, M, false, false);
  auto names_cause = [](const std::invalid_argument& e) {
    BOOST_TEST_MESSAGE("refused: " << e.what());
    return std::string(e.what()).find("share a null space") != std::string::npos;
  };
  EigenOptions o;
  o.num_modes = 20;
  o.shift_hz = -1;
  BOOST_CHECK_EXCEPTION(solve_eigenproblem(K, M, o), std::invalid_argument, names_cause);
  o.shift_hz.reset();
  BOOST_CHECK_EXCEPTION(solve_eigenproblem(K, M, o), std::invalid_argument, names_cause);
  EigenOptions f;
  f.fmax_hz = 100;
  BOOST_CHECK_EXCEPTION(solve_eigenproblem(K, M, f), std::invalid_argument, names_cause);
  BOOST_CHECK_EXCEPTION(count_eigenvalues_below(K, M, 1000.0), std::invalid_argument, names_cause);
  // Restraining the twist (a clamped end) makes the same M admissible.
  SpMat Kc, Mc;
  euler_beam_3d(40, {}, Kc, Mc, true, false);
  const EigenResult r = solve_eigenproblem(Kc, Mc, o);
  BOOST_TEST(r.omega2.size() == 20);
}

BOOST_AUTO_TEST_SUITE_END()
