// Shift-invert subspace iteration on one tight cluster (eigensolver_cluster.hpp).
#include "eigensolver_cluster.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "eigensolver_dense.hpp"
#include "meshio/parallel.hpp"
#include "sturm.hpp"

namespace wvbi::modal::detail {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kMaxRate = 0.05;  // not tried above: the block Lanczos path is better there
constexpr int kMaxIterations = 8;  // Rayleigh–Ritz steps at most
constexpr Index kSolveChunk = 8;   // columns per interleaved solve (ShiftedFactor's widest)
constexpr Index kGramChunk = 8;    // columns per M X, K X product block of the Rayleigh–Ritz
// Columns of one worker's buffer: the Rayleigh–Ritz's [M X_c, K X_c], or a checking pass's
// M X (then C X, solved in place) and K X chunks: 21 MB at 166,000 DOF.
constexpr Index kBufferColumns = std::max(2 * kGramChunk, 2 * kSolveChunk);
// The Gram matrix of a basis whose Ritz vectors are accepted: condition ≤ 1e4 keeps them
// M-orthonormal to ~1e-12. The first basis (random vectors through C twice) can be worse.
constexpr double kMaxGramCondition = 1e4;
// Accepted true relative residual: 10 x the Lanczos tolerance. The Lanczos runs stop at
// ‖C y − θ y‖_M ≤ tolerance |θ| (1e-10 by default), which on the decks of the family leaves
// true residuals up to 5e-9 (the merge's check); 1e-9 asks at least as much of a cluster.
constexpr double kResidualPerTolerance = 10;
constexpr double kFloorBar = 1e-6;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The smallest interval [lo, hi) found by bisection with Sturm counts that holds all e
// eigenvalues of [L, U) (count c0 at L, c0 + e at U), both ends to `tol`.
struct Hull {
  double lo = 0, hi = 0;
  int counts = 0;
};
Hull locate(const ShiftedPencil& pencil, double L, double U, long long c0, long long e,
            double tol) {
  double a_lo = L, a_hi = U;  // the lowest eigenvalue lies in [a_lo, a_hi)
  double b_lo = L, b_hi = U;  // the highest in [b_lo, b_hi)
  Hull h;
  while (h.counts < 64 && (a_hi - a_lo > tol || b_hi - b_lo > tol)) {
    const bool lower = a_hi - a_lo >= b_hi - b_lo;
    const double mid = lower ? 0.5 * (a_lo + a_hi) : 0.5 * (b_lo + b_hi);
    const SturmCount s = sturm_count(pencil, mid);  // σ may be nudged just below mid
    ++h.counts;
    const double x = s.sigma_used;
    if (s.below <= c0) {
      a_lo = std::max(a_lo, x);
      b_lo = std::max(b_lo, x);
    } else {
      a_hi = std::min(a_hi, x);
      if (s.below >= c0 + e)
        b_hi = std::min(b_hi, x);
      else
        b_lo = std::max(b_lo, x);
    }
  }
  h.lo = a_lo;
  h.hi = b_hi;
  return h;
}

// Deterministic uniform(-0.5, 0.5) start vectors, one stream per column (splitmix64), so
// columns can be drawn in parallel and the result is the same for any number of threads.
void random_columns(MatrixXd& X, std::uint64_t seed, int threads) {
  const Index n = X.rows();
  parallel_for(static_cast<std::size_t>(X.cols()), threads, [&](std::size_t c) {
    std::uint64_t state = seed ^ (0x9E3779B97F4A7C15ull * (c + 1));
    double* x = X.col(static_cast<Index>(c)).data();
    for (Index i = 0; i < n; ++i) {
      std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      z ^= z >> 31;
      x[i] = static_cast<double>(z >> 11) * 0x1.0p-53 - 0.5;
    }
  });
}

// One worker's buffers, kept for the whole iteration: n x kBufferColumns doubles, allocated on
// the worker's first use. (Fresh ones per pass, 42 MB each at 166,000 DOF, came back from the
// kernel zeroed every time: page clearing was a quarter of the 180-span viaduct's run.)
struct ChunkScratch {
  std::unique_ptr<double[]> block;
  MatrixXd product;  // e x 2·kGramChunk
  std::vector<double> products, solve;
  Eigen::Map<MatrixXd> slice(Index n, Index first, Index cols) {
    if (first + cols > kBufferColumns)
      throw std::logic_error("eigensolver: cluster buffer slice out of range");
    if (!block) block.reset(new double[static_cast<std::size_t>(n) * kBufferColumns]);
    return Eigen::Map<MatrixXd>(block.get() + first * n, n, cols);
  }
};
using Workspace = std::vector<ChunkScratch>;  // one per thread

// X ← C X, each column scaled to unit length (the cluster's scale 1/|λ − σ| would otherwise
// grow it by orders of magnitude per application). False if a column vanished or overflowed.
bool apply(const ShiftedPencil& pencil, const ShiftedFactor& factor, MatrixXd& X, int threads,
           Workspace& ws) {
  const Index n = X.rows(), e = X.cols();
  const auto chunks = static_cast<std::size_t>((e + kSolveChunk - 1) / kSolveChunk);
  std::vector<char> ok(chunks, 1);
  parallel_for(chunks, threads, [&](std::size_t q, std::size_t worker) {
    const Index c0 = static_cast<Index>(q) * kSolveChunk, w = std::min(kSolveChunk, e - c0);
    ChunkScratch& s = ws[worker];
    auto a = s.slice(n, 0, w);
    pencil.M_times(X.col(c0).data(), n, a.data(), n, static_cast<int>(w), s.products);
    factor.solve_block(a.data(), n, X.col(c0).data(), n, static_cast<int>(w), s.solve);
    for (Index c = c0; c < c0 + w; ++c) {
      const double norm = X.col(c).norm();
      if (!(norm > 0) || !std::isfinite(norm))
        ok[q] = 0;
      else
        X.col(c) /= norm;
    }
  });
  return std::all_of(ok.begin(), ok.end(), [](char v) { return v != 0; });
}

// XᵀMX, and XᵀKX if `GK` is given, by column chunks of [M X_c, K X_c] against the whole X:
// each entry is one product of fixed shape whoever computes it, so the matrices do not depend
// on the threads. Rows c0.. only: both are symmetric, the rows above come from earlier chunks.
void gram_matrices(const ShiftedPencil& pencil, const MatrixXd& X, int threads, Workspace& ws,
                   MatrixXd& GM, MatrixXd* GK) {
  const Index n = X.rows(), e = X.cols();
  const Index per = GK ? 2 : 1;
  GM.resize(e, e);
  if (GK) GK->resize(e, e);
  const auto chunks = static_cast<std::size_t>((e + kGramChunk - 1) / kGramChunk);
  parallel_for(chunks, threads, [&](std::size_t q, std::size_t worker) {
    const Index c0 = static_cast<Index>(q) * kGramChunk, w = std::min(kGramChunk, e - c0);
    ChunkScratch& s = ws[worker];
    auto a = s.slice(n, 0, per * w);
    pencil.M_times(X.col(c0).data(), n, a.data(), n, static_cast<int>(w), s.products);
    if (GK)
      pencil.K_times(X.col(c0).data(), n, a.col(w).data(), n, static_cast<int>(w), s.products);
    s.product.noalias() = X.rightCols(e - c0).transpose() * a;
    GM.block(c0, c0, e - c0, w) = s.product.leftCols(w);
    if (GK) GK->block(c0, c0, e - c0, w) = s.product.rightCols(w);
  });
  GM.triangularView<Eigen::StrictlyUpper>() = GM.transpose();
  if (GK) GK->triangularView<Eigen::StrictlyUpper>() = GK->transpose();
}

// X ← X R⁻¹ with RᵀR = XᵀMX (Cholesky QR in the M inner product), by fixed 512-row blocks:
// the first iterate, random columns through C twice, made well conditioned for what follows at
// half the cost of a Rayleigh–Ritz (whose Ritz pairs would not be accepted there anyway: that
// Gram matrix has a condition of ~1e5). False if XᵀMX is not positive definite.
bool m_orthonormalise(const ShiftedPencil& pencil, MatrixXd& X, int threads, Workspace& ws) {
  MatrixXd GM;
  gram_matrices(pencil, X, threads, ws, GM, nullptr);
  if (!GM.allFinite()) return false;
  const Eigen::LLT<MatrixXd> llt(GM);
  if (llt.info() != Eigen::Success) return false;
  const MatrixXd R = llt.matrixU();
  constexpr Index rows = 512;
  const auto blocks = static_cast<std::size_t>((X.rows() + rows - 1) / rows);
  parallel_for(blocks, threads, [&](std::size_t b) {
    const Index r0 = static_cast<Index>(b) * rows;
    auto block = X.middleRows(r0, std::min(rows, X.rows() - r0));
    R.triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(block);
  });
  return X.allFinite();
}

// Rayleigh–Ritz of (K, M) on span(X): X becomes its Ritz vectors (M-orthonormal), `lambda`
// their values ascending. Returns the condition number of Xᵀ M X (infinite on failure).
double rayleigh_ritz(const ShiftedPencil& pencil, MatrixXd& X, VectorXd& lambda, int threads,
                     Workspace& ws) {
  const Index e = X.cols();
  MatrixXd GM, GK;
  gram_matrices(pencil, X, threads, ws, GM, &GK);
  if (!GM.allFinite() || !GK.allFinite()) return std::numeric_limits<double>::infinity();
  const Eigen::SelfAdjointEigenSolver<MatrixXd> gram(GM, Eigen::EigenvaluesOnly);
  const double smallest = gram.eigenvalues()[0], largest = gram.eigenvalues()[e - 1];
  if (!(smallest > 0)) return std::numeric_limits<double>::infinity();
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> rr(GK, GM);
  if (rr.info() != Eigen::Success || !rr.eigenvectors().allFinite())
    return std::numeric_limits<double>::infinity();
  lambda = rr.eigenvalues();
  multiply_rows_in_place(X, rr.eigenvectors(), threads);
  return largest / smallest;
}

// One application of C to the Ritz vectors, which also checks them: a column with true relative
// residual ‖K x − λ M x‖ / (‖K x‖ + |λ| ‖M x‖) ≤ tol and λ in [lo, hi) is kept as it is if
// `accept`; every other column becomes C x / θ, θ = 1/(λ − σ) (one more step of the iteration).
// (Not the Lanczos measure ‖C x − θ x‖_M: next to a cluster C x is computed with an error along
// the cluster of relative size ε ‖K − σM‖ / |λ − σ|, harmless to the iteration but far above
// any tolerance.) Returns the number kept; `converged` flags them, `worst` is the largest
// relative residual among the elastic columns inside the window.
long long check_and_step(const ShiftedPencil& pencil, const ShiftedFactor& factor, MatrixXd& X,
                         const VectorXd& lambda, const Window& window, double tol, bool accept,
                         int threads, Workspace& ws, std::vector<char>& converged, double& worst) {
  const Index n = X.rows(), e = X.cols();
  converged.assign(static_cast<std::size_t>(e), 0);
  std::vector<double> residual(static_cast<std::size_t>(e), 0.0);
  const double k_scale = pencil.K().diagonal().cwiseAbs().maxCoeff();
  const double rigid_level = 1e-12 * pencil.mean_diagonal_ratio().value_or(0.0);
  const auto chunks = static_cast<std::size_t>((e + kSolveChunk - 1) / kSolveChunk);
  parallel_for(chunks, threads, [&](std::size_t q, std::size_t worker) {
    const Index c0 = static_cast<Index>(q) * kSolveChunk, w = std::min(kSolveChunk, e - c0);
    ChunkScratch& s = ws[worker];
    auto a = s.slice(n, 0, w), k = s.slice(n, kSolveChunk, w);
    pencil.M_times(X.col(c0).data(), n, a.data(), n, static_cast<int>(w), s.products);
    pencil.K_times(X.col(c0).data(), n, k.data(), n, static_cast<int>(w), s.products);
    for (Index c = 0; c < w; ++c) {
      const double l = lambda[c0 + c];
      const double r = (k.col(c) - l * a.col(c)).norm();
      const bool inside = l >= window.lo && l < window.hi;
      // A rigid-body mode (|λ| ≤ 1e-12 mean(K_ii/M_ii), as EigenResult counts them) has
      // K x ≈ 0, which no relative test can judge: it passes at ‖K x − λ M x‖ ≤ 1e-11
      // max K_ii ‖x‖, the bar drop_ghosts sets for the Lanczos runs' rigid-body modes.
      const bool rigid = std::abs(l) <= rigid_level;
      const double res = r / (k.col(c).norm() + std::abs(l) * a.col(c).norm());
      const bool good = rigid ? r <= 1e-11 * k_scale * X.col(c0 + c).norm() : res <= tol;
      residual[static_cast<std::size_t>(c0 + c)] = inside && !rigid ? res : 0.0;
      converged[static_cast<std::size_t>(c0 + c)] = accept && good && inside;
    }
    factor.solve_block(a.data(), n, a.data(), n, static_cast<int>(w), s.solve);  // C x, in place
    for (Index c = 0; c < w; ++c)
      if (!converged[static_cast<std::size_t>(c0 + c)])
        X.col(c0 + c) = a.col(c) * (lambda[c0 + c] - factor.sigma());
  });
  worst = *std::max_element(residual.begin(), residual.end());
  return std::count(converged.begin(), converged.end(), 1);
}

}  // namespace

