#pragma once
// Simplicial LDLᵀ factorisations of the shifted pencil K − σM (private to modal/). One object
// serves both as the shift-invert operator of the Lanczos solver and, through the signs of D,
// as the Sturm sequence count at σ (Sylvester's law of inertia). LDLᵀ rather than LLᵀ because
// K − σM is indefinite for any shift inside the spectrum.
//
// The fill-reducing ordering (CHOLMOD's AMD) and the whole pattern of L (by columns and by rows,
// LdlPattern) are computed once per pencil (ShiftedPencil); a factorisation at a shift only
// computes values, with an up-looking LDLᵀ over that pattern (T. A. Davis, ACM TOMS 31 (2005)
// 587-591). CHOLMOD's numeric factorisation copied its symbolic factor, transposed A and
// allocated its workspace at every shift, which at 166,000 DOF took most of a factorisation's
// time and churned ~30 MB of fresh (page-faulted) memory per shift. Factorisations at different
// shifts may run on different threads (the pattern is shared read-only). ShiftedFactor solves a
// block of right-hand sides in one sweep over L (interleaved storage), which is what a block
// Lanczos step needs (the sweep is memory-bound: b vectors cost little more than one).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <optional>
#include <vector>

namespace wvbi::modal::detail {

using SpMat = Eigen::SparseMatrix<double>;

// The pattern of L for the pencil's order (no diagonal: L is unit lower triangular), shared by
// all factorisations. Column form: column j's rows Li[Lp[j]..Lp[j+1]) ascending. Row form: row
// k's columns Ri[Rp[k]..Rp[k+1]) in the topological order of the up-looking factorisation, and
// Rslot[t] the position of row entry t in the column form. Up/Ui/Uk/Um: the upper triangle of
// A by columns with the values of K and M (A = K − σM is formed per shift).
struct LdlPattern {
  std::vector<int> Up, Ui;
  std::vector<double> Uk, Um;
  std::vector<int> Lp, Li, Rp, Ri, Rslot;
};

// K and M symmetrically permuted into the fill-reducing order (AMD + etree postorder) of
// their common pattern, so that every factorisation's own order is the identity and solves
// need no gather/scatter: the whole solver works in this order and maps the eigenvectors back
// with to_original_order(). Immutable after construction: shared read-only between threads.
class ShiftedPencil {
 public:
  ShiftedPencil(const SpMat& K, const SpMat& M);
  ShiftedPencil(const ShiftedPencil&) = delete;
  ShiftedPencil& operator=(const ShiftedPencil&) = delete;

  Eigen::Index size() const { return n_; }
  // Full symmetric, permuted: K()(i, j) = K(p[i], p[j]) with p = ordering().
  const SpMat& K() const { return K_; }
  const SpMat& M() const { return M_; }
  // Lower-triangle values of K and M on the common pattern (same ordering of entries).
  const SpMat& K_lower() const { return K_lower_; }
  const Eigen::VectorXd& M_lower_values() const { return M_lower_values_; }
  // p: row i of the permuted problem is row p[i] of the caller's.
  const std::vector<int>& ordering() const { return perm_; }
  // Rows of vectors of the permuted problem put back in the caller's order, in place.
  void to_original_order(Eigen::MatrixXd& vectors) const;
  // The pattern of L every factorisation fills (natural order: the pencil is pre-ordered).
  const LdlPattern& ldl() const { return ldl_; }
  // Scale of the eigenvalues for "small" and "rounding": the mean of K_ii / M_ii over DOFs that
  // carry both (roughly the middle of the discrete spectrum). Throws if M has no positive
  // diagonal entry.
  double diagonal_scale() const;
  // The same, empty if M has no positive diagonal entry (computed once, at construction).
  const std::optional<double>& mean_diagonal_ratio() const { return mean_diagonal_ratio_; }
  // Y = M X and Y = K X for `cols` column-major columns (leading dimensions ldx, ldy; X and Y
  // must not overlap), row by row with 8 columns interleaved (eigensolver_products.cpp): several
  // times faster than Eigen's sparse-dense product, and a diagonal M is a scaling. Each
  // column's sums are the same whatever `cols`. `scratch`: the caller's reusable buffer.
  void M_times(const double* X, Eigen::Index ldx, double* Y, Eigen::Index ldy, int cols,
               std::vector<double>& scratch) const;
  void K_times(const double* X, Eigen::Index ldx, double* Y, Eigen::Index ldy, int cols,
               std::vector<double>& scratch) const;
  // M's diagonal if M is diagonal (lumped masses), else empty.
  const Eigen::VectorXd& M_diagonal() const { return m_diagonal_; }

 private:
  Eigen::Index n_ = 0;
  SpMat K_, M_;
  SpMat K_lower_;
  Eigen::VectorXd M_lower_values_;
  std::vector<int> perm_;
  std::optional<double> mean_diagonal_ratio_;
  LdlPattern ldl_;
  Eigen::VectorXd m_diagonal_;
  void build_ldl_pattern();
  void find_diagonal_mass();
  static void times(const SpMat& A, const double* X, Eigen::Index ldx, double* Y, Eigen::Index ldy, int cols,
                    std::vector<double>& scratch);
};

struct Inertia {
  long long negative = 0;
  long long zero = 0;       // pivots exactly 0 or below the near-singularity tolerance
  long long positive = 0;
  double min_abs_pivot_ratio = 0;  // min |D_j| / |A_jj|: how close σ is to an eigenvalue
};

class ShiftedFactor {
 public:
  // Factorises K − σM. A pivot within rounding of zero (σ on an eigenvalue) shows as
  // inertia().zero > 0: the caller moves σ (such a factor is not usable for solves).
  // `for_solves` false: only the inertia is wanted (a Sturm count), L is not kept.
  ShiftedFactor(const ShiftedPencil& pencil, double sigma, bool for_solves = true);
  ShiftedFactor(const ShiftedFactor&) = delete;
  ShiftedFactor& operator=(const ShiftedFactor&) = delete;

  double sigma() const { return sigma_; }
  Eigen::Index size() const { return n_; }
  const Inertia& inertia() const { return inertia_; }

  // y = (K − σM)⁻¹ x. Reuses internal workspace: not thread-safe for one object.
  void solve(const double* x, double* y) const;
  // Y = (K − σM)⁻¹ X for the `cols` columns of X (column-major, leading dimension ldx) into Y
  // (leading dimension ldy): one sweep over L for all of them. Not thread-safe for one object.
  void solve_block(const double* X, Eigen::Index ldx, double* Y, Eigen::Index ldy, int cols) const;
  // The same with the caller's interleaving buffer: threads may share one factor this way.
  void solve_block(const double* X, Eigen::Index ldx, double* Y, Eigen::Index ldy, int cols,
                   std::vector<double>& work) const;

 private:
  template <int B>
  void sweep(double* y) const;

  Eigen::Index n_ = 0;
  double sigma_ = 0;
  Inertia inertia_;
  // K − σM = L D Lᵀ in the pencil's order: the values of L without its unit diagonal by
  // columns (Lx_) and by rows (Rx_) on the pencil's LdlPattern, and 1/D.
  const LdlPattern* pattern_ = nullptr;
  std::vector<double> Lx_, Rx_, inv_d_;
  mutable std::vector<double> work_;  // n x cols, interleaved (row-major)
};

}  // namespace wvbi::modal::detail
