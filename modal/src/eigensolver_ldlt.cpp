#include "eigensolver_ldlt.hpp"

#include <fmt/format.h>
#include <suitesparse/cholmod.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wvbi::modal::detail {

namespace {

// A cholmod_sparse header over the lower triangle held by an Eigen matrix (no copy).
cholmod_sparse view_lower(const SpMat& A, double* values) {
  cholmod_sparse s{};
  s.nrow = static_cast<size_t>(A.rows());
  s.ncol = static_cast<size_t>(A.cols());
  s.nzmax = static_cast<size_t>(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.nz = nullptr;
  s.x = values;
  s.z = nullptr;
  s.stype = -1;  // symmetric, lower triangle stored
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

void start_simplicial(cholmod_common& c, int ordering) {
  cholmod_start(&c);
  c.print = 0;             // errors are reported through exceptions, not on stderr
  c.error_handler = nullptr;
  c.supernodal = CHOLMOD_SIMPLICIAL;
  c.final_ll = false;      // keep LDLᵀ: D carries the inertia
  c.nmethods = 1;
  c.method[0].ordering = ordering;
  c.postorder = true;
}

}  // namespace

double ShiftedPencil::diagonal_scale() const {
  if (!mean_diagonal_ratio_)
    throw std::invalid_argument("eigensolver: the mass matrix has no positive diagonal");
  return *mean_diagonal_ratio_;
}

namespace {

// The symbolic analysis of the lower-triangle pattern of A with the given ordering (AMD, or
// the natural order given as perm = nullptr with CHOLMOD_NATURAL).
cholmod_factor* analyse(const SpMat& lower, const Eigen::VectorXd& values, int ordering, cholmod_common& c) {
  start_simplicial(c, ordering);
  cholmod_sparse A = view_lower(lower, const_cast<double*>(values.data()));
  cholmod_factor* L = cholmod_analyze(&A, &c);
  if (!L || c.status < CHOLMOD_OK) {
    if (L) cholmod_free_factor(&L, &c);
    cholmod_finish(&c);
    throw std::runtime_error(fmt::format("eigensolver: CHOLMOD symbolic analysis failed (status {})", c.status));
  }
  return L;
}

// Lower triangles of K and M on their union pattern. The same expression shape for both keeps
// exactly the same pattern (Eigen does not prune the explicit zeros of 0*M), so the values of
// K − σM are one axpy on the value arrays.
void union_lower(const SpMat& K, const SpMat& M, SpMat& k_lower, Eigen::VectorXd& m_values) {
  k_lower = SpMat((K + 0.0 * M).triangularView<Eigen::Lower>());
  SpMat m_lower = SpMat((0.0 * K + M).triangularView<Eigen::Lower>());
  k_lower.makeCompressed();
  m_lower.makeCompressed();
  if (m_lower.nonZeros() != k_lower.nonZeros() ||
      !std::equal(k_lower.innerIndexPtr(), k_lower.innerIndexPtr() + k_lower.nonZeros(), m_lower.innerIndexPtr()))
    throw std::logic_error("eigensolver: K and M lower patterns do not align");
  m_values = Eigen::Map<const Eigen::VectorXd>(m_lower.valuePtr(), m_lower.nonZeros());
}

}  // namespace

ShiftedPencil::ShiftedPencil(const SpMat& K, const SpMat& M) : n_(K.rows()) {
  if (K.rows() != K.cols() || M.rows() != M.cols() || K.rows() != M.rows())
    throw std::invalid_argument(fmt::format("eigensolver: K is {}x{} but M is {}x{}", K.rows(),
                                            K.cols(), M.rows(), M.cols()));
  if (n_ == 0) throw std::invalid_argument("eigensolver: the system has no free DOF");
  // The ordering, from the union pattern in the caller's order.
  {
    SpMat lower;
    Eigen::VectorXd m_values;
    union_lower(K, M, lower, m_values);
    const Eigen::VectorXd values = Eigen::Map<const Eigen::VectorXd>(lower.valuePtr(), lower.nonZeros()) + m_values;
    cholmod_common c{};
    cholmod_factor* L = analyse(lower, values, CHOLMOD_AMD, c);
    const int* p = static_cast<const int*>(L->Perm);
    perm_.assign(p, p + n_);
    cholmod_free_factor(&L, &c);
    cholmod_finish(&c);
  }
  // P with (P x)[i] = x[p[i]]: Eigen's permutation sends row j to row indices()[j].
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(n_);
  for (Eigen::Index i = 0; i < n_; ++i) P.indices()[perm_[static_cast<std::size_t>(i)]] = static_cast<int>(i);
  K_ = K.twistedBy(P);
  M_ = M.twistedBy(P);
  K_.makeCompressed();
  M_.makeCompressed();
  union_lower(K_, M_, K_lower_, M_lower_values_);
  {
    const Eigen::VectorXd kd = K_.diagonal(), md = M_.diagonal();
    double sum = 0;
    int used = 0;
    for (Eigen::Index i = 0; i < n_; ++i)
      if (md[i] > 0 && kd[i] > 0) {
        sum += kd[i] / md[i];
        ++used;
      }
    if (used > 0) mean_diagonal_ratio_ = sum / used;
  }
  build_ldl_pattern();
  find_diagonal_mass();
}

// The pattern of L (natural order: the pencil is pre-ordered) by the elimination tree, as in
// T. A. Davis, "Algorithm 849: A concise sparse Cholesky factorization package", ACM TOMS 31
// (2005) 587-591 (LDL's ldl_symbolic), extended to record, once, every index the up-looking
// numeric factorisation will touch: L by columns (row indices ascending), L by rows (column
// indices in the topological order the numeric pass needs them) and, for each row entry, its
// slot in the column form. A factorisation at a new shift then only computes values.
void ShiftedPencil::build_ldl_pattern() {
  const auto n = static_cast<int>(n_);
  auto& Up_ = ldl_.Up;
  auto& Ui_ = ldl_.Ui;
  auto& Uk_ = ldl_.Uk;
  auto& Um_ = ldl_.Um;
  auto& Lp_ = ldl_.Lp;
  auto& Li_ = ldl_.Li;
  auto& Rp_ = ldl_.Rp;
  auto& Ri_ = ldl_.Ri;
  auto& Rslot_ = ldl_.Rslot;
  // Upper triangle by columns (= the lower triangle by rows), with K and M values.
  const int* Ap = K_lower_.outerIndexPtr();
  const int* Ai = K_lower_.innerIndexPtr();
  const double* Kx = K_lower_.valuePtr();
  const double* Mx = M_lower_values_.data();
  Up_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j)
    for (int p = Ap[j]; p < Ap[j + 1]; ++p) ++Up_[static_cast<std::size_t>(Ai[p]) + 1];
  for (int k = 0; k < n; ++k) Up_[k + 1] += Up_[k];
  const auto nnz_a = static_cast<std::size_t>(Up_[n]);
  Ui_.resize(nnz_a);
  Uk_.resize(nnz_a);
  Um_.resize(nnz_a);
  {
    std::vector<int> next(Up_.begin(), Up_.end() - 1);
    for (int j = 0; j < n; ++j)  // columns in order: each upper column gets its rows ascending
      for (int p = Ap[j]; p < Ap[j + 1]; ++p) {
        const int q = next[static_cast<std::size_t>(Ai[p])]++;
        Ui_[q] = j;
        Uk_[q] = Kx[p];
        Um_[q] = Mx[p];
      }
  }
  // Elimination tree and column counts (ldl_symbolic).
  std::vector<int> parent(static_cast<std::size_t>(n), -1), flag(static_cast<std::size_t>(n), -1),
      count(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k) {
    flag[k] = k;
    for (int p = Up_[k]; p < Up_[k + 1]; ++p)
      for (int i = Ui_[p]; i < k && flag[i] != k; i = parent[i]) {
        if (parent[i] == -1) parent[i] = k;
        ++count[i];
        flag[i] = k;
      }
  }
  Lp_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j) Lp_[j + 1] = Lp_[j] + count[j];
  const auto nnz_l = static_cast<std::size_t>(Lp_[n]);
  Li_.resize(nnz_l);
  Rp_.assign(static_cast<std::size_t>(n) + 1, 0);
  Ri_.resize(nnz_l);
  Rslot_.resize(nnz_l);
  // Row patterns in the order of ldl_numeric: for each entry of column k of the upper
  // triangle, the path up the tree to a node already visited, stacked so that every node
  // comes after its descendants.
  std::fill(flag.begin(), flag.end(), -1);
  std::vector<int> filled(static_cast<std::size_t>(n), 0), stack(static_cast<std::size_t>(n));
  std::size_t r = 0;
  std::vector<std::pair<int, int>> row;  // (column, slot) of one row, sorted by column
  for (int k = 0; k < n; ++k) {
    int top = n;
    flag[k] = k;
    for (int p = Up_[k]; p < Up_[k + 1]; ++p) {
      int len = 0;
      for (int i = Ui_[p]; flag[i] != k; i = parent[i]) {
        stack[len++] = i;
        flag[i] = k;
      }
      while (len > 0) stack[--top] = stack[--len];
    }
    for (int t = top; t < n; ++t) {
      const int i = stack[t];
      const int slot = Lp_[i] + filled[i]++;
      Li_[slot] = k;
      Ri_[r] = i;
      Rslot_[r++] = slot;
    }
    // Ascending column order is a topological order too (column i only updates rows > i), and
    // it puts the entry nearest the diagonal last, which the solves need (sweep()).
    row.clear();
    for (std::size_t t = static_cast<std::size_t>(Rp_[k]); t < r; ++t) row.emplace_back(Ri_[t], Rslot_[t]);
    std::sort(row.begin(), row.end());
    for (std::size_t t = 0; t < row.size(); ++t) {
      Ri_[static_cast<std::size_t>(Rp_[k]) + t] = row[t].first;
      Rslot_[static_cast<std::size_t>(Rp_[k]) + t] = row[t].second;
    }
    Rp_[k + 1] = static_cast<int>(r);
  }
  if (r != nnz_l) throw std::logic_error("eigensolver: LDLᵀ row and column patterns disagree");
}

