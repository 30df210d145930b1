#pragma once
// The contact capacitance matrix's LU factors, in place and without allocation (the coupled
// solver refactors it inside its time loop when the set of contacts on the deck changes).
#include <Eigen/Core>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace wvbi::vbi {

// In-place LU with partial pivoting of the leading n x n block (no allocation), and its solve.
inline void lu_factor(Eigen::Ref<Eigen::MatrixXd> a, int n, std::vector<int>& piv) {
  for (int k = 0; k < n; ++k) {
    int p = k;
    double best = std::abs(a(k, k));
    for (int i = k + 1; i < n; ++i)
      if (std::abs(a(i, k)) > best) best = std::abs(a(i, k)), p = i;
    piv[static_cast<std::size_t>(k)] = p;
    if (p != k) a.row(k).head(n).swap(a.row(p).head(n));
    if (best == 0) throw std::runtime_error("vbi: singular contact capacitance matrix");
    const double inv = 1.0 / a(k, k);
    for (int i = k + 1; i < n; ++i) a(i, k) *= inv;
    const int r = n - k - 1;
    if (r > 0)
      a.block(k + 1, k + 1, r, r).noalias() -= a.col(k).segment(k + 1, r) * a.row(k).segment(k + 1, r);
  }
}
// Column-oriented substitutions: contiguous axpys down the columns of the (column-major)
// factors, not strided row dot products.
inline void lu_solve(const Eigen::Ref<const Eigen::MatrixXd>& a, int n, const std::vector<int>& piv,
              Eigen::Ref<Eigen::VectorXd> b) {
  for (int k = 0; k < n; ++k) std::swap(b[k], b[piv[static_cast<std::size_t>(k)]]);
  for (int k = 0; k + 1 < n; ++k) b.segment(k + 1, n - k - 1) -= b[k] * a.col(k).segment(k + 1, n - k - 1);
  for (int k = n - 1; k >= 0; --k) {
    b[k] /= a(k, k);
    b.head(k) -= b[k] * a.col(k).head(k);
  }
}

}  // namespace wvbi::vbi
