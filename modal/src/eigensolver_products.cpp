// Products of the pencil's K and M with vectors and blocks of vectors (eigensolver_ldlt.hpp).
//
// Eigen's sparse (column-major) times dense product scatters one column of the block at a time
// and vectorises nothing: on the 16,423-DOF deck K times 10 vectors took 1.2 ms and the
// (diagonal) M times 10 vectors 0.56 ms, which made the per-run check of the Ritz pairs
// (drop_ghosts: Gram matrix and true residuals) about a sixth of the solve. Here K and M are
// symmetric with both triangles stored, so their compressed columns are also their compressed
// rows: a block is multiplied row by row, 8 columns at a time interleaved, each row's sum in
// registers. A diagonal M (lumped masses: every deck of the family) is a scaling.
#include <algorithm>

#include "eigensolver_ldlt.hpp"

namespace wvbi::modal::detail {

namespace {

// Y(:, 0:W) = A X(:, 0:W) for a symmetric A in compressed columns (= rows), X and Y
// interleaved n x W (row-major): each row's W sums in registers.
template <int W>
void rows_times(const SpMat& A, const double* x, double* y) {
  const int* p = A.outerIndexPtr();
  const int* j = A.innerIndexPtr();
  const double* a = A.valuePtr();
  const auto n = static_cast<Eigen::Index>(A.rows());
  for (Eigen::Index i = 0; i < n; ++i) {
    double acc[W] = {};
    for (int q = p[i]; q < p[i + 1]; ++q) {
      const double* xj = x + static_cast<Eigen::Index>(j[q]) * W;
      for (int c = 0; c < W; ++c) acc[c] += a[q] * xj[c];
    }
    for (int c = 0; c < W; ++c) y[i * W + c] = acc[c];
  }
}

}  // namespace

void ShiftedPencil::times(const SpMat& A, const double* X, Eigen::Index ldx, double* Y, Eigen::Index ldy,
                          int cols, std::vector<double>& scratch) {
  const Eigen::Index n = A.rows();
  for (int c0 = 0; c0 < cols;) {
    const int w = cols - c0 >= 8 ? 8 : cols - c0 >= 4 ? 4 : cols - c0 >= 2 ? 2 : 1;
    const double* x = X + static_cast<Eigen::Index>(c0) * ldx;
    double* y = Y + static_cast<Eigen::Index>(c0) * ldy;
    if (w == 1) {
      rows_times<1>(A, x, y);
    } else {
      scratch.resize(static_cast<std::size_t>(2 * n * w));
      double* xi = scratch.data();
      double* yi = xi + n * w;
      for (Eigen::Index k = 0; k < n; ++k)
        for (int c = 0; c < w; ++c) xi[k * w + c] = x[c * ldx + k];
      switch (w) {
        case 2: rows_times<2>(A, xi, yi); break;
        case 4: rows_times<4>(A, xi, yi); break;
        default: rows_times<8>(A, xi, yi); break;
      }
      for (Eigen::Index k = 0; k < n; ++k)
        for (int c = 0; c < w; ++c) y[c * ldy + k] = yi[k * w + c];
    }
    c0 += w;
  }
}

void ShiftedPencil::M_times(const double* X, Eigen::Index ldx, double* Y, Eigen::Index ldy, int cols,
                            std::vector<double>& scratch) const {
  if (m_diagonal_.size() == n_) {
    const double* m = m_diagonal_.data();
    for (int c = 0; c < cols; ++c) {
      const double* x = X + static_cast<Eigen::Index>(c) * ldx;
      double* y = Y + static_cast<Eigen::Index>(c) * ldy;
      for (Eigen::Index i = 0; i < n_; ++i) y[i] = m[i] * x[i];
    }
    return;
  }
  times(M_, X, ldx, Y, ldy, cols, scratch);
}

void ShiftedPencil::K_times(const double* X, Eigen::Index ldx, double* Y, Eigen::Index ldy, int cols,
                            std::vector<double>& scratch) const {
  times(K_, X, ldx, Y, ldy, cols, scratch);
}

void ShiftedPencil::find_diagonal_mass() {
  const int* p = M_.outerIndexPtr();
  const int* i = M_.innerIndexPtr();
  const double* v = M_.valuePtr();
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n_);
  for (Eigen::Index j = 0; j < n_; ++j)
    for (int q = p[j]; q < p[j + 1]; ++q) {
      if (i[q] != j) return;  // an off-diagonal entry: the general product
      d[j] += v[q];
    }
  m_diagonal_ = std::move(d);
}

}  // namespace wvbi::modal::detail