void ShiftedPencil::to_original_order(Eigen::MatrixXd& vectors) const {
  std::vector<double> column(static_cast<std::size_t>(n_));
  for (Eigen::Index c = 0; c < vectors.cols(); ++c) {
    double* v = vectors.col(c).data();
    std::copy(v, v + n_, column.begin());
    for (std::size_t i = 0; i < column.size(); ++i) v[perm_[i]] = column[i];
  }
}

ShiftedFactor::ShiftedFactor(const ShiftedPencil& pencil, double sigma, bool for_solves)
    : n_(pencil.size()), sigma_(sigma), pattern_(&pencil.ldl()) {
  // Up-looking LDLᵀ (ldl_numeric of Davis 2005) on the pattern the pencil recorded: row k of
  // L from the sparse triangular solve L(0:k,0:k) D y = A(0:k, k), values of A = K − σM formed
  // on the fly. No pivoting, as CHOLMOD's simplicial LDLᵀ: the signs of D are the inertia.
  const LdlPattern& s = *pattern_;
  const int n = static_cast<int>(n_);
  const int* Up = s.Up.data();
  const int* Ui = s.Ui.data();
  const double* Uk = s.Uk.data();
  const double* Um = s.Um.data();
  const int* Lp = s.Lp.data();
  const int* Li = s.Li.data();
  const int* Rp = s.Rp.data();
  const int* Ri = s.Ri.data();
  const int* Rslot = s.Rslot.data();
  Lx_.resize(s.Li.size());
  if (for_solves) Rx_.resize(s.Ri.size());
  inv_d_.resize(static_cast<std::size_t>(n));
  std::vector<double> y(static_cast<std::size_t>(n), 0.0);
  double* Lx = Lx_.data();
  double* Rx = for_solves ? Rx_.data() : nullptr;
  double* inv_d = inv_d_.data();
  // A pivot this small relative to its diagonal means σ is within rounding of an eigenvalue:
  // its sign carries no information, so it is reported instead of counted.
  const double near_zero = 1e3 * std::numeric_limits<double>::epsilon();
  inertia_.min_abs_pivot_ratio = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    double akk = 0;
    for (int p = Up[k]; p < Up[k + 1]; ++p) {
      const double a = Uk[p] - sigma * Um[p];
      y[Ui[p]] += a;
      if (Ui[p] == k) akk = a;
    }
    double d = y[k];
    y[k] = 0;
    for (int t = Rp[k]; t < Rp[k + 1]; ++t) {
      const int i = Ri[t];
      const double yi = y[i];
      y[i] = 0;
      const int slot = Rslot[t];
      for (int p = Lp[i]; p < slot; ++p) y[Li[p]] -= Lx[p] * yi;
      const double lki = yi * inv_d[i];
      d -= lki * yi;
      Lx[slot] = lki;
      if (Rx) Rx[t] = lki;
    }
    const double ratio = std::abs(d) / std::max(std::abs(akk), std::numeric_limits<double>::min());
    inertia_.min_abs_pivot_ratio = std::min(inertia_.min_abs_pivot_ratio, ratio);
    if (d == 0.0 || !std::isfinite(d)) {
      // σ is an eigenvalue (or the pencil overflowed): the factor is unusable for solves and
      // for counting, which the zero count tells the caller.
      inertia_.zero = std::max<long long>(inertia_.zero + 1, 1);
      break;
    }
    if (ratio <= near_zero)
      ++inertia_.zero;
    else if (d < 0)
      ++inertia_.negative;
    else
      ++inertia_.positive;
    inv_d[k] = 1.0 / d;
  }
  if (inertia_.zero > 0 || !for_solves) {  // never solved with: keep nothing
    std::vector<double>().swap(Lx_);
    std::vector<double>().swap(Rx_);
    std::vector<double>().swap(inv_d_);
  }
}

