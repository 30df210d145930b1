#pragma once
// Exact maximum and minimum over time of every row of a product y(t) = S q(t), without forming
// it in double (the deck envelope of paper Fig. 14 over 1,287 girder nodes is 3 n × m × nt =
// 1.7e10 multiply-adds, the largest cost of the buffeting response).
//
// Method: a float32 product screens the samples, a double evaluation decides among the few that
// can be the extreme. For row i, with u = 2⁻²⁴ (float) and B_i = Σ_k |S_ik| max_t |q_k(t)|, the
// float value y_f and the double value y_d of the same sum differ by at most
//   E_i = 2 (m + 3) (2⁻²⁴ + 2⁻⁵³) B_i + (Σ_k |S_ik| + Σ_k max_t |q_k| + m + 1) 1e-44
// (Higham's γ_m bound on both sums and on the conversions, with a factor 2 of margin; the last
// term covers float underflow). The sample t* of the double maximum then satisfies
// y_f(t*) ≥ max_t y_f − 2 E_i, so only the samples above that threshold (typically 1–3 per row:
// the response is smooth at the time step) are evaluated in double, as the fused multiply-add
// chain over k in mode order — what the double matrix product computes for the rows of its
// main register blocks. A row with more than a few candidates (a flat signal, e.g. no wind) is
// evaluated entirely in double; non-finite or huge (> 1e37) inputs skip the screening.
// The result equals the double envelope to the last bit wherever the double product is an FMA
// chain; elsewhere (the last < 8 rows of a product, where Eigen's remainder kernels sum in
// another order) it differs at round-off (docs/performance.md gives the measured difference).
//
// Threads: the rows are split in blocks of a fixed size, each block's extremes computed by one
// thread over the whole record in time order, so the result is the same bits for any thread
// count.

#include <Eigen/Core>

namespace wvbi::buffeting {

struct RowExtremesStats {
  bool screened = false;         // false: the whole product was evaluated in double
  Eigen::Index rows = 0;
  Eigen::Index double_rows = 0;  // rows evaluated entirely in double (too many candidates)
  Eigen::Index candidates = 0;   // samples evaluated in double for the other rows (max + min)
};

// max(i) = max over t in [first, q.cols()) of (S q)(i, t), min(i) likewise. Requires
// 0 <= first < q.cols() and S.cols() == q.rows() (std::invalid_argument otherwise).
void row_extremes(const Eigen::MatrixXd& S, const Eigen::MatrixXd& q, Eigen::Index first,
                  int threads, Eigen::VectorXd& max, Eigen::VectorXd& min,
                  RowExtremesStats* stats = nullptr);

// The same in double precision throughout, block by block (the reference; used when screening
// is not possible).
void row_extremes_double(const Eigen::MatrixXd& S, const Eigen::MatrixXd& q, Eigen::Index first,
                         int threads, Eigen::VectorXd& max, Eigen::VectorXd& min);

}  // namespace wvbi::buffeting
