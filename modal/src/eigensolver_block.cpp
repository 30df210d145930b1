// Shift-invert block Lanczos with full reorthogonalisation (eigensolver_block.hpp).
#include "eigensolver_block.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "meshio/huge_pages.hpp"

namespace wvbi::modal::detail {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

}  // namespace

Eigenpairs block_lanczos(const ShiftedPencil& pencil, const ShiftedFactor& factor, const BlockSettings& settings,
                         const Eigen::Ref<const MatrixXd>& locked, LanczosWorkspace& workspace) {
  const Index n = pencil.size();
  std::vector<double>& scratch = workspace.scratch;
  // M X for a vector or a block (column-major, n rows) into Y, sized by the caller.
  const auto M_times = [&](const auto& X, auto& Y) {
    pencil.M_times(X.data(), n, Y.data(), n, static_cast<int>(X.cols()), scratch);
  };
  const Index free_dim = n - locked.cols();
  Eigenpairs out;
  if (free_dim < 1 || settings.needed_in_window < 1) return out;
  const Index b = std::clamp<Index>(settings.block, 1, free_dim);
  Index m_max = settings.max_basis > 0 ? settings.max_basis : 8 * b;
  m_max = std::min(std::max(m_max, 2 * b), free_dim);
  // V holds the basis (at most m_max columns) and the next block; the memory bound of a run is
  // n x (m_max + b) doubles, in the calling thread's reused workspace.
  const Index cap = m_max + b;
  Eigen::Map<MatrixXd> V(workspace.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(cap)), n, cap);
  MatrixXd T = MatrixXd::Zero(cap, cap);  // Vᵀ M C V, block tridiagonal up to rounding
  // Two n x b work blocks: the solve runs in place (M V_j into W, then W = C W), and the start
  // block is drawn straight into W. (Until 2026-12-25 MQ, the deflation's M X and the start's
  // R and M R were four more: 96 MB at 166,000 DOF and b = 18.)
  MatrixXd W(n, b), MW(n, b), H, H2, Bmat(b, b);
  VectorXd w(n), mw(n), h, h2, ref(b);
  std::mt19937_64 rng(settings.seed);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);

  // The locked eigenvectors out of X (CGS2 in the M inner product). M X rather than a stored
  // M·locked: one sparse product per pass instead of a second copy of the locked set.
  MatrixXd MX, coef_locked;
  const auto deflate = [&](auto&& X) {
    if (locked.cols() == 0) return;
    for (int pass = 0; pass < 2; ++pass) {
      MX.resize(n, X.cols());
      M_times(X, MX);
      coef_locked.noalias() = locked.transpose() * MX;
      X.noalias() -= locked * coef_locked;
    }
  };
  // A random vector through C (so in the range of C: no component along M's null space).
  const auto fresh = [&](VectorXd& v) {
    VectorXd r(n);
    for (Index i = 0; i < n; ++i) r[i] = uniform(rng);
    VectorXd mr(n);
    M_times(r, mr);
    factor.solve(mr.data(), v.data());
    ++out.operator_applications;
    deflate(v);
  };
  // v against basis columns [from, upto), twice (classical Gram–Schmidt is as stable as the
  // modified one when repeated); returns the coefficients summed in `coef`.
  const auto orthogonalise = [&](VectorXd& v, Index from, Index upto, VectorXd& coef) {
    coef.setZero(upto - from);
    if (upto == from) return;
    for (int pass = 0; pass < 2; ++pass) {
      M_times(v, mw);
      h.noalias() = V.middleCols(from, upto - from).transpose() * mw;
      v.noalias() -= V.middleCols(from, upto - from) * h;
      coef += h;
    }
  };
  // The columns of W (already M-orthogonal to V[:, :k] and the locked set) M-orthonormalised
  // among themselves into V[:, k:k+b], W = Q Bmat with Bmat upper triangular. A column that
  // vanishes (the block Krylov space lost rank: an invariant subspace, or dependent directions)
  // is replaced by a fresh random vector orthogonal to everything, with a zero on Bmat's
  // diagonal, so the block keeps its size and the recurrence stays exact.
  // W is already M-orthogonal to V[:, :k] (two block passes), so each column is orthogonalised
  // against the block's earlier columns only (intra-block CGS2: O(n b²) per block instead of
  // O(n k b)); only a column that lost more than half its norm there, whose rounding error
  // relative to V[:, :k] grew by as much, is passed against the whole basis once more.
  const auto close_block = [&](Index k) {
    Bmat.setZero();
    for (Index c = 0; c < b; ++c) {
      w = W.col(c);
      M_times(w, mw);
      const double before = std::sqrt(std::max(w.dot(mw), 0.0));
      VectorXd coef, extra;
      orthogonalise(w, k, k + c, coef);
      Bmat.col(c).head(c) = coef;
      M_times(w, mw);
      double norm = std::sqrt(std::max(w.dot(mw), 0.0));
      if (norm < 0.5 * before && norm > 1e-10 * ref[c]) {
        orthogonalise(w, 0, k + c, extra);
        Bmat.col(c).head(c) += extra.tail(c);
        M_times(w, mw);
        norm = std::sqrt(std::max(w.dot(mw), 0.0));
      }
      if (norm > 1e-10 * ref[c] && norm > 0) {
        V.col(k + c) = w / norm;
        Bmat(c, c) = norm;
        continue;
      }
      for (int attempt = 0; attempt < 3; ++attempt) {
        fresh(w);
        orthogonalise(w, 0, k + c, coef);
        M_times(w, mw);
        const double fn = std::sqrt(std::max(w.dot(mw), 0.0));
        if (fn > 0) {
          V.col(k + c) = w / fn;
          break;
        }
      }
    }
  };

  // Start block: random vectors through C, M-orthonormal.
  {
    for (Index c = 0; c < b; ++c)
      for (Index i = 0; i < n; ++i) W(i, c) = uniform(rng);
    M_times(W, MW);
    factor.solve_block(MW.data(), n, W.data(), n, static_cast<int>(b));
    out.operator_applications += b;
    deflate(W);
    MX.resize(0, 0);  // the block's deflation scratch; later deflations are of single vectors
    ref.setConstant(1.0);
    M_times(W, MW);
    for (Index c = 0; c < b; ++c) ref[c] = std::sqrt(std::max(W.col(c).dot(MW.col(c)), 0.0));
    close_block(0);
  }

  Eigen::SelfAdjointEigenSolver<MatrixXd> rr;
  std::vector<Index> keep;
  Index k = b;  // basis columns; the current block is V[:, k-b:k]
  for (;;) {
    pencil.M_times(V.col(k - b).data(), n, W.data(), n, static_cast<int>(b), scratch);
    factor.solve_block(W.data(), n, W.data(), n, static_cast<int>(b));  // in place
    out.operator_applications += b;
    M_times(W, MW);
    for (Index c = 0; c < b; ++c) ref[c] = std::sqrt(std::max(W.col(c).dot(MW.col(c)), 0.0));
    // Full reorthogonalisation against the whole basis and the locked set together, as block
    // classical Gram–Schmidt passes (GEMM) over their union: at least two, more while a pass
    // still cancels much of a column (DGKS test, η = 1/√2, per column). Inside a tight cluster
    // C = (K − σM)⁻¹M amplifies directions already in the basis by up to 1e8, so the new block
    // is mostly cancelled and two passes leave it visibly non-orthogonal; close_block() relies
    // on this. (The locked set used to get two passes of its own before every basis pass: with
    // the 180-span viaduct's 179 locked vectors that was most of a block step.)
    H.setZero(k, b);
    VectorXd last = ref, now(b);
    for (int pass = 0; pass < 5; ++pass) {  // MW = M W on entry to every pass
      H2.noalias() = V.leftCols(k).transpose() * MW;
      if (locked.cols() > 0) {
        coef_locked.noalias() = locked.transpose() * MW;
        W.noalias() -= locked * coef_locked;
      }
      W.noalias() -= V.leftCols(k) * H2;
      H += H2;
      M_times(W, MW);
      for (Index c = 0; c < b; ++c) now[c] = std::sqrt(std::max(W.col(c).dot(MW.col(c)), 0.0));
      const bool kept = (now.array() >= std::sqrt(0.5) * last.array()).all();
      last = now;
      if (pass >= 1 && kept) break;
    }
    T.block(0, k - b, k, b) = H;
    close_block(k);
    T.block(k, k - b, b, b) = Bmat;

    // Rayleigh–Ritz on the k-dimensional basis. Ritz pair (θ, s): ‖C y − θ y‖_M = ‖Bmat s_last‖
    // with s_last the last b entries of s (Q_{j+1} is M-orthonormal).
    const MatrixXd Tk = 0.5 * (T.topLeftCorner(k, k) + T.topLeftCorner(k, k).transpose());
    rr.compute(Tk);
    keep.clear();
    for (Index i = 0; i < k; ++i) {
      const double theta = rr.eigenvalues()[i];
      if (theta == 0) continue;
      const double lambda = factor.sigma() + 1.0 / theta;
      if (!(lambda >= settings.window_lo && lambda < settings.window_hi)) continue;
      const double res = (Bmat * rr.eigenvectors().col(i).tail(b)).norm();
      if (res <= settings.tolerance * std::abs(theta) || k >= free_dim) keep.push_back(i);
    }
    if (static_cast<long long>(keep.size()) >= settings.needed_in_window || k + b > m_max || k >= free_dim) break;
    k += b;
  }
  std::sort(keep.begin(), keep.end(), [&](Index a, Index c) {
    return factor.sigma() + 1.0 / rr.eigenvalues()[a] < factor.sigma() + 1.0 / rr.eigenvalues()[c];
  });
  const auto m = static_cast<Index>(keep.size());
  MatrixXd S(k, m);
  out.lambda.resize(m);
  for (Index c = 0; c < m; ++c) {
    S.col(c) = rr.eigenvectors().col(keep[static_cast<std::size_t>(c)]);
    out.lambda[c] = factor.sigma() + 1.0 / rr.eigenvalues()[keep[static_cast<std::size_t>(c)]];
  }
  W.resize(0, 0);  // the run's output and its checks come next: not beside the work blocks
  MW.resize(0, 0);
  out.phi.resize(n, m);
  advise_huge_pages(out.phi);
  out.phi.noalias() = V.leftCols(k) * S;
  drop_ghosts(pencil, out);
  return out;
}

}  // namespace wvbi::modal::detail