// y ← (L D Lᵀ)⁻¹ y for y n x B interleaved (row-major); B is a compile-time column count so
// that the inner loops vectorise and the carried values stay in registers.
//
// A beam deck's factor has ~2.4 entries per row, and almost every row depends on the one, two
// or three rows just before it (its node's 6 x 6 block), so a solve is one long dependency
// chain: its speed is the latency per row, not the arithmetic. Each row's entries are ascending
// (the pattern's row form; the column form is ascending too, walked backwards), so the entries
// at distance 1-3 from the diagonal come last; their values (just computed) are carried in
// registers instead of being reloaded from memory (a store-to-load forward per entry), and the
// older entries, ready long before, are summed ahead out of order. Per row that leaves one FMA
// on the critical path: a 16,423-DOF solve took 159 µs, now 90 µs (docs/performance.md).
template <int B>
void ShiftedFactor::sweep(double* y) const {
  constexpr int R = B;
  const int* Rp = pattern_->Rp.data();
  const int* Ri = pattern_->Ri.data();
  const double* Rx = Rx_.data();
  const int* Lp = pattern_->Lp.data();
  const int* Li = pattern_->Li.data();
  const double* Lx = Lx_.data();
  const auto n = static_cast<int>(n_);
  // y of the last three rows (forward) or columns (backward), in registers.
  double p1[R], p2[R], p3[R];
  for (int c = 0; c < R; ++c) p1[c] = p2[c] = p3[c] = 0;
  for (int i = 0; i < n; ++i) {  // L z = y, row by row
    int p = Rp[i], e = Rp[i + 1];
    double c1 = 0, c2 = 0, c3 = 0;
    if (e > p && Ri[e - 1] == i - 1) c1 = Rx[--e];
    if (e > p && Ri[e - 1] == i - 2) c2 = Rx[--e];
    if (e > p && Ri[e - 1] == i - 3) c3 = Rx[--e];
    double acc[R];
    for (int c = 0; c < R; ++c) acc[c] = y[static_cast<Eigen::Index>(i) * R + c];
    for (; p < e; ++p) {
      const double* yj = y + static_cast<Eigen::Index>(Ri[p]) * R;
      for (int c = 0; c < R; ++c) acc[c] -= Rx[p] * yj[c];
    }
    for (int c = 0; c < R; ++c) {
      acc[c] -= c3 * p3[c];
      acc[c] -= c2 * p2[c];
      acc[c] -= c1 * p1[c];
      p3[c] = p2[c];
      p2[c] = p1[c];
      y[static_cast<Eigen::Index>(i) * R + c] = p1[c] = acc[c];
    }
  }
  for (int c = 0; c < R; ++c) p1[c] = p2[c] = p3[c] = 0;
  // The carry below is the forward sweep's, written out again on purpose: as a shared inline
  // helper GCC 12 allocates this hot loop's registers differently (786 lines of disassembly
  // change), and that is not worth a benchmark-unverified risk for 8 lines.
  for (int j = n - 1; j >= 0; --j) {  // Lᵀ x = D⁻¹ z, column by column
    int p = Lp[j];
    const int e = Lp[j + 1];
    double c1 = 0, c2 = 0, c3 = 0;
    if (e > p && Li[p] == j + 1) c1 = Lx[p++];
    if (e > p && Li[p] == j + 2) c2 = Lx[p++];
    if (e > p && Li[p] == j + 3) c3 = Lx[p++];
    const double inv = inv_d_[static_cast<std::size_t>(j)];
    double acc[R];
    for (int c = 0; c < R; ++c) acc[c] = y[static_cast<Eigen::Index>(j) * R + c] * inv;
    for (int q = e - 1; q >= p; --q) {
      const double* yi = y + static_cast<Eigen::Index>(Li[q]) * R;
      for (int c = 0; c < R; ++c) acc[c] -= Lx[q] * yi[c];
    }
    for (int c = 0; c < R; ++c) {
      acc[c] -= c3 * p3[c];
      acc[c] -= c2 * p2[c];
      acc[c] -= c1 * p1[c];
      p3[c] = p2[c];
      p2[c] = p1[c];
      y[static_cast<Eigen::Index>(j) * R + c] = p1[c] = acc[c];
    }
  }
}

