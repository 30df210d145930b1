#include "eigensolver_lanczos.hpp"
#include "meshio/huge_pages.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

namespace wvbi::modal::detail {

namespace {

// Removes from u its M-components along the columns of X: two passes of classical
// Gram–Schmidt, which is as stable as modified G–S and runs as GEMV. M u is formed per pass
// (`mu` is workspace) instead of keeping M X, which would double the memory of X.
void cgs2(const Eigen::Ref<const Eigen::MatrixXd>& X, const ShiftedPencil& pencil, Eigen::VectorXd& u,
          Eigen::VectorXd& mu, Eigen::VectorXd& h, std::vector<double>& scratch) {
  if (X.cols() == 0) return;
  for (int pass = 0; pass < 2; ++pass) {
    pencil.M_times(u.data(), u.size(), mu.data(), mu.size(), 1, scratch);
    h.noalias() = X.transpose() * mu;
    u.noalias() -= X * h;
  }
}

// G = Xᵀ Y for n x m blocks: dot products for a few columns (Eigen's GEMM spends more on
// packing than on arithmetic when m is small: 0.5 ms for 10 x 10 at 16,000 rows).
void cross(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::MatrixXd>& Y,
           Eigen::Ref<Eigen::MatrixXd> G) {
  if (X.cols() > 24) {
    G.noalias() = X.transpose() * Y;
    return;
  }
  for (Eigen::Index b = 0; b < Y.cols(); ++b)
    for (Eigen::Index a = 0; a < X.cols(); ++a) G(a, b) = X.col(a).dot(Y.col(b));
}

}  // namespace

int drop_ghosts(const ShiftedPencil& pencil, Eigenpairs& pairs) {
  const Eigen::Index m = pairs.lambda.size();
  if (m == 0) return 0;
  const Eigen::Index n = pairs.phi.rows();
  // M Φ and K Φ a few columns at a time: no n x m temporaries (27 MB each for the 180-span
  // viaduct's block runs), and nothing kept after the check (it would add to the peak beside
  // the Krylov bases).
  constexpr Eigen::Index chunk = 8;
  struct {
    Eigen::MatrixXd mx, kx;
    std::vector<double> scratch;
  } ws;
  ws.mx.resize(n, std::min(m, chunk));
  ws.kx.resize(n, std::min(m, chunk));
  Eigen::MatrixXd G(m, m);
  for (Eigen::Index c0 = 0; c0 < m; c0 += chunk) {
    const Eigen::Index w = std::min(chunk, m - c0);
    pencil.M_times(pairs.phi.col(c0).data(), n, ws.mx.data(), n, static_cast<int>(w), ws.scratch);
    cross(pairs.phi, ws.mx.leftCols(w), G.middleCols(c0, w));
  }
  G = 0.5 * (G + G.transpose()).eval();
  // Rigid-body modes (Kφ ≈ 0, λ ≈ 0) are judged against the stiffness scale: rounding makes
  // ‖Kφ‖ about ε·max K_ii·‖φ‖ there, which no relative test can pass.
  const double k_scale = pencil.K().diagonal().cwiseAbs().maxCoeff();
  const auto good_residual = [&](double res, double norm, double phi_norm) {
    return res <= std::max(1e-6 * norm, 1e-11 * k_scale * phi_norm);
  };
  // Which of the columns of Y (λ given) have a good true residual.
  const auto good_pairs = [&](const Eigen::MatrixXd& Y, const Eigen::VectorXd& lambda) {
    std::vector<Eigen::Index> keep;
    for (Eigen::Index c0 = 0; c0 < Y.cols(); c0 += chunk) {
      const Eigen::Index w = std::min(chunk, Y.cols() - c0);
      pencil.M_times(Y.col(c0).data(), n, ws.mx.data(), n, static_cast<int>(w), ws.scratch);
      pencil.K_times(Y.col(c0).data(), n, ws.kx.data(), n, static_cast<int>(w), ws.scratch);
      for (Eigen::Index c = 0; c < w; ++c) {
        const double l = lambda[c0 + c];
        const double res = (ws.kx.col(c) - l * ws.mx.col(c)).norm();
        if (good_residual(res, ws.kx.col(c).norm() + std::abs(l) * ws.mx.col(c).norm(), Y.col(c0 + c).norm()))
          keep.push_back(c0 + c);
      }
    }
    return keep;
  };
  if ((G - Eigen::MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff() <= 1e-8) {
    // An orthonormal set: check each pair's true residual (a run whose basis lost
    // orthogonality can also report a mixture of two eigenvectors as converged).
    const std::vector<Eigen::Index> keep = good_pairs(pairs.phi, pairs.lambda);
    if (static_cast<Eigen::Index>(keep.size()) == m) return 0;
    Eigenpairs out;
    out.lambda.resize(static_cast<Eigen::Index>(keep.size()));
    out.phi.resize(pairs.phi.rows(), static_cast<Eigen::Index>(keep.size()));
    for (std::size_t c = 0; c < keep.size(); ++c) {
      out.lambda[static_cast<Eigen::Index>(c)] = pairs.lambda[keep[c]];
      out.phi.col(static_cast<Eigen::Index>(c)) = pairs.phi.col(keep[c]);
    }
    out.operator_applications = pairs.operator_applications;
    out.restarts = pairs.restarts;
    const int dropped = static_cast<int>(m - out.lambda.size());
    pairs = std::move(out);
    return dropped;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> g(G);
  std::vector<Eigen::Index> good;
  for (Eigen::Index i = 0; i < m; ++i)
    if (g.eigenvalues()[i] > 0.5) good.push_back(i);
  Eigen::MatrixXd U(m, static_cast<Eigen::Index>(good.size()));
  for (std::size_t c = 0; c < good.size(); ++c)
    U.col(static_cast<Eigen::Index>(c)) = g.eigenvectors().col(good[c]) / std::sqrt(g.eigenvalues()[good[c]]);
  const Eigen::MatrixXd Q = pairs.phi * U;  // M-orthonormal basis of the well-conditioned span
  Eigen::MatrixXd KQ(n, Q.cols());
  pencil.K_times(Q.data(), n, KQ.data(), n, static_cast<int>(Q.cols()), ws.scratch);
  Eigen::MatrixXd Kr = Q.transpose() * KQ;
  Kr = 0.5 * (Kr + Kr.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> rr(Kr);
  const Eigen::MatrixXd Y = Q * rr.eigenvectors();
  const std::vector<Eigen::Index> keep = good_pairs(Y, rr.eigenvalues());
  Eigenpairs out;
  out.lambda.resize(static_cast<Eigen::Index>(keep.size()));
  out.phi.resize(pairs.phi.rows(), static_cast<Eigen::Index>(keep.size()));
  for (std::size_t c = 0; c < keep.size(); ++c) {
    out.lambda[static_cast<Eigen::Index>(c)] = rr.eigenvalues()[keep[c]];
    out.phi.col(static_cast<Eigen::Index>(c)) = Y.col(keep[c]);
  }
  out.operator_applications = pairs.operator_applications;
  out.restarts = pairs.restarts;
  const int dropped = static_cast<int>(m - out.lambda.size());
  pairs = std::move(out);
  return dropped;
}

double* LanczosWorkspace::reserve(std::size_t doubles) {
  if (doubles > size_) {
    data_.reset();  // the old one first: the peak is one basis, not two
    data_.reset(new double[doubles]);
    size_ = doubles;
    advise_huge_pages(data_.get(), doubles * sizeof(double));
  }
  return data_.get();
}

Eigenpairs lanczos_nearest(const ShiftedPencil& pencil, const ShiftedFactor& factor,
                           const LanczosSettings& settings, const Eigen::Ref<const Eigen::MatrixXd>& locked,
                           LanczosWorkspace& workspace) {
  const Eigen::Index n = pencil.size();
  std::vector<double>& scratch = workspace.scratch;
  const auto M_times = [&](const Eigen::VectorXd& x, Eigen::VectorXd& y) {
    pencil.M_times(x.data(), n, y.data(), n, 1, scratch);
  };
  const Eigen::Index free_dim = n - locked.cols();
  const Eigen::Index nev = std::min<Eigen::Index>(settings.nev, free_dim - 1);
  Eigenpairs out;
  if (nev < 1) return out;
  Eigen::Index m = settings.max_steps > 0 ? settings.max_steps : 3 * nev + 10;
  m = std::min(std::max(m, nev + 2), free_dim);

  // The Lanczos basis, uninitialised (no memset), in the thread's reused workspace on
  // transparent huge pages: on the reference VM each 4 KiB page fault costs ~17 µs. M·V is
  // not kept: one more sparse product per step costs about what streaming M·V through the
  // Gram–Schmidt pass would, and halves the memory (the 166,000-DOF deck).
  const std::size_t need = static_cast<std::size_t>(n) * static_cast<std::size_t>(m + 1);
  Eigen::Map<Eigen::MatrixXd> V(workspace.reserve(need), n, m + 1);
  Eigen::VectorXd alpha(m), beta(m);
  Eigen::VectorXd u(n), mu(n), mv(n), h, hl;  // mv = M v_j

  // Start: a fixed-seed random vector mapped into the range of C (which removes the null space
  // of a singular M), M-orthogonal to the locked vectors.
  {
    std::mt19937_64 rng(settings.seed);
    std::uniform_real_distribution<double> uniform(-0.5, 0.5);
    Eigen::VectorXd r(n);
    for (Eigen::Index i = 0; i < n; ++i) r[i] = uniform(rng);
    M_times(r, mu);
    factor.solve(mu.data(), u.data());
    ++out.operator_applications;
    cgs2(locked, pencil, u, mu, hl, scratch);
    M_times(u, mu);
    const double b = std::sqrt(std::max(u.dot(mu), 0.0));
    if (!(b > 0)) return out;
    V.col(0) = u / b;
    mv = mu / b;
  }

  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tri;
  Eigen::Index steps = 0;
  bool converged = false;
  std::vector<Eigen::Index> wanted;  // Ritz indices returned, chosen at the last check
  auto check = [&](Eigen::Index k, double beta_k) {
    tri.computeFromTridiagonal(alpha.head(k), beta.head(k - 1), Eigen::ComputeEigenvectors);
    const Eigen::VectorXd& theta = tri.eigenvalues();
    std::vector<Eigen::Index> order(static_cast<std::size_t>(k));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
      return std::abs(theta[a]) > std::abs(theta[b]);
    });
    wanted.clear();
    long long in_window = 0;
    bool all_top = true;
    const Eigen::Index top = std::min<Eigen::Index>(nev, k);
    for (Eigen::Index r = 0; r < k; ++r) {
      const Eigen::Index i = order[static_cast<std::size_t>(r)];
      const double res = std::abs(beta_k * tri.eigenvectors()(k - 1, i));
      const bool ok = res <= settings.tolerance * std::abs(theta[i]);
      if (r < top && !ok) all_top = false;
      if (ok) {
        const double lambda = factor.sigma() + 1.0 / theta[i];
        if (r < top) wanted.push_back(i);
        if (lambda >= settings.window_lo && lambda < settings.window_hi) ++in_window;
      }
    }
    if (settings.needed_in_window >= 0 && in_window >= settings.needed_in_window) {
      // Return every converged pair in the window (and any converged top ones).
      wanted.clear();
      for (Eigen::Index r = 0; r < k; ++r) {
        const Eigen::Index i = order[static_cast<std::size_t>(r)];
        const double res = std::abs(beta_k * tri.eigenvectors()(k - 1, i));
        if (res <= settings.tolerance * std::abs(theta[i])) wanted.push_back(i);
      }
      return true;
    }
    return all_top && k >= top;
  };

  for (Eigen::Index j = 0; j < m; ++j) {
    // u = C v_j = (K − σM)⁻¹ M v_j, then full M-orthogonalisation against V and the locked set.
    factor.solve(mv.data(), u.data());
    ++out.operator_applications;
    cgs2(locked, pencil, u, mu, hl, scratch);
    // Three-term recurrence first, then one full Gram–Schmidt pass against all of V, repeated
    // only if it cancelled much (Daniel–Gragg–Kaufman–Stewart test with η = 1/√2): the full
    // pass then only removes rounding-level loss of orthogonality, and one pass suffices.
    double a = mv.dot(u);
    if (j > 0)
      u.noalias() -= a * V.col(j) + beta[j - 1] * V.col(j - 1);
    else
      u.noalias() -= a * V.col(j);
    double b = 0;
    for (int pass = 0; pass < 3; ++pass) {
      M_times(u, mu);
      h.noalias() = V.leftCols(j + 1).transpose() * mu;
      u.noalias() -= V.leftCols(j + 1) * h;
      a += h[j];
      M_times(u, mu);
      b = std::sqrt(std::max(u.dot(mu), 0.0));
      if (b * b >= h.squaredNorm()) break;  // b ≥ η·sqrt(b² + ‖h‖²)
    }
    alpha[j] = a;
    beta[j] = b;
    steps = j + 1;
    const bool last = (j + 1 == m);
    const bool breakdown = !(b > 1e-13 * std::abs(alpha[j]));
    const bool due = steps >= std::min<Eigen::Index>(nev, m) && ((steps - nev) % 4 == 0 || last);
    if (due || breakdown) {
      if (check(steps, breakdown ? 0.0 : b)) {
        converged = true;
        break;
      }
    }
    if (breakdown) break;  // invariant subspace: every Ritz pair of it is exact
    V.col(j + 1) = u / b;
    mv = mu / b;
  }
  if (!converged) check(steps, beta[steps - 1]);
  std::sort(wanted.begin(), wanted.end(), [&](Eigen::Index a, Eigen::Index b) {
    return factor.sigma() + 1.0 / tri.eigenvalues()[a] < factor.sigma() + 1.0 / tri.eigenvalues()[b];
  });
  const auto k = static_cast<Eigen::Index>(wanted.size());
  Eigen::MatrixXd S(steps, k);
  out.lambda.resize(k);
  for (Eigen::Index c = 0; c < k; ++c) {
    const Eigen::Index i = wanted[static_cast<std::size_t>(c)];
    S.col(c) = tri.eigenvectors().col(i);
    out.lambda[c] = factor.sigma() + 1.0 / tri.eigenvalues()[i];
  }
  out.phi.resize(n, k);
  advise_huge_pages(out.phi);
  out.phi.noalias() = V.leftCols(steps) * S;
  drop_ghosts(pencil, out);
  return out;
}

}  // namespace wvbi::modal::detail