ClusterPlan plan_cluster(const ShiftedPencil& pencil, const Window& window) {
  ClusterPlan plan;
  plan.planned = true;
  const long long e = window.expected;
  if (e <= 0) return plan;
  // A finite lower end: the window's own, or for a window open below a point with nothing under it.
  const bool open_below = !std::isfinite(window.lo);
  double L = window.lo;
  long long count_lo = 0;
  if (open_below) {
    const double span = std::max(std::abs(window.hi), 1e-300);
    L = std::min(window.sigma, window.hi) - span;
    for (int k = 0;; ++k) {
      ++plan.sturm_counts;
      const SturmCount s = sturm_count(pencil, L);
      if (s.below == 0) {
        L = s.sigma_used;
        break;
      }
      if (k == 3) return plan;
      L -= 4 * span;
    }
  } else {
    ++plan.sturm_counts;
    count_lo = sturm_count(pencil, window.lo).below;
  }
  const double width = window.hi - L;
  const Hull hull = locate(pencil, L, window.hi, count_lo, e, 1e-4 * width);
  plan.sturm_counts += hull.counts;
  plan.hull_lo = hull.lo;
  plan.hull_hi = hull.hi;
  // σ beside the cluster at a distance of its width w: its members' distances to σ lie in
  // [w, 2w). Out-of-window eigenvalues lie below window.lo (none if the window is open below)
  // or at window.hi and above: the rate bound is 2w over the nearer of those distances.
  const double w = plan.width = std::max(hull.hi - hull.lo, 1e-4 * width);
  const auto rate = [&](double sigma) {
    const double below = open_below ? std::numeric_limits<double>::infinity() : sigma - window.lo;
    const double above = window.hi - sigma;
    return (below > 0 && above > 0) ? 2 * w / std::min(below, above)
                                    : std::numeric_limits<double>::infinity();
  };
  const double sigma_below = hull.lo - w, sigma_above = hull.hi + w;
  plan.sigma = rate(sigma_below) <= rate(sigma_above) ? sigma_below : sigma_above;
  plan.rate_bound = rate(plan.sigma);
  plan.tight = plan.rate_bound <= kMaxRate;
  spdlog::debug(
      "eigensolver: window [{}, {}): {} eigenvalues within [{}, {}) ({} Sturm counts); subspace "
      "iteration at σ = {} converges by at least {:.2g} per step{}",
      show_hz(window.lo), show_hz(window.hi), e, show_hz(hull.lo), show_hz(hull.hi),
      plan.sturm_counts, show_hz(plan.sigma), plan.rate_bound,
      plan.tight ? "" : ": not tight enough, not tried");
  return plan;
}