void ShiftedFactor::solve_block(const double* X, Eigen::Index ldx, double* Y, Eigen::Index ldy, int cols) const {
  solve_block(X, ldx, Y, ldy, cols, work_);
}

void ShiftedFactor::solve_block(const double* X, Eigen::Index ldx, double* Y, Eigen::Index ldy, int cols,
                                std::vector<double>& work) const {
  if (cols <= 0) return;
  if (inv_d_.empty()) throw std::logic_error("eigensolver: solve with a singular factorisation");
  if (cols == 1) {
    if (Y != X) std::copy(X, X + n_, Y);
    sweep<1>(Y);
    return;
  }
  // Chunks of 8, 4, 2 and 1 columns, each interleaved and swept with registers for all its
  // columns (a sweep is latency-bound: eight columns cost about twice one).
  for (int c0 = 0; c0 < cols;) {
    const int w = cols - c0 >= 8 ? 8 : cols - c0 >= 4 ? 4 : cols - c0 >= 2 ? 2 : 1;
    const double* x = X + static_cast<Eigen::Index>(c0) * ldx;
    double* y = Y + static_cast<Eigen::Index>(c0) * ldy;
    if (w == 1) {
      if (y != x) std::copy(x, x + n_, y);
      sweep<1>(y);
    } else {
      work.resize(static_cast<std::size_t>(n_ * w));
      double* t = work.data();
      for (Eigen::Index k = 0; k < n_; ++k)
        for (int c = 0; c < w; ++c) t[k * w + c] = x[c * ldx + k];
      switch (w) {
        case 2: sweep<2>(t); break;
        case 4: sweep<4>(t); break;
        default: sweep<8>(t); break;
      }
      for (Eigen::Index k = 0; k < n_; ++k)
        for (int c = 0; c < w; ++c) y[c * ldy + k] = t[k * w + c];
    }
    c0 += w;
  }
}

void ShiftedFactor::solve(const double* x, double* y) const { solve_block(x, 0, y, 0, 1); }

}  // namespace wvbi::modal::detail
