// Exact row extremes of S q by float32 screening (see row_extremes.hpp for the bound).
#include "wvbi/buffeting/row_extremes.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

#include "meshio/parallel.hpp"

namespace wvbi::buffeting {

namespace {

// Rows per task: a multiple of the float and double kernels' row blocks (48 and 24 rows with
// AVX-512), fixed so that the partition does not depend on the thread count.
constexpr Eigen::Index kRowBlock = 96;
// Samples per product: a 96 x 1024 float block (384 KiB) stays in the L2 cache.
constexpr Eigen::Index kTimeBlock = 1024;
// Candidates kept per row and side; beyond that the row is evaluated in double.
constexpr int kMaxCandidates = 24;
// Inputs above this magnitude skip the screening (float overflow).
constexpr double kFloatSafe = 1e37;

using RowMajorF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void check(const Eigen::MatrixXd& S, const Eigen::MatrixXd& q, Eigen::Index first) {
  if (S.cols() != q.rows())
    throw std::invalid_argument(fmt::format("row extremes: S is {}x{} but q has {} rows", S.rows(),
                                            S.cols(), q.rows()));
  if (first < 0 || first >= q.cols())
    throw std::invalid_argument(fmt::format(
        "statistics window starts at sample {} but the record has {} samples", first, q.cols()));
}

// Σ_k s_k q_k as one fused multiply-add chain in k order (the double product's main kernel).
double fma_dot(const double* s, const double* q, Eigen::Index m) {
  double acc = 0;
  for (Eigen::Index k = 0; k < m; ++k) acc = std::fma(s[k], q[k], acc);
  return acc;
}

// The samples of one row that may hold its extreme, for one side (+1: max, -1: min).
struct Candidates {
  double best = 0;  // extreme of the float values so far (as double), ±inf before any
  int count = 0;
  Eigen::Index* t = nullptr;  // kMaxCandidates slots each
  float* y = nullptr;

  // Takes a block of float values starting at sample k0 whose extreme is `block_best`; false if
  // more than kMaxCandidates samples are within `e2` of the extreme.
  bool add(const float* row, Eigen::Index nb, Eigen::Index k0, double block_best, double e2,
           int side) {
    best = side > 0 ? std::max(best, block_best) : std::min(best, block_best);
    const double thr = best - side * e2;
    auto keep = [&](double v) { return side > 0 ? v >= thr : v <= thr; };
    int n = 0;
    for (int j = 0; j < count; ++j)
      if (keep(y[j])) t[n] = t[j], y[n] = y[j], ++n;
    count = n;
    for (Eigen::Index j = 0; j < nb; ++j)
      if (keep(row[j])) {
        if (count == kMaxCandidates) return false;
        t[count] = k0 + j;
        y[count] = row[j];
        ++count;
      }
    return true;
  }
};

}  // namespace

void row_extremes_double(const Eigen::MatrixXd& S, const Eigen::MatrixXd& q, Eigen::Index first,
                         int threads, Eigen::VectorXd& max, Eigen::VectorXd& min) {
  check(S, q, first);
  const Eigen::Index n = S.rows(), nt = q.cols();
  max = Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity());
  min = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  const auto blocks = static_cast<std::size_t>((n + kRowBlock - 1) / kRowBlock);
  parallel_for(blocks, threads, [&](std::size_t b) {
    const Eigen::Index r0 = static_cast<Eigen::Index>(b) * kRowBlock,
                       R = std::min(kRowBlock, n - r0);
    const Eigen::MatrixXd Sb = S.middleRows(r0, R);
    Eigen::MatrixXd Y(R, kTimeBlock);
    for (Eigen::Index k0 = first; k0 < nt; k0 += kTimeBlock) {
      const Eigen::Index nb = std::min(kTimeBlock, nt - k0);
      Y.leftCols(nb).noalias() = Sb * q.middleCols(k0, nb);
      max.segment(r0, R) = max.segment(r0, R).cwiseMax(Y.leftCols(nb).rowwise().maxCoeff());
      min.segment(r0, R) = min.segment(r0, R).cwiseMin(Y.leftCols(nb).rowwise().minCoeff());
    }
  });
}

