#pragma once
// Small pencils with known spectra for the eigensolver tests.
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cmath>
#include <random>
#include <vector>

namespace eigen_test {

using SpMat = Eigen::SparseMatrix<double>;

inline SpMat from_triplets(int n, const std::vector<Eigen::Triplet<double>>& t) {
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

// n masses m in a line, spring k to ground at the left end, springs k between neighbours, free
// right end. λ_j = (4k/m) sin²((2j−1)π / (2(2n+1))), j = 1..n.
inline void spring_chain(int n, double k, double m, SpMat& K, SpMat& M, bool grounded = true) {
  std::vector<Eigen::Triplet<double>> tk, tm;
  for (int i = 0; i < n; ++i) {
    tm.emplace_back(i, i, m);
    if (i == 0 && grounded) tk.emplace_back(0, 0, k);
    if (i + 1 < n) {
      tk.emplace_back(i, i, k);
      tk.emplace_back(i + 1, i + 1, k);
      tk.emplace_back(i, i + 1, -k);
      tk.emplace_back(i + 1, i, -k);
    }
  }
  K = from_triplets(n, tk);
  M = from_triplets(n, tm);
}

inline double spring_chain_lambda(int n, double k, double m, int j) {
  const double s = std::sin((2.0 * j - 1.0) * M_PI / (2.0 * (2.0 * n + 1.0)));
  return 4.0 * k / m * s * s;
}

// The block-diagonal matrix of `blocks` in order (uncoupled parts of one model).
inline SpMat block_diagonal(const std::vector<SpMat>& blocks) {
  std::vector<Eigen::Triplet<double>> t;
  int offset = 0;
  for (const SpMat& A : blocks) {
    for (int k = 0; k < A.outerSize(); ++k)
      for (SpMat::InnerIterator it(A, k); it; ++it) t.emplace_back(offset + it.row(), offset + it.col(), it.value());
    offset += static_cast<int>(A.rows());
  }
  return from_triplets(offset, t);
}

// `copies` identical uncoupled spring chains: every eigenvalue exactly `copies`-fold.
inline void repeated_chains(int n, int copies, SpMat& K, SpMat& M) {
  SpMat K1, M1;
  spring_chain(n, 1e4, 1.0, K1, M1);
  K = block_diagonal(std::vector<SpMat>(static_cast<std::size_t>(copies), K1));
  M = block_diagonal(std::vector<SpMat>(static_cast<std::size_t>(copies), M1));
}

// max |ΦᵀMΦ − I|: how far the columns of phi are from M-orthonormal.
inline double m_orthonormality_error(const Eigen::MatrixXd& phi, const SpMat& M) {
  const Eigen::MatrixXd G = phi.transpose() * (M * phi);
  return (G - Eigen::MatrixXd::Identity(G.rows(), G.cols())).cwiseAbs().maxCoeff();
}

// Random sparse SPD pencil: K = banded SPD with random entries, M = diagonal-dominant SPD.
inline void random_pencil(int n, unsigned seed, SpMat& K, SpMat& M) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> tk, tm;
  for (int i = 0; i < n; ++i) {
    for (int d = 1; d <= 3 && i + d < n; ++d) {
      const double a = u(rng), b = 0.1 * u(rng);
      tk.emplace_back(i, i + d, a);
      tk.emplace_back(i + d, i, a);
      tm.emplace_back(i, i + d, b);
      tm.emplace_back(i + d, i, b);
    }
    tk.emplace_back(i, i, 7.0 + 3.0 * u(rng));
    tm.emplace_back(i, i, 1.0 + 0.5 * u(rng));
  }
  K = from_triplets(n, tk);
  M = from_triplets(n, tm);
}

// 3-D Euler–Bernoulli beam along x: DOFs (ux uy uz rx ry rz) per node, consistent mass.
// Massless rotations if `rotary_mass` is false (singular M); free-free unless `clamp_first`.
struct BeamProps {
  double E = 210e9, G = 81e9, A = 0.01, Iy = 2e-5, Iz = 3e-5, J = 4e-5, rho = 7850, L = 10.0;
};
inline void euler_beam_3d(int elements, const BeamProps& p, SpMat& K, SpMat& M,
                          bool clamp_first = false, bool rotary_mass = true) {
  const int nn = elements + 1;
  const double le = p.L / elements;
  std::vector<Eigen::Triplet<double>> tk, tm;
  auto add = [&](std::vector<Eigen::Triplet<double>>& t, int e, int a, int b, double v) {
    t.emplace_back(6 * e + a, 6 * e + b, v);
  };
  for (int e = 0; e < elements; ++e) {
    Eigen::Matrix<double, 12, 12> k = Eigen::Matrix<double, 12, 12>::Zero(), m = k;
    const double EA = p.E * p.A / le, GJ = p.G * p.J / le;
    // axial (0, 6), torsion (3, 9)
    k(0, 0) = k(6, 6) = EA; k(0, 6) = k(6, 0) = -EA;
    k(3, 3) = k(9, 9) = GJ; k(3, 9) = k(9, 3) = -GJ;
    const double mA = p.rho * p.A * le;
    m(0, 0) = m(6, 6) = mA / 3; m(0, 6) = m(6, 0) = mA / 6;
    const double mJ = p.rho * (p.Iy + p.Iz) * le;
    if (rotary_mass) { m(3, 3) = m(9, 9) = mJ / 3; m(3, 9) = m(9, 3) = mJ / 6; }
    // bending: plane x-y (uy, rz) with Iz; plane x-z (uz, ry) with Iy (ry sign flipped)
    auto bend = [&](int w1, int t1, int w2, int t2, double I, double sgn) {
      const double c = p.E * I / (le * le * le);
      const int d[4] = {w1, t1, w2, t2};
      const double kk[4][4] = {{12, 6 * le, -12, 6 * le}, {6 * le, 4 * le * le, -6 * le, 2 * le * le},
                               {-12, -6 * le, 12, -6 * le}, {6 * le, 2 * le * le, -6 * le, 4 * le * le}};
      const double mm[4][4] = {{156, 22 * le, 54, -13 * le}, {22 * le, 4 * le * le, 13 * le, -3 * le * le},
                               {54, 13 * le, 156, -22 * le}, {-13 * le, -3 * le * le, -22 * le, 4 * le * le}};
      const double s[4] = {1, sgn, 1, sgn};
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
          k(d[i], d[j]) += c * kk[i][j] * s[i] * s[j];
          m(d[i], d[j]) += mA / 420.0 * mm[i][j] * s[i] * s[j];
        }
    };
    bend(1, 5, 7, 11, p.Iz, 1.0);
    bend(2, 4, 8, 10, p.Iy, -1.0);
    for (int a = 0; a < 12; ++a)
      for (int b = 0; b < 12; ++b) {
        if (k(a, b) != 0) add(tk, e, a, b, k(a, b));
        if (m(a, b) != 0) add(tm, e, a, b, m(a, b));
      }
  }
  SpMat Kf = from_triplets(6 * nn, tk), Mf = from_triplets(6 * nn, tm);
  if (!clamp_first) {
    K = Kf;
    M = Mf;
    return;
  }
  const int r = 6 * nn - 6;  // drop node 0's DOFs
  K = Kf.bottomRightCorner(r, r);
  M = Mf.bottomRightCorner(r, r);
  K.makeCompressed();
  M.makeCompressed();
}

// Dense reference eigenvalues (ascending) of (K, M) with M positive definite.
inline Eigen::VectorXd dense_eigenvalues(const SpMat& K, const SpMat& M) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(K), Eigen::MatrixXd(M)};
  return es.eigenvalues();
}

// Finite eigenvalues (ascending) of (K, M) with K positive definite and M semi-definite: from
// M φ = μ K φ, λ = 1/μ for μ > 0.
inline Eigen::VectorXd dense_finite_eigenvalues(const SpMat& K, const SpMat& M) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(M), Eigen::MatrixXd(K)};
  std::vector<double> l;
  const double mu_max = es.eigenvalues().maxCoeff();
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    if (es.eigenvalues()[i] > 1e-12 * mu_max) l.push_back(1.0 / es.eigenvalues()[i]);
  std::sort(l.begin(), l.end());
  return Eigen::Map<Eigen::VectorXd>(l.data(), static_cast<Eigen::Index>(l.size()));
}

}  // namespace eigen_test
