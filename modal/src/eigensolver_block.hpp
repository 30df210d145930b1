#pragma once
// Shift-invert block Lanczos in the M inner product (private to modal/), after Grimes, Lewis
// and Simon, "A shifted block Lanczos algorithm for solving sparse symmetric generalized
// eigenproblems", SIAM J. Matrix Anal. Appl. 15 (1994) 228-272: a block of b vectors per step,
// so that an eigenvalue of multiplicity ≤ b is seen in full by one Krylov space (a single-vector
// Krylov space holds exactly one vector of every eigenspace, whatever its multiplicity).
//
// Used by solve_window() once a single-vector run has fallen short of a window's Sturm count:
// with the pairs found so far locked (projected out), the block size is the deficit d, which
// bounds the multiplicity of anything still missing in the window, so the block run resolves
// it by construction (in exact arithmetic; in floating point the Sturm count still checks it).

#include <Eigen/Core>
#include <cstdint>
#include <limits>

#include "eigensolver_lanczos.hpp"

namespace wvbi::modal::detail {

struct BlockSettings {
  int block = 2;            // vectors per block step (≥ the multiplicity to resolve)
  int max_basis = 0;        // Krylov basis columns at most (the memory bound); 0: from block
  double tolerance = 1e-10; // relative residual ‖C y − θ y‖_M / |θ|, C = (K − σM)⁻¹ M
  std::uint64_t seed = 1;   // start block (deterministic)
  // The run stops as soon as `needed_in_window` converged pairs lie in [window_lo, window_hi).
  double window_lo = -std::numeric_limits<double>::infinity();
  double window_hi = std::numeric_limits<double>::infinity();
  long long needed_in_window = 1;
};

// The converged eigenpairs of (K, M) in the window, ascending, M-orthonormal and M-orthogonal to
// `locked` (n x k, M-orthonormal, projected out of the operator). May return fewer than needed
// if the basis bound is reached first; the caller decides by Sturm counts.
Eigenpairs block_lanczos(const ShiftedPencil& pencil, const ShiftedFactor& factor, const BlockSettings& settings,
                         const Eigen::Ref<const Eigen::MatrixXd>& locked, LanczosWorkspace& workspace);

}  // namespace wvbi::modal::detail
