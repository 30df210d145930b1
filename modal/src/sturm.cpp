#include "sturm.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "modal/eigensolver.hpp"

namespace wvbi::modal {

namespace detail {

bool inertia_count(const ShiftedFactor& factor, long long& below) {
  if (factor.inertia().zero > 0) return false;
  below = factor.inertia().negative;
  return true;
}

namespace {

// The mean diagonal ratio K_ii / M_ii over DOFs carrying both (the middle of the spectrum), or 1
// where M has no positive diagonal.
double mean_diagonal_ratio(const ShiftedPencil& pencil) { return pencil.mean_diagonal_ratio().value_or(1.0); }

}  // namespace

void reject_singular_pencil(const ShiftedPencil& pencil) {
  // K + sM is positive semi-definite, and singular exactly when Kz = 0 and Mz = 0 for some z:
  // its LDLᵀ then shows a pivot at rounding level (or one of either sign made by rounding).
  const ShiftedFactor factor(pencil, -mean_diagonal_ratio(pencil), false);
  const long long suspect = factor.inertia().zero + factor.inertia().negative;
  if (suspect == 0) return;
  throw std::invalid_argument(fmt::format(
      "eigensolver: K and M share a null space (about {} vector(s)): a motion with neither "
      "stiffness nor mass, e.g. the free torsion of a free-free model whose rotations are "
      "massless, so K − σM is singular for every σ and no eigenvalue is defined for it; give "
      "those DOFs mass (rotary or polar inertia) or restrain them",
      suspect));
}

SturmCount sturm_count(const ShiftedPencil& pencil, double sigma) {
  // Scale of "rounding" for σ = 0 (free models): the mean diagonal ratio K/M.
  double scale = std::abs(sigma);
  if (scale == 0) scale = mean_diagonal_ratio(pencil);
  for (double nudge : {0.0, 1e-9, 1e-7, 1e-5}) {
    const double s = sigma - nudge * scale;
    const ShiftedFactor factor(pencil, s, false);
    long long below = 0;
    if (inertia_count(factor, below)) return {below, s, nudge != 0.0};
  }
  // σ at (or within rounding of) zero next to rigid-body modes: their pivots are rounding
  // noise of size ε·K_jj, which a relative move of a tiny σ cannot leave. Move down in units
  // of the spectrum's scale instead (still far below any elastic mode of a real structure).
  const double spectrum = mean_diagonal_ratio(pencil);
  if (std::abs(sigma) < 1e-6 * spectrum)
    for (double nudge : {1e-9, 1e-8, 1e-7}) {
      const double s = sigma - nudge * spectrum;
      const ShiftedFactor factor(pencil, s, false);
      long long below = 0;
      if (inertia_count(factor, below)) return {below, s, true};
    }
  reject_singular_pencil(pencil);
  throw std::runtime_error(fmt::format(
      "eigensolver: the Sturm count at σ = {:.9g} rad²/s² meets a zero pivot even after moving "
      "σ by 1e-5 relative: K − σM is singular there beyond rounding (check the constraints)",
      sigma));
}

}  // namespace detail

long long count_eigenvalues_below(const SpMat& K, const SpMat& M, double sigma) {
  const detail::ShiftedPencil pencil(K, M);
  return detail::sturm_count(pencil, sigma).below;
}

double hz_to_lambda(double f_hz) {
  const double w = 2.0 * M_PI * f_hz;
  return f_hz >= 0 ? w * w : -w * w;
}

}  // namespace wvbi::modal