ClusterRun solve_cluster(const ShiftedPencil& pencil, const Window& window, const ClusterPlan& plan,
                         double tolerance, std::uint64_t seed, int threads, MatrixXd& phi,
                         VectorXd& lambda) {
  ClusterRun run;
  run.residual_bar = kResidualPerTolerance * tolerance;
  const long long e = window.expected;
  if (!plan.tight || e <= 0 || phi.cols() != e || lambda.size() != e) return run;
  const auto t0 = std::chrono::steady_clock::now();
  bool nudged = false;
  const std::unique_ptr<ShiftedFactor> factor =
      regular_factor(pencil, plan.sigma, plan.width, nudged);

  Workspace ws(static_cast<std::size_t>(std::max(threads, 1)));
  random_columns(phi, seed, threads);
  std::vector<char> converged;
  long long best = -1;
  int stalled = 0;
  // The residual bar, raised to the rounding floor if the residuals stop falling above it (a
  // deck whose K spans many orders of magnitude: ‖K x − λ M x‖ cannot fall below about
  // ε max|λ_K| ‖x‖); never beyond kFloorBar, the bar every Lanczos pair must pass (drop_ghosts).
  double bar = kResidualPerTolerance * tolerance,
         previous = std::numeric_limits<double>::infinity();
  // Random columns through C twice, M-orthonormalised, once more through C: the first
  // Rayleigh–Ritz then sees the outside content reduced by r³ (until 2026-12-25 06:40 UTC a
  // Rayleigh–Ritz took the place of the orthonormalisation, at twice its cost, and its pairs
  // never passed).
  bool ok = apply(pencil, *factor, phi, threads, ws) && apply(pencil, *factor, phi, threads, ws) &&
            m_orthonormalise(pencil, phi, threads, ws) && apply(pencil, *factor, phi, threads, ws);
  while (ok && run.iterations < kMaxIterations) {
    ++run.iterations;
    const double condition = rayleigh_ritz(pencil, phi, lambda, threads, ws);
    if (!std::isfinite(condition)) {
      ok = false;
      break;
    }
    double worst = 0;
    run.converged = check_and_step(pencil, *factor, phi, lambda, window, bar,
                                   condition <= kMaxGramCondition, threads, ws, converged, worst);
    spdlog::debug(
        "eigensolver: subspace iteration {}: {} of {} converged (Gram condition {:.2g}, largest "
        "residual {:.2g}, {:.3f} s)",
        run.iterations, run.converged, e, condition, worst, seconds_since(t0));
    if (run.converged == e) break;
    if (condition <= kMaxGramCondition && worst > previous / 4 && worst <= kFloorBar &&
        4 * worst > bar) {
      bar = std::min(kFloorBar, 4 * worst);
      run.residual_bar = bar;
      spdlog::debug("eigensolver: residuals stopped falling at {:.2g}: bar raised to {:.2g}", worst,
                    bar);
    }
    // Stalled: neither more pairs converged nor the residuals down by 4x (twice in a row).
    stalled = run.converged > best || worst < previous / 4 ? 0 : stalled + 1;
    previous = worst;
    best = std::max(best, run.converged);
    if (stalled >= 2) break;
  }
  if (!ok) run.converged = 0;
  // The converged pairs to the front, ascending (the Rayleigh–Ritz order), others discarded.
  Index used = 0;
  if (ok)
    for (Index c = 0; c < e; ++c)
      if (converged[static_cast<std::size_t>(c)]) {
        if (used != c) {
          phi.col(used) = phi.col(c);
          lambda[used] = lambda[c];
        }
        ++used;
      }
  run.converged = used;
  spdlog::debug(
      "eigensolver: window [{}, {}) subspace iteration: {} of {} converged after {} Rayleigh–Ritz "
      "step(s) ({:.3f} s)",
      show_hz(window.lo), show_hz(window.hi), run.converged, e, run.iterations, seconds_since(t0));
  return run;
}

}  // namespace wvbi::modal::detail
