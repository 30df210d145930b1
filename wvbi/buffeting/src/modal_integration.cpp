// Newmark average acceleration on the coupled modal system (see modal_integration.hpp).
#include "wvbi/buffeting/modal_integration.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "meshio/parallel.hpp"

namespace wvbi::buffeting {

ModalResponse integrate_newmark(const Eigen::VectorXd& omega_rad_s, const Eigen::VectorXd& xi,
                                ModalWindLoads&& loads, int threads) {
  const Eigen::Index m = omega_rad_s.size(), nt = loads.Q.cols();
  if (xi.size() != m || loads.Q.rows() != m || loads.C_ae.rows() != m || loads.C_ae.cols() != m ||
      loads.K_ae.rows() != m || loads.K_ae.cols() != m)
    throw std::invalid_argument(fmt::format(
        "modal system sizes disagree: {} modes, {} damping ratios, Q {}x{}, C_ae {}x{}, K_ae {}x{}",
        m, xi.size(), loads.Q.rows(), loads.Q.cols(), loads.C_ae.rows(), loads.C_ae.cols(),
        loads.K_ae.rows(), loads.K_ae.cols()));
  if (!(loads.dt_s > 0)) throw std::invalid_argument("the time step must be positive");
  const double h = 0.5 * loads.dt_s;

  Eigen::MatrixXd Ct = loads.C_ae, Kt = loads.K_ae;
  Ct.diagonal() += (2.0 * xi.array() * omega_rad_s.array()).matrix();
  Kt.diagonal() += omega_rad_s.array().square().matrix();

  // Trapezoidal rule: q₊ = q + h(v + v₊), v₊ = v + h(a + a₊), a = Q − Ct v − Kt q, hence
  //   S v₊ = (I − h Ct − h² Kt) v − 2h Kt q + h (Q + Q₊),  S = I + h Ct + h² Kt.
  Eigen::MatrixXd S = h * Ct + h * h * Kt;
  S.diagonal().array() += 1.0;
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(S);
  Eigen::MatrixXd rhs(m, 2 * m);
  rhs.leftCols(m) = -(h * Ct + h * h * Kt);
  rhs.leftCols(m).diagonal().array() += 1.0;
  rhs.rightCols(m) = -2.0 * h * Kt;
  const Eigen::MatrixXd A = lu.solve(rhs);  // v₊ = A [v; q] + g
  Eigen::MatrixXd Bf = Eigen::MatrixXd::Identity(m, m);
  Bf = lu.solve(h * Bf);  // g = Bf (Q + Q₊)

  ModalResponse r;
  r.dt_s = loads.dt_s;
  r.q.resize(m, nt);
  r.qd.resize(m, nt);
  if (nt == 0) {
    r.qdd = std::move(loads.Q);
    return r;
  }
  r.q.col(0).setZero();
  r.qd.col(0).setZero();

  // The force terms g_k = Bf (Q_k + Q_k+1) of all steps first, by independent column blocks on
  // the threads (each column is the same product whatever the split), kept in q̇'s column k+1
  // until step k replaces it by q̇_k+1: no extra m × nt buffer.
  constexpr Eigen::Index kBlock = 512;
  const auto force_blocks = static_cast<std::size_t>((nt - 1 + kBlock - 1) / kBlock);
  parallel_for(force_blocks, threads, [&](std::size_t b) {
    const Eigen::Index n0 = static_cast<Eigen::Index>(b) * kBlock, nb = std::min(kBlock, nt - 1 - n0);
    r.qd.middleCols(n0 + 1, nb).noalias() =
        Bf * (loads.Q.middleCols(n0, nb) + loads.Q.middleCols(n0 + 1, nb));
  });
  // The recursion itself is sequential: one m × 2m product per step, no allocation.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * m), vnew(m);  // x = [v; q]
  for (Eigen::Index k = 0; k + 1 < nt; ++k) {
    vnew.noalias() = A * x;
    vnew += r.qd.col(k + 1);
    x.tail(m) += h * (x.head(m) + vnew);
    x.head(m) = vnew;
    r.qd.col(k + 1) = x.head(m);
    r.q.col(k + 1) = x.tail(m);
  }
  // q̈ = Q − Ct q̇ − Kt q, in Q's storage, by column blocks.
  r.qdd = std::move(loads.Q);
  const auto acc_blocks = static_cast<std::size_t>((nt + 4 * kBlock - 1) / (4 * kBlock));
  parallel_for(acc_blocks, threads, [&](std::size_t b) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(b) * 4 * kBlock, nc = std::min(4 * kBlock, nt - c0);
    r.qdd.middleCols(c0, nc).noalias() -= Ct * r.qd.middleCols(c0, nc);
    r.qdd.middleCols(c0, nc).noalias() -= Kt * r.q.middleCols(c0, nc);
  });
  return r;
}

Eigen::VectorXd static_response(const Eigen::VectorXd& omega_rad_s, const Eigen::MatrixXd& K_ae,
                                const Eigen::VectorXd& Q) {
  Eigen::MatrixXd Kt = K_ae;
  Kt.diagonal() += omega_rad_s.array().square().matrix();
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(Kt);
  if (!lu.isInvertible())
    throw std::runtime_error(
        "the modal stiffness K + K_ae is singular (a rigid-body mode?): no static deflection");
  return lu.solve(Q);
}

}  // namespace wvbi::buffeting
