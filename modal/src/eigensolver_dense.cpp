// Dense block products in fixed row blocks (eigensolver_dense.hpp).
#include "eigensolver_dense.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

#include "meshio/huge_pages.hpp"
#include "meshio/parallel.hpp"

namespace wvbi::modal::detail {

// Φᵀ A Φ for a symmetric A, row block by row block, with (A Φ) formed for one block of rows at
// a time (as the transposed column block Aᵀ(:, rows) Φ): no n x m product exists. A is exactly
// symmetric and both products sum the same terms in the same (ascending) order, so each block
// equals the same rows of A * Φ bit for bit. Fixed blocks summed in block order: the result is
// bit-identical for any number of threads.
Eigen::MatrixXd blocked_quadratic(const SpMat& A, const Eigen::MatrixXd& phi, int threads) {
  constexpr Eigen::Index blocks = 8;
  const Eigen::Index n = phi.rows();
  std::vector<Eigen::MatrixXd> part(blocks);
  parallel_for(blocks, threads, [&](std::size_t b) {
    const Eigen::Index r0 = n * static_cast<Eigen::Index>(b) / blocks;
    const Eigen::Index r1 = n * static_cast<Eigen::Index>(b + 1) / blocks;
    Eigen::MatrixXd Aphi(r1 - r0, phi.cols());
    advise_huge_pages(Aphi);
    Aphi.noalias() = A.middleCols(r0, r1 - r0).transpose() * phi;
    // The lower triangle only (the product is symmetric): half the flops, which matter for
    // 1,000 modes (n m² = 1.6e10 multiply-adds at 16,000 DOF).
    part[b].setZero(phi.cols(), phi.cols());
    part[b].triangularView<Eigen::Lower>() += phi.middleRows(r0, r1 - r0).transpose() * Aphi;
  });
  Eigen::MatrixXd sum = part[0];
  for (Eigen::Index b = 1; b < blocks; ++b) sum += part[static_cast<std::size_t>(b)];
  sum.triangularView<Eigen::StrictlyUpper>() = sum.transpose();
  return sum;
}

// A ← A Q for a square Q, in place by fixed blocks of 512 rows (one 512 x m scratch per
// worker, no second n x m matrix; the blocks do not depend on the threads, so neither do the
// bits).
void multiply_rows_in_place(Eigen::MatrixXd& A, const Eigen::MatrixXd& Q, int threads) {
  constexpr Eigen::Index rows = 512;
  const Eigen::Index n = A.rows();
  const auto blocks = static_cast<std::size_t>((n + rows - 1) / rows);
  std::vector<Eigen::MatrixXd> scratch(parallel_workers(blocks, threads));
  parallel_for(blocks, threads, [&](std::size_t b, std::size_t worker) {
    const Eigen::Index r0 = static_cast<Eigen::Index>(b) * rows, r = std::min(rows, n - r0);
    Eigen::MatrixXd& t = scratch[worker];
    t.resize(r, Q.cols());
    t.noalias() = A.middleRows(r0, r) * Q;
    A.middleRows(r0, r) = t;
  });
}

}  // namespace wvbi::modal::detail
