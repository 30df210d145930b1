#pragma once
// One shift-invert Lanczos run in the M inner product on a CHOLMOD LDLᵀ factor of K − σM: the
// eigenpairs of (K, M) nearest σ. Private to modal/.
//
// Why not Spectra's SymGEigsShiftSolver: its B-inner-product Lanczos recomputes M·v for every
// inner product, norm and reorthogonalisation pass (4-6 sparse products per step, measured 28 %
// of the run time on the 16,500-DOF deck) and allocates per step. Here a step costs one solve,
// two M products and one pass of classical Gram–Schmidt (two GEMV; a second pass only when the
// DGKS test asks); runs are short (spectrum slicing keeps windows small), so instead of
// implicit restarts the converged pairs are locked and a deflated rerun finds the rest.
// Why not blocks: a block version (b = 2, 4, with CholQR2 and rank-loss replacement) was built
// and measured (docs/eigensolver.md): a block solve is 3x cheaper per vector, but the windows
// then need about twice the vectors and the thin block products cost more than they save.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "eigensolver_ldlt.hpp"

namespace wvbi::modal::detail {

struct Eigenpairs {
  Eigen::VectorXd lambda;  // ascending
  Eigen::MatrixXd phi;     // n x m, M-orthonormal
  long long operator_applications = 0;
  long long restarts = 0;  // Lanczos runs beyond the first (deflated reruns)
};

struct LanczosSettings {
  int nev = 1;              // eigenpairs wanted (nearest σ)
  int max_steps = 0;        // Krylov subspace size; 0: chosen from nev
  double tolerance = 1e-10; // relative residual ‖C y − θ y‖_M / |θ|, C = (K − σM)⁻¹ M
  std::uint64_t seed = 1;   // starting vector (deterministic)
  // If set, the run may stop as soon as `needed_in_window` converged pairs lie in [lo, hi).
  double window_lo = -std::numeric_limits<double>::infinity();
  double window_hi = std::numeric_limits<double>::infinity();
  long long needed_in_window = -1;
};

// The Krylov basis storage of one thread, reused by its successive runs: a basis of the
// 166,000-DOF deck is ~50 MB, which glibc would otherwise map, fault in and zero afresh each time.
class LanczosWorkspace {
 public:
  double* reserve(std::size_t doubles);  // at least that many; contents undefined
  void release() {                       // gives the memory back (a worker with no more windows)
    data_.reset();
    size_ = 0;
    std::vector<double>().swap(scratch);
  }
  std::vector<double> scratch;           // the pencil's block products (ShiftedPencil::M_times)

 private:
  std::unique_ptr<double[]> data_;
  std::size_t size_ = 0;
};

// Guards a run's output against ghosts: Ritz vectors of one run are M-orthonormal in exact
// arithmetic, but near exactly repeated eigenvalues a Lanczos run that lost orthogonality can
// return two copies of one eigenvector, which would let a Sturm count be met by a duplicate
// (measured: 4 identical chains). If the Gram matrix is off the identity by more than 1e-8, the
// span is rebuilt from the Gram matrix's well-conditioned directions only, a Rayleigh–Ritz is
// done on it, and only pairs with a relative residual ‖Kφ − λMφ‖/(‖Kφ‖ + |λ|‖Mφ‖) ≤ 1e-6 are
// kept; the Sturm count then shows what is missing. Returns the number of pairs dropped.
int drop_ghosts(const ShiftedPencil& pencil, Eigenpairs& pairs);

// Eigenpairs nearest the factor's shift. `locked` (n x k, M-orthonormal eigenvectors already
// found, may be empty) is projected out, so a rerun finds the ones a previous run missed
// (repeated or tightly clustered eigenvalues); M·locked is not formed (it would double the
// memory of a large locked set, 238 MB for the 180-span viaduct's cluster): each projection
// multiplies the vector by M instead. Returns the converged pairs only, which may be
// fewer than nev; the caller decides, by Sturm counts, whether anything is missing.
Eigenpairs lanczos_nearest(const ShiftedPencil& pencil, const ShiftedFactor& factor,
                           const LanczosSettings& settings, const Eigen::Ref<const Eigen::MatrixXd>& locked,
                           LanczosWorkspace& workspace);

}  // namespace wvbi::modal::detail
