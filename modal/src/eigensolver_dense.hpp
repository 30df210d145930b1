#pragma once
// Dense products over all of an n x m block of vectors (private to modal/), in fixed row blocks
// so that every sum is the same whatever the number of threads: the merge's Gram matrices and
// rotations, and the cluster solver's Rayleigh–Ritz rotations.

#include <Eigen/Core>

#include "eigensolver_ldlt.hpp"

namespace wvbi::modal::detail {

// Φᵀ A Φ for a symmetric sparse A, without any n x m product.
Eigen::MatrixXd blocked_quadratic(const SpMat& A, const Eigen::MatrixXd& phi, int threads);

// A ← A Q for a square Q, in place (one 512 x m scratch per worker, no second n x m matrix).
void multiply_rows_in_place(Eigen::MatrixXd& A, const Eigen::MatrixXd& Q, int threads);

}  // namespace wvbi::modal::detail
