#pragma once
// Generalised symmetric eigenproblem K φ = ω² M φ by shift-invert Lanczos (Spectra) on a
// CHOLMOD factorisation of K − σM, with a Sturm-sequence proof of completeness.
//
// What is asked (docs/formats.md, "wvbi modal"):
//   num_modes only            the N lowest modes;
//   fmax_hz (± shift_hz)      every mode with f < fmax, the count proved by Sturm;
//   fmax_hz + num_modes       every mode below fmax, but at most the N lowest (the Abaqus
//                             *FREQUENCY convention); EigenResult says when the cap cut;
//   shift_hz + num_modes      the N modes nearest the shift frequency.
// A negative shift_hz means σ = −(2π|shift|)², below the rigid-body modes of a free model.
// K must be symmetric positive semi-definite, M symmetric positive semi-definite (massless
// rotations are fine): M-orthonormality and mass normalisation are done in the M inner product.
// K and M must not share a null vector (a motion with neither stiffness nor mass makes the
// pencil singular); that case is refused with std::invalid_argument naming it.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <optional>
#include <string>
#include <vector>

namespace wvbi::modal {

using SpMat = Eigen::SparseMatrix<double>;

struct EigenOptions {
  std::optional<double> fmax_hz;   // all modes with f < fmax (proved by Sturm count)
  std::optional<int> num_modes;    // the lowest N modes (alone), or a cap together with fmax
  std::optional<double> shift_hz;  // where to centre the spectrum; default: below the lowest
  int threads = 1;                 // results must not depend on it
  // Lanczos stops a Ritz pair at ‖Cy − θy‖_M ≤ tolerance·|θ| (C = (K − σM)⁻¹M): the eigenvalue is
  // then accurate to about tolerance² relative to its gap, the shape to about tolerance.
  double tolerance = 1e-10;
  // Spectrum slicing: the wanted part of the spectrum is cut into windows of about this many
  // modes, each solved with its own shift (2 windows run at once with threads = 2). 0: automatic.
  int modes_per_slice = 0;
  // Lanczos: the own M-inner-product Lanczos with spectrum slicing (fast, the default).
  // Spectra: Spectra::SymGEigsShiftSolver at one shift on the same CHOLMOD factor, checked by
  // the same Sturm counts: an independent reference (about 4x slower on the bench deck; docs/eigensolver.md).
  // modes_per_slice is ignored and threads do not speed it up.
  enum class Backend { Lanczos, Spectra };
  Backend backend = Backend::Lanczos;
};

struct EigenTimings {
  double factorisation_s = 0;  // ordering + numeric LDLᵀ factorisations used by Lanczos
  double lanczos_s = 0;        // Lanczos iterations incl. the solves, + final M-orthonormalisation
  double sturm_s = 0;          // factorisations used only for Sturm counts
  double merge_s = 0;          // final M-orthonormalisation and residual check (in lanczos_s)
};

struct EigenResult {
  Eigen::VectorXd omega2;   // ascending, rad^2/s^2
  Eigen::MatrixXd phi;      // r x m, mass-normalised: φᵀ M φ = I
  // Number of eigenvalues below (2π fmax)² by the inertia of LDLᵀ(K − (2π fmax)² M); -1 if no
  // fmax was asked for. The solver never returns fewer modes below fmax than this.
  long long sturm_count = -1;
  EigenTimings timings;

  // How many of the returned modes lie below fmax (== sturm_count unless capped by num_modes).
  long long found_below_fmax = -1;
  bool capped_by_num_modes = false;
  // The proof for the returned set: the number of eigenvalues in [sturm_lower, sturm_upper)
  // counted by inertia equals the number returned there (bounds in rad^2/s^2).
  double sturm_lower = 0, sturm_upper = 0;
  long long sturm_window_count = 0;
  // Quality: max |φᵢᵀMφⱼ − δᵢⱼ| and max ‖Kφ − ω²Mφ‖ / ‖Kφ‖ over the returned modes.
  double orthonormality_error = 0;
  double max_relative_residual = 0;
  // Number of Sturm factorisations that met a pivot within rounding of zero (σ on an
  // eigenvalue); each was repeated at a nudged shift. Reported, never hidden.
  int near_singular_shifts = 0;
  int slices = 0;                   // shifts (windows) the spectrum was cut into
  long long lanczos_restarts = 0;   // summed over windows and reruns
  long long operator_applications = 0;
  int reruns = 0;                   // runs beyond each window's first single-vector run
  int block_runs = 0;               // block Lanczos runs on windows a single-vector run left short
  int max_block_size = 0;           // the largest block size they used
  int new_shifts = 0;               // sub-windows with their own shift inside such windows
  int cluster_windows = 0;          // windows of a tight cluster resolved whole by subspace iteration
  int cluster_iterations = 0;       // their Rayleigh–Ritz steps (also counted when it fell short)
  int cluster_fallbacks = 0;        // tight windows it left short, completed by block Lanczos runs
  // Returned modes with |ω²| ≤ 1e-12 · mean(K_ii/M_ii): rigid-body modes or mechanisms (which
  // ones, and where, is modal::diagnose_zero_modes's job: it knows the nodes).
  int rigid_body_modes = 0;
  std::vector<std::string> notes;   // human-readable remarks on the above
};

EigenResult solve_eigenproblem(const SpMat& K, const SpMat& M, const EigenOptions& options);

// Number of eigenvalues of (K, M) strictly below sigma (rad^2/s^2): the negative pivots of an
// LDLᵀ factorisation of K − σM (Sylvester's law of inertia).
long long count_eigenvalues_below(const SpMat& K, const SpMat& M, double sigma);

// σ = (2πf)² for f ≥ 0, −(2πf)² for f < 0 (the sign convention of shift_hz).
double hz_to_lambda(double f_hz);

}  // namespace wvbi::modal
