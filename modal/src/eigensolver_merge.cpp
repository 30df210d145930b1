#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "meshio/huge_pages.hpp"
#include "meshio/parallel.hpp"
#include "eigensolver_dense.hpp"
#include "eigensolver_window.hpp"

namespace wvbi::modal::detail {

FinalCheck finalize_modes(const ShiftedPencil& pencil, Eigenpairs& modes, int threads) {
  FinalCheck check;
  const Eigen::Index m = modes.lambda.size();
  if (m == 0) return check;
  // Ascending order first (windows are disjoint, but reruns append out of order).
  std::vector<Eigen::Index> order(static_cast<std::size_t>(m));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return modes.lambda[a] < modes.lambda[b]; });
  if (!std::is_sorted(order.begin(), order.end())) {
    Eigen::VectorXd l(m);
    Eigen::MatrixXd p(modes.phi.rows(), m);
    for (Eigen::Index k = 0; k < m; ++k) {
      l[k] = modes.lambda[order[static_cast<std::size_t>(k)]];
      p.col(k) = modes.phi.col(order[static_cast<std::size_t>(k)]);
    }
    modes.lambda = std::move(l);
    modes.phi = std::move(p);
  }
  const SpMat& K = pencil.K();
  const SpMat& M = pencil.M();
  // Peak memory: Φ plus 512 x m rows of scratch per worker (a Rayleigh–Ritz or Löwdin step
  // rotates Φ in place), M Φ and K Φ only by row blocks and then column by column.
  Eigen::MatrixXd G = blocked_quadratic(M, modes.phi, threads);
  const double off = (G - Eigen::MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff();
  if (off > 1e-8) {
    // Windows that met inside a cluster: their vectors are not quite M-orthogonal. A
    // Rayleigh–Ritz on the merged subspace restores orthogonality without losing accuracy.
    Eigen::MatrixXd Kr = blocked_quadratic(K, modes.phi, threads);
    Kr = 0.5 * (Kr + Kr.transpose()).eval();
    G = 0.5 * (G + G.transpose()).eval();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> rr(Kr, G);
    modes.lambda = rr.eigenvalues();
    multiply_rows_in_place(modes.phi, rr.eigenvectors(), threads);
    G = blocked_quadratic(M, modes.phi, threads);
    check.rayleigh_ritz = true;
  } else if (off > 5e-11) {
    // Pairs of neighbouring windows converged to the Lanczos tolerance overlap by about
    // residual / gap, which can exceed the 1e-10 the basis promises. One step of symmetric
    // (Löwdin) orthogonalisation, Φ (I - (G - I) / 2), leaves them off by O(off²); it mixes
    // only vectors that overlap, i.e. nearly equal eigenvalues, so residuals stay as they were.
    const Eigen::MatrixXd E = 0.5 * (G + G.transpose()) - Eigen::MatrixXd::Identity(m, m);
    const Eigen::MatrixXd S = Eigen::MatrixXd::Identity(m, m) - 0.5 * E;
    multiply_rows_in_place(modes.phi, S, threads);
    G = blocked_quadratic(M, modes.phi, threads);
  }
  // Mass normalisation: φᵀMφ = 1 exactly up to rounding (Eq. of the modal mass = 1).
  Eigen::VectorXd scale(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const double s = scale[k] = 1.0 / std::sqrt(G(k, k));
    G.row(k) *= s;
    G.col(k) *= s;
  }
  check.orthonormality_error = (G - Eigen::MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff();
  // Residuals 4 columns at a time (fixed chunks, so each column's arithmetic is the same for any
  // thread count) into per-chunk blocks; M φ of the column before its scaling, then scaled, as
  // the whole-matrix version computed it.
  const double k_scale = K.diagonal().cwiseAbs().maxCoeff();
  const Eigen::Index n = modes.phi.rows();
  constexpr Eigen::Index chunk = 4;  // (4 x 4 n doubles of scratch per worker beside the modes)
  const auto chunks = static_cast<std::size_t>((m + chunk - 1) / chunk);
  std::vector<double> residual(static_cast<std::size_t>(m));
  struct Scratch {
    Eigen::MatrixXd mphi, kphi;
    std::vector<double> products;
  };
  std::vector<Scratch> scratch(parallel_workers(chunks, threads));
  parallel_for(chunks, threads, [&](std::size_t q, std::size_t worker) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(q) * chunk, w = std::min(chunk, m - c0);
    Eigen::MatrixXd& mphi = scratch[worker].mphi;
    Eigen::MatrixXd& kphi = scratch[worker].kphi;
    mphi.resize(n, w);
    kphi.resize(n, w);
    pencil.M_times(modes.phi.col(c0).data(), n, mphi.data(), n, static_cast<int>(w), scratch[worker].products);
    for (Eigen::Index c = 0; c < w; ++c) {
      mphi.col(c) *= scale[c0 + c];
      modes.phi.col(c0 + c) *= scale[c0 + c];
    }
    pencil.K_times(modes.phi.col(c0).data(), n, kphi.data(), n, static_cast<int>(w), scratch[worker].products);
    for (Eigen::Index c = 0; c < w; ++c) {
      const Eigen::Index k = c0 + c;
      const double r = (kphi.col(c) - modes.lambda[k] * mphi.col(c)).norm();
      const double norm = kphi.col(c).norm() + std::abs(modes.lambda[k]) * mphi.col(c).norm();
      // Rigid-body modes have Kφ ≈ 0: judge them against the stiffness scale instead.
      const double floor = 1e-12 * k_scale * modes.phi.col(k).norm();
      residual[static_cast<std::size_t>(k)] = r / std::max(norm, floor);
    }
  });
  for (double r : residual) check.max_relative_residual = std::max(check.max_relative_residual, r);
  return check;
}

}  // namespace wvbi::modal::detail
