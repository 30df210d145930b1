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

  // Steps that start inside the wind ramp (t_k < ramp_s) see r C_ae and r² K_ae, which change
  // every step: there the system is refactored per step (small LUs, once per ramp step).
  Eigen::Index ramp_steps = 0;  // steps k -> k+1 with r(t_k) < 1
  if (loads.ramp_s > 0)
    while (ramp_steps + 1 < nt &&
           wind_ramp_factor(static_cast<double>(ramp_steps) * loads.dt_s, loads.ramp_s) < 1)
      ++ramp_steps;
  auto ramped = [&](Eigen::Index k, Eigen::MatrixXd& Ck, Eigen::MatrixXd& Kk) {
    const double rr = wind_ramp_factor(static_cast<double>(k) * loads.dt_s, loads.ramp_s);
    Ck = Ct + (rr - 1) * loads.C_ae;
    Kk = Kt + (rr * rr - 1) * loads.K_ae;
  };

  // The force terms g_k = Bf (Q_k + Q_k+1) of the constant-matrix steps first, by independent
  // column blocks on the threads (each column is the same product whatever the split), kept in
  // q̇'s column k+1 until step k replaces it by q̇_k+1: no extra m × nt buffer.
  constexpr Eigen::Index kBlock = 512;
  const Eigen::Index n_const = nt - 1 - ramp_steps;  // steps after the ramp
  const auto force_blocks = static_cast<std::size_t>((n_const + kBlock - 1) / kBlock);
  parallel_for(force_blocks, threads, [&](std::size_t b) {
    const Eigen::Index n0 = ramp_steps + static_cast<Eigen::Index>(b) * kBlock,
                       nb = std::min(kBlock, nt - 1 - n0);
    r.qd.middleCols(n0 + 1, nb).noalias() =
        Bf * (loads.Q.middleCols(n0, nb) + loads.Q.middleCols(n0 + 1, nb));
  });
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * m), vnew(m);  // x = [v; q]
  if (ramp_steps > 0) {
    // Trapezoidal rule with the matrices of each end, a_k = Q_k − C_k v_k − K_k q_k:
    //   S₊ v₊ = v + h a_k − h² K₊ v − h K₊ q + h Q₊,   S₊ = I + h C₊ + h² K₊.
    Eigen::MatrixXd Ck(m, m), Kk(m, m), C1(m, m), K1(m, m), S1(m, m);
    Eigen::PartialPivLU<Eigen::MatrixXd> lu1(m);
    Eigen::VectorXd a(m), b(m);
    ramped(0, Ck, Kk);
    for (Eigen::Index k = 0; k < ramp_steps; ++k) {
      auto v = x.head(m), q = x.tail(m);
      a = loads.Q.col(k);
      a.noalias() -= Ck * v;
      a.noalias() -= Kk * q;
      ramped(k + 1, C1, K1);
      S1.noalias() = h * C1 + h * h * K1;
      S1.diagonal().array() += 1.0;
      lu1.compute(S1);
      b = v + h * a + h * loads.Q.col(k + 1);
      b.noalias() -= (h * h) * (K1 * v);
      b.noalias() -= h * (K1 * q);
      vnew = lu1.solve(b);
      q += h * (v + vnew);
      v = vnew;
      r.qd.col(k + 1) = v;
      r.q.col(k + 1) = q;
      Ck.swap(C1);
      Kk.swap(K1);
    }
  }
  // After the ramp the recursion is one m × 2m product per step, no allocation.
  for (Eigen::Index k = ramp_steps; k + 1 < nt; ++k) {
    vnew.noalias() = A * x;
    vnew += r.qd.col(k + 1);
    x.tail(m) += h * (x.head(m) + vnew);
    x.head(m) = vnew;
    r.qd.col(k + 1) = x.head(m);
    r.q.col(k + 1) = x.tail(m);
  }
  // q̈ = Q − C q̇ − K q, in Q's storage, by column blocks (the ramp's columns with their own
  // matrices).
  r.qdd = std::move(loads.Q);
  const auto acc_blocks = static_cast<std::size_t>((nt + 4 * kBlock - 1) / (4 * kBlock));
  parallel_for(acc_blocks, threads, [&](std::size_t b) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(b) * 4 * kBlock, nc = std::min(4 * kBlock, nt - c0);
    r.qdd.middleCols(c0, nc).noalias() -= Ct * r.qd.middleCols(c0, nc);
    r.qdd.middleCols(c0, nc).noalias() -= Kt * r.q.middleCols(c0, nc);
  });
  // On the ramp's columns the aeroelastic terms were r C_ae, r² K_ae, not the full-wind ones.
  if (ramp_steps > 0)
    for (Eigen::Index k = 0; k <= ramp_steps; ++k) {
      const double rr = wind_ramp_factor(static_cast<double>(k) * loads.dt_s, loads.ramp_s);
      r.qdd.col(k).noalias() += (1 - rr) * (loads.C_ae * r.qd.col(k));
      r.qdd.col(k).noalias() += (1 - rr * rr) * (loads.K_ae * r.q.col(k));
    }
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
