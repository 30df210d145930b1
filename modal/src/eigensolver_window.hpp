#pragma once
// One window of the spectrum (private to modal/): every eigenpair of (K, M) in [lo, hi), whose
// number `expected` is known from Sturm counts, found by shift-invert Lanczos at `sigma` with
// deflated reruns until the count is reached. Spectrum slicing runs several windows at once.

#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "eigensolver_lanczos.hpp"

namespace wvbi::modal::detail {

// Where a cluster window's eigenvalues lie, by Sturm bisection, and the shift subspace
// iteration would use there (plan_cluster(), eigensolver_cluster.hpp).
struct ClusterPlan {
  bool planned = false;
  bool tight = false;               // rate_bound ≤ 0.05: subspace iteration is tried
  double hull_lo = 0, hull_hi = 0;  // all the window's eigenvalues lie in [hull_lo, hull_hi)
  double width = 0;                 // w = max(hull width, 1e-4 of the window)
  double sigma = 0;                 // w beside the hull
  double rate_bound = 1;            // guaranteed convergence factor per application of C
  int sturm_counts = 0;
};

struct Window {
  double lo = -std::numeric_limits<double>::infinity();  // rad²/s², inclusive
  double hi = 0;                                         // exclusive
  long long expected = 0;                                // Sturm count in [lo, hi)
  double sigma = 0;                                      // Lanczos shift
  ClusterPlan cluster;  // for a window of more than kClusterWindow, if already planned
};

// Krylov basis columns one run may hold: the bases of all threads together stay within
// kBasisBudgetBytes (at least 48 columns, at most n). This is the solver's memory bound beyond
// the pencil, its factors and the result (docs/eigensolver.md, "Memory").
constexpr double kBasisBudgetBytes = 192.0 * 1024 * 1024;
Eigen::Index basis_cap(Eigen::Index n, int threads);

// A window that slicing could not cut below this many eigenvalues holds a cluster (or an exact
// multiple eigenvalue): solve_window() tries it as one invariant subspace first.
constexpr long long kClusterWindow = 16;

struct WindowResult {
  Eigenpairs pairs;  // exactly `expected` pairs, ascending (those in [lo, hi))
  double factorisation_s = 0, lanczos_s = 0;
  int reruns = 0;      // runs after the first single-vector one
  int block_runs = 0;  // block Lanczos runs (a single-vector run fell short)
  int max_block = 0;   // largest block size used
  int new_shifts = 0;  // Sturm-bisected sub-windows with their own shift
  bool nudged_sigma = false;
  int cluster_iterations = 0;   // subspace iteration steps (a cluster window, step 0)
  bool cluster_solved = false;  // the window was resolved whole by them
};

// λ (rad²/s²) as a frequency for messages: "0.993752598 Hz", "-inf".
std::string show_hz(double lambda);

// The factor of K − σ'M that Lanczos runs on, σ' = σ unless σ sits within rounding of an
// eigenvalue (a zero pivot: the solves would be meaningless), then moved up by 1e-7, 1e-5, 1e-3
// of `width` (`nudged` says so). If every σ' is singular, throws: std::invalid_argument when K
// and M share a null vector (reject_singular_pencil), else std::runtime_error.
std::unique_ptr<ShiftedFactor> regular_factor(const ShiftedPencil& pencil, double sigma,
                                              double width, bool& nudged);

// Throws std::runtime_error naming the window if the Sturm count cannot be reached.
// `workspace`: the calling thread's basis storage.
// `max_basis`: basis_cap() for the number of threads running windows at once.
// `threads`: for a cluster window's subspace iteration (its products run on that many threads,
// beside the other windows; the result does not depend on it).
WindowResult solve_window(const ShiftedPencil& pencil, const Window& window, double tolerance,
                          std::uint64_t seed, Eigen::Index max_basis, LanczosWorkspace& workspace,
                          int threads);

}  // namespace wvbi::modal::detail

namespace wvbi::modal::detail {

struct FinalCheck {
  double orthonormality_error = 0;  // max |φᵢᵀMφⱼ − δᵢⱼ| after the final normalisation
  double max_relative_residual = 0;
  bool rayleigh_ritz = false;  // the merged set needed a global Rayleigh–Ritz
};

// Merges the windows' pairs: global M-orthonormalisation (Gram matrix in fixed row blocks, so
// the sums do not depend on `threads`), a Rayleigh–Ritz on the merged set if windows met inside
// a cluster (cross-window Gram entries above 1e-8), then residual check. Sorts ascending.
FinalCheck finalize_modes(const ShiftedPencil& pencil, Eigenpairs& modes, int threads);

}  // namespace wvbi::modal::detail
