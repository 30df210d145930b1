#pragma once
// A window that holds one tight cluster (private to modal/): all its e eigenpairs at once, as
// one invariant subspace, by shift-invert subspace iteration with Rayleigh–Ritz (Bathe &
// Wilson's subspace iteration, here with the block size equal to the Sturm count).
//
// Why: Lanczos resolves a cluster of e nearly equal eigenvalues only with a Krylov basis of
// several times e columns; when the memory bound caps the basis below that (the 180-span
// viaduct: 179 eigenvalues within 1e-15 relative, basis ≤ 75 columns) it takes one run per
// block of them, each re-orthogonalised against everything locked before: 8.6 s of that deck's
// 9.2 s. Subspace iteration needs just the e columns the result occupies anyway, and its rate
// per application of C = (K − σM)⁻¹M is max|λᵢ − σ| / min|λ_out − σ| over the cluster and
// the rest of the spectrum: for a cluster narrow against its gaps a few applications suffice.
//
// The cluster is located first by Sturm bisection (the smallest interval, to 1e-4 of the
// window, that holds all e), σ is put beside it at a distance of its width (so C amplifies the
// cluster's members by factors within 2 of each other: the first iterates stay well
// conditioned), and the rate that the window's boundaries guarantee is computed from that
// placement. A window whose guaranteed rate is above 0.05 is not tried (not tight enough).

#include <Eigen/Core>
#include <cstdint>

#include "eigensolver_window.hpp"

namespace wvbi::modal::detail {

struct ClusterRun {
  long long converged = 0;  // converged pairs, ascending, in the leading columns of the storage
  int iterations = 0;       // Rayleigh–Ritz steps (each followed by one checking application)
  // The true relative residual the pairs passed: 10 tolerance, or the rounding floor where the
  // residuals stopped falling above that (at most 1e-6).
  double residual_bar = 0;
};

// Locates the window's eigenvalues (Sturm bisection, both ends of the hull to 1e-4 of the
// window) and places σ: the plan for solve_cluster(), and whether the window is tight enough.
ClusterPlan plan_cluster(const ShiftedPencil& pencil, const Window& window);

// All `window.expected` eigenpairs of a tight window (plan.tight). `phi` (n x expected) and
// `lambda` (expected) are the storage the result goes to; on return their first `converged`
// entries hold the converged pairs (true relative residual ‖K y − λ M y‖ / (‖K y‖ + |λ| ‖M y‖)
// ≤ residual_bar, λ inside the window, M-orthonormal), ascending. The caller resolves the rest
// with those locked. `threads` run the column chunks and row blocks; the result does not depend
// on it.
ClusterRun solve_cluster(const ShiftedPencil& pencil, const Window& window, const ClusterPlan& plan,
                         double tolerance, std::uint64_t seed, int threads, Eigen::MatrixXd& phi,
                         Eigen::VectorXd& lambda);

}  // namespace wvbi::modal::detail
