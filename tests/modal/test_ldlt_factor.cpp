// The eigensolver's own LDLᵀ factorisation of K − σM (modal/src/eigensolver_ldlt.cpp, issue 11)
// against CHOLMOD's simplicial LDLᵀ of the same matrix in the same order, on the generated deck
// family: the inertia (the Sturm count, the solver's proof of completeness) must be identical at
// every shift, including shifts within 1e-9 relative of an eigenvalue and deep inside the
// spectrum (hundreds of negative pivots), and a solve must be as accurate as CHOLMOD's.
#include <boost/test/unit_test.hpp>

#include <Eigen/Dense>
#include <suitesparse/cholmod.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "deck_generator.hpp"
#include "eigen_test_pencils.hpp"
#include "eigensolver_ldlt.hpp"
#include "meshio/inp_reader.hpp"
#include "modal/eigensolver.hpp"
#include "modal/fe_system.hpp"
#include "viaduct_generator.hpp"

using namespace wvbi::modal;
using wvbi::modal::detail::ShiftedFactor;
using wvbi::modal::detail::ShiftedPencil;

namespace {

struct Reference {
  long long negative = 0, zero = 0, positive = 0;
  double residual = 0;  // ‖A x − b‖∞ / (‖A‖∞ ‖x‖∞) of its solve (0 if singular)
};

// CHOLMOD's simplicial LDLᵀ of the pencil's K − σM in the pencil's (already fill-reducing)
// order, with the pivots classified by the rule ShiftedFactor documents: |d| ≤ 1e3 ε |a_jj| is
// "zero" (σ within rounding of an eigenvalue), and an exactly zero pivot (CHOLMOD stops there)
// makes the factor singular.
Reference cholmod_reference(const ShiftedPencil& p, double sigma, const Eigen::VectorXd& b) {
  const SpMat& Kl = p.K_lower();
  Eigen::VectorXd values =
      Eigen::Map<const Eigen::VectorXd>(Kl.valuePtr(), Kl.nonZeros()) - sigma * p.M_lower_values();
  cholmod_common c;
  cholmod_start(&c);
  c.print = 0;
  c.supernodal = CHOLMOD_SIMPLICIAL;
  c.final_ll = false;
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_NATURAL;
  c.postorder = false;
  cholmod_sparse A{};
  A.nrow = A.ncol = static_cast<size_t>(Kl.rows());
  A.nzmax = static_cast<size_t>(Kl.nonZeros());
  A.p = const_cast<int*>(Kl.outerIndexPtr());
  A.i = const_cast<int*>(Kl.innerIndexPtr());
  A.x = values.data();
  A.stype = -1;
  A.itype = CHOLMOD_INT;
  A.xtype = CHOLMOD_REAL;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  cholmod_factor* L = cholmod_analyze(&A, &c);
  BOOST_REQUIRE(L);
  cholmod_factorize(&A, L, &c);
  BOOST_REQUIRE(!L->is_ll && !L->is_super);
  Reference r;
  const auto n = static_cast<Eigen::Index>(Kl.rows());
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (int k = Kl.outerIndexPtr()[j]; k < Kl.outerIndexPtr()[j + 1]; ++k)
      if (Kl.innerIndexPtr()[k] == j) diag[j] = std::abs(values[k]);
  const int* Lp = static_cast<const int*>(L->p);
  const double* Lx = static_cast<const double*>(L->x);
  const int* perm = static_cast<const int*>(L->Perm);
  const double near_zero = 1e3 * std::numeric_limits<double>::epsilon();
  const bool singular = static_cast<Eigen::Index>(L->minor) < n;
  for (Eigen::Index j = 0; j < (singular ? static_cast<Eigen::Index>(L->minor) : n); ++j) {
    const double d = Lx[Lp[j]];
    const double ratio = std::abs(d) / std::max(diag[perm[j]], std::numeric_limits<double>::min());
    if (ratio <= near_zero || d == 0.0)
      ++r.zero;
    else if (d < 0)
      ++r.negative;
    else
      ++r.positive;
  }
  if (singular) r.zero = std::max<long long>(r.zero, 1);
  if (r.zero == 0) {
    cholmod_dense B{};
    B.nrow = B.d = static_cast<size_t>(n);
    B.ncol = 1;
    B.nzmax = static_cast<size_t>(n);
    B.x = const_cast<double*>(b.data());
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* X = cholmod_solve(CHOLMOD_A, L, &B, &c);
    BOOST_REQUIRE(X);
    const Eigen::Map<const Eigen::VectorXd> x(static_cast<const double*>(X->x), n);
    const SpMat Ashift = p.K() - sigma * p.M();
    double norm_a = 0;
    for (Eigen::Index k = 0; k < n; ++k) norm_a = std::max(norm_a, Ashift.row(k).cwiseAbs().sum());
    r.residual = (Ashift * x - b).lpNorm<Eigen::Infinity>() / (norm_a * x.lpNorm<Eigen::Infinity>());
    cholmod_free_dense(&X, &c);
  }
  cholmod_free_factor(&L, &c);
  cholmod_finish(&c);
  return r;
}

// Own factor against CHOLMOD at σ: identical inertia; if regular, residual no worse than 10x
// CHOLMOD's (plus 1e-15: both are at rounding level). Returns the own residual.
// Inside the rounding cloud of rigid-body modes (|σ| ≲ 1e-8 mean K_ii/M_ii) the pivots that
// belong to them are rounding noise in either factorisation and their signs mean nothing: there
// both must only agree that the factor is unusable (zero > 0), which makes the solver move σ.
double compare_at(const std::string& what, const ShiftedPencil& p, double sigma, const Eigen::VectorXd& b,
                  bool in_zero_cloud = false) {
  const Reference ref = cholmod_reference(p, sigma, b);
  const ShiftedFactor own(p, sigma);
  if (in_zero_cloud) {
    BOOST_TEST((own.inertia().zero > 0) == (ref.zero > 0), what << " at σ = " << sigma << " (rigid-body cloud)");
    return 0;
  }
  BOOST_TEST_CONTEXT(what << " at σ = " << sigma) {
    BOOST_TEST(own.inertia().negative == ref.negative);
    BOOST_TEST(own.inertia().zero == ref.zero);
    if (ref.zero == 0) BOOST_TEST(own.inertia().positive == ref.positive);
  }
  if (ref.zero > 0 || own.inertia().zero > 0) return 0;
  Eigen::VectorXd x(b.size());
  own.solve(b.data(), x.data());
  const SpMat A = p.K() - sigma * p.M();
  double norm_a = 0;
  for (Eigen::Index k = 0; k < A.rows(); ++k) norm_a = std::max(norm_a, A.row(k).cwiseAbs().sum());
  const double res = (A * x - b).lpNorm<Eigen::Infinity>() / (norm_a * x.lpNorm<Eigen::Infinity>());
  BOOST_TEST_CONTEXT(what << " at σ = " << sigma << ": residual own " << res << ", CHOLMOD " << ref.residual) {
    BOOST_TEST(res <= 10 * ref.residual + 1e-15);
  }
  return res;
}

// Shifts across the spectrum of one deck: below it, between consecutive eigenvalues (where the
// count must also equal the number of eigenvalues below), within 1e-9 relative of eigenvalues
// on either side, and far inside the spectrum.
void check_deck(const std::string& what, const wvbi::meshio::Model& model) {
  const FeSystem sys = assemble(model);
  const ShiftedPencil pencil(sys.K, sys.M);
  EigenOptions o;
  o.num_modes = 30;
  const EigenResult modes = solve_eigenproblem(sys.K, sys.M, o);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd b(pencil.size());
  for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = u(rng);
  const Eigen::VectorXd& l = modes.omega2;
  const double scale = pencil.diagonal_scale();
  // The solver's own shifts below the spectrum (its default and the nudges of sturm_count).
  std::vector<double> shifts{-1e-10 * scale, 0.0, -1e-9 * scale, -1e-8 * scale, -1e-7 * scale};
  const double cloud = 1e-8 * scale;
  for (Eigen::Index k = 0; k + 1 < l.size(); ++k)
    if (l[k + 1] - l[k] > 1e-6 * std::abs(l[k + 1]) && std::abs(l[k + 1]) > cloud) {
      const double mid = 0.5 * (l[k] + l[k + 1]);
      shifts.push_back(mid);
      const ShiftedFactor f(pencil, mid, false);
      BOOST_TEST(f.inertia().negative == k + 1, what << ": Sturm count between ω²_" << k + 1 << " and ω²_" << k + 2);
    }
  for (Eigen::Index k = 0; k < l.size(); k += 5)
    if (std::abs(l[k]) > 1e-8 * scale)
      for (double rel : {-1e-9, 1e-9}) shifts.push_back(l[k] * (1 + rel));
  for (double f : {2.0, 10.0, 100.0, 1e4}) shifts.push_back(f * l[l.size() - 1]);
  double worst = 0;
  long long deepest = 0;
  int in_cloud = 0;
  for (double s : shifts) {
    const bool rigid = std::abs(s) < cloud && l[0] < cloud;
    in_cloud += rigid;
    worst = std::max(worst, compare_at(what, pencil, s, b, rigid));
    deepest = std::max(deepest, ShiftedFactor(pencil, s, false).inertia().negative);
  }
  BOOST_TEST_MESSAGE(what << ": " << pencil.size() << " DOF, " << shifts.size()
                          << " shifts (" << in_cloud << " of them inside the rigid-body modes' rounding cloud),"
                          << " inertia identical to CHOLMOD's at every other one (up to " << deepest
                          << " negative pivots), worst relative solve residual " << worst);
}

wvbi::bench::ViaductSpec coarse(int spans) {
  wvbi::bench::ViaductSpec s;
  s.spans = spans;
  s.element_length_m = 6.0;
  s.pier_elements = 4;
  return s;
}

void check_viaduct(const std::string& what, const wvbi::bench::ViaductSpec& spec) {
  check_deck(what, wvbi::meshio::parse_inp_string(wvbi::bench::viaduct_inp(spec), what + ".inp"));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(ldlt_factor)

BOOST_AUTO_TEST_CASE(inertia_and_solves_match_cholmod_on_the_deck_family) {
  wvbi::bench::DeckSpec ref;
  ref.element_length_m = 2.5;
  ref.pier_elements = 4;
  check_deck("reference 18-span deck (coarse)", wvbi::meshio::parse_inp_string(wvbi::bench::reference_deck_inp(ref),
                                                                              "reference.inp"));
  check_viaduct("10 identical spans", coarse(10));
  auto twin = coarse(6);
  twin.copies = 2;
  check_viaduct("twin bridges", twin);
  auto random = coarse(12);
  random.random_seed = 11;
  check_viaduct("12 random spans", random);
  auto massless = coarse(8);
  massless.massless_rotations = true;
  check_viaduct("massless girder rotations", massless);
  auto free = coarse(4);
  free.free_free = true;
  check_viaduct("free-free", free);
}

BOOST_AUTO_TEST_CASE(exact_eigenvalue_shift_is_singular_in_both) {
  // A 3-mass chain at σ = an exact eigenvalue of a diagonal pencil: a pivot exactly 0.
  SpMat K = eigen_test::from_triplets(3, {{0, 0, 4.0}, {1, 1, 9.0}, {2, 2, 16.0}});
  SpMat M = eigen_test::from_triplets(3, {{0, 0, 1.0}, {1, 1, 1.0}, {2, 2, 1.0}});
  const ShiftedPencil pencil(K, M);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(3);
  const Reference ref = cholmod_reference(pencil, 9.0, b);
  const ShiftedFactor own(pencil, 9.0);
  BOOST_TEST(ref.zero > 0);
  BOOST_TEST(own.inertia().zero > 0);
  BOOST_CHECK_THROW(own.solve(b.data(), Eigen::VectorXd(3).data()), std::logic_error);
  compare_at("diagonal pencil", pencil, 8.0, b);
  compare_at("diagonal pencil", pencil, 10.0, b);
}

BOOST_AUTO_TEST_SUITE_END()