void row_extremes(const Eigen::MatrixXd& S, const Eigen::MatrixXd& q, Eigen::Index first,
                  int threads, Eigen::VectorXd& max, Eigen::VectorXd& min,
                  RowExtremesStats* stats) {
  check(S, q, first);
  const Eigen::Index n = S.rows(), m = S.cols(), count = q.cols() - first;
  RowExtremesStats st;
  st.rows = n;
  auto done = [&] {
    if (stats) *stats = st;
  };
  if (n == 0) {
    max.resize(0), min.resize(0);
    return done();
  }

  // q over the window in float, its largest magnitude per mode, its finiteness: one pass.
  const auto chunks = static_cast<std::size_t>((count + kTimeBlock - 1) / kTimeBlock);
  Eigen::MatrixXf qf(m, count);
  Eigen::MatrixXd qmax_chunk(m, static_cast<Eigen::Index>(chunks));
  std::vector<char> finite(chunks, 1);
  parallel_for(chunks, threads, [&](std::size_t c) {
    const Eigen::Index k0 = static_cast<Eigen::Index>(c) * kTimeBlock,
                       nb = std::min(kTimeBlock, count - k0);
    const auto src = q.middleCols(first + k0, nb);
    finite[c] = src.allFinite();
    qf.middleCols(k0, nb) = src.cast<float>();
    qmax_chunk.col(static_cast<Eigen::Index>(c)) = src.cwiseAbs().rowwise().maxCoeff();
  });
  const Eigen::VectorXd qmax = qmax_chunk.rowwise().maxCoeff();
  const Eigen::MatrixXd Sabs = S.cwiseAbs();
  const Eigen::VectorXd B = Sabs * qmax;
  const bool screenable = std::all_of(finite.begin(), finite.end(), [](char f) { return f; }) &&
                          S.allFinite() && qmax.maxCoeff() < kFloatSafe &&
                          Sabs.maxCoeff() < kFloatSafe && B.maxCoeff() < kFloatSafe;
  if (!screenable) {
    qf.resize(0, 0);
    row_extremes_double(S, q, first, threads, max, min);
    st.double_rows = n;
    return done();
  }
  st.screened = true;
  const double gamma = 2.0 * static_cast<double>(m + 3) * (std::ldexp(1.0, -24) + std::ldexp(1.0, -53));
  const Eigen::VectorXd E =
      (gamma * B.array() + (Sabs.rowwise().sum().array() + qmax.sum() + static_cast<double>(m + 1)) * 1e-44)
          .matrix();

  max.resize(n);
  min.resize(n);
  const auto blocks = static_cast<std::size_t>((n + kRowBlock - 1) / kRowBlock);
  std::vector<Eigen::Index> block_double_rows(blocks, 0), block_candidates(blocks, 0);
  parallel_for(blocks, threads, [&](std::size_t b) {
    const Eigen::Index r0 = static_cast<Eigen::Index>(b) * kRowBlock,
                       R = std::min(kRowBlock, n - r0);
    const Eigen::MatrixXf Sf = S.middleRows(r0, R).cast<float>();
    RowMajorF Y(R, kTimeBlock);
    const auto slots = static_cast<std::size_t>(R * kMaxCandidates);
    std::vector<Eigen::Index> t_hi(slots), t_lo(slots);
    std::vector<float> y_hi(slots), y_lo(slots);
    std::vector<Candidates> hi(static_cast<std::size_t>(R)), lo(static_cast<std::size_t>(R));
    std::vector<char> in_double(static_cast<std::size_t>(R), 0), zero(static_cast<std::size_t>(R), 0);
    for (Eigen::Index i = 0; i < R; ++i) {
      const auto u = static_cast<std::size_t>(i);
      hi[u] = {-std::numeric_limits<double>::infinity(), 0, &t_hi[u * kMaxCandidates], &y_hi[u * kMaxCandidates]};
      lo[u] = {std::numeric_limits<double>::infinity(), 0, &t_lo[u * kMaxCandidates], &y_lo[u * kMaxCandidates]};
      // Every term exactly zero: the FMA chain from +0 gives +0 at every sample.
      bool z = true;
      for (Eigen::Index k = 0; z && k < m; ++k) z = S(r0 + i, k) == 0 || qmax(k) == 0;
      zero[u] = z;
    }
    for (Eigen::Index k0 = 0; k0 < count; k0 += kTimeBlock) {
      const Eigen::Index nb = std::min(kTimeBlock, count - k0);
      Y.leftCols(nb).noalias() = Sf * qf.middleCols(k0, nb);
      for (Eigen::Index i = 0; i < R; ++i) {
        const auto u = static_cast<std::size_t>(i);
        if (in_double[u] || zero[u]) continue;
        const float* row = Y.row(i).data();
        const auto block = Y.row(i).head(nb);
        const double e2 = 2.0 * E(r0 + i), bmax = block.maxCoeff(), bmin = block.minCoeff();
        if (bmax >= hi[u].best - e2 && !hi[u].add(row, nb, k0, bmax, e2, +1)) in_double[u] = 1;
        if (!in_double[u] && bmin <= lo[u].best + e2 && !lo[u].add(row, nb, k0, bmin, e2, -1))
          in_double[u] = 1;
      }
    }
    // Decide among the candidates in double; rows with too many go through the double product.
    Eigen::VectorXd s(m);
    std::vector<Eigen::Index> rows_double;
    for (Eigen::Index i = 0; i < R; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (zero[u]) {
        max(r0 + i) = min(r0 + i) = 0.0;
        continue;
      }
      if (in_double[u]) {
        rows_double.push_back(r0 + i);
        continue;
      }
      s = S.row(r0 + i).transpose();
      const double e2 = 2.0 * E(r0 + i);
      double vmax = -std::numeric_limits<double>::infinity(), vmin = std::numeric_limits<double>::infinity();
      for (int j = 0; j < hi[u].count; ++j)
        if (hi[u].y[j] >= hi[u].best - e2) {
          vmax = std::max(vmax, fma_dot(s.data(), q.col(first + hi[u].t[j]).data(), m));
          ++block_candidates[b];
        }
      for (int j = 0; j < lo[u].count; ++j)
        if (lo[u].y[j] <= lo[u].best + e2) {
          vmin = std::min(vmin, fma_dot(s.data(), q.col(first + lo[u].t[j]).data(), m));
          ++block_candidates[b];
        }
      max(r0 + i) = vmax;
      min(r0 + i) = vmin;
    }
    if (!rows_double.empty()) {
      Eigen::MatrixXd Sx(static_cast<Eigen::Index>(rows_double.size()), m);
      for (std::size_t j = 0; j < rows_double.size(); ++j) Sx.row(static_cast<Eigen::Index>(j)) = S.row(rows_double[j]);
      Eigen::VectorXd xmax, xmin;
      row_extremes_double(Sx, q, first, 1, xmax, xmin);
      for (std::size_t j = 0; j < rows_double.size(); ++j) {
        max(rows_double[j]) = xmax(static_cast<Eigen::Index>(j));
        min(rows_double[j]) = xmin(static_cast<Eigen::Index>(j));
      }
      block_double_rows[b] = static_cast<Eigen::Index>(rows_double.size());
    }
  });
  for (std::size_t b = 0; b < blocks; ++b) {
    st.double_rows += block_double_rows[b];
    st.candidates += block_candidates[b];
  }
  done();
}

}  // namespace wvbi::buffeting
