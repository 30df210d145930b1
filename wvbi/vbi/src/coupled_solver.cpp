// Newmark integration of paper Eq. (17) with the vehicles condensed on their wheel contacts and
// a Woodbury update of the pre-factored bridge block (docs/vbi.md, "Solution per step").
//
// Per contact c (a wheel DOF z_j tied to the road point u_c = a_cᵀ q_b + r_c through the lower
// suspension k_c, c_c), with ẋ = V the wheel's speed along X:
//   u̇_c = a_cᵀ q̇_b + V a_c'ᵀ q_b + V r_c'            (the road point moves with the deck)
//   ρ_c = k_c u_c + c_c u̇_c                           (drive of the road on the vehicle)
//   T_c = k_c (z_j − u_c) + c_c (ż_j − u̇_c)           (tension of the lower suspension)
// Vehicle: M_v z̈ + C_v ż + K_v z = g + f_w + Σ e_j ρ_c  (K_v, C_v hold the lower springs)
// Bridge:  q̈ + C' q̇ + K' q = Q + Σ a_c T_c            (the tyre pulls the deck by T_c)
// With Newmark, z = z0 + A_v⁻¹ E ρ, T = t0 − H ρ (H = I − K̂ Eᵀ A_v⁻¹ E, constant) and
// ρ = Wᵀ q + ρ0 with W_c = k̂_c a_c + c_c V a_c', so that
//   (A_b + U H Wᵀ) q = R_b + U (t0 − H ρ0),
// solved with A_b⁻¹ precomputed (and premultiplied into the shape tables) and a capacitance
// matrix I + H̄ W̄ᵀ A_b⁻¹ Ū of the size of the distinct contact columns on the deck: the two
// lateral contacts of an axle have the same a_c and W_c, so U = Ū Sᵀ, W = W̄ Sᵀ and
// U H Wᵀ = Ū H̄ W̄ᵀ with H̄ = Sᵀ H S (6 columns per 13-DOF truck instead of 8 contacts).
#include "wvbi/vbi/coupled_solver.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "coupled_setup.hpp"
#include "meshio/memory_budget.hpp"
#include "small_lu.hpp"
#include "stencil_sums.hpp"

namespace wvbi::vbi {

namespace {

// The capacitance system is solved to this relative residual (else refactored exactly).
constexpr double kCapacitanceTolerance = 1e-13;
constexpr int kMaxRefinements = 12;
// The wind ramp's fixed point on the aeroelastic surplus (relative change of q per sweep).
constexpr double kRampTolerance = 1e-14;
constexpr int kMaxRampSweeps = 50;

using detail::Contact;
using detail::MovingForce;
using detail::VehicleRun;

}  // namespace

RunResult run_coupled(const Scenario& sc, const SolverOptions& opt) {
  if (!sc.basis) throw std::invalid_argument("vbi: no modal basis");
  const modal::ModalBasis& basis = *sc.basis;
  const auto m = static_cast<Eigen::Index>(basis.num_modes_stored());
  const double dt = opt.dt_s;
  if (!(dt > 0)) throw std::invalid_argument("vbi: dt_s must be > 0");
  const double gam = opt.newmark_gamma, bet = opt.newmark_beta;
  if (!(bet > 0) || !(gam >= 0.5) || !(bet >= 0.25 * (0.5 + gam) * (0.5 + gam) - 1e-15))
    throw std::invalid_argument(fmt::format(
        "vbi: Newmark gamma = {}, beta = {} are not unconditionally stable (need gamma >= 1/2, beta >= (gamma + "
        "1/2)^2 / 4)",
        gam, bet));
  const double a0 = 1 / (bet * dt * dt), a1 = gam / (bet * dt), a2 = 1 / (bet * dt), a3 = 1 / (2 * bet) - 1,
               a4 = gam / bet - 1, a5 = dt / 2 * (gam / bet - 2);

  const detail::BridgeBlock bridge = detail::bridge_block(sc, a0, a1);
  const Eigen::MatrixXd &Cb = bridge.Cb, &Kb = bridge.Kb, &Abinv = bridge.Abinv;
  const std::vector<Eigen::MatrixXd> &phi_tab = bridge.phi_tab, &abinv_tab = bridge.abinv_tab;
  const buffeting::ModalWindLoads* dw = sc.deck_wind;

  detail::VehicleSetup setup = detail::prepare_vehicles(sc, dt, a0, a1);
  std::vector<detail::VehicleRun>& runs = setup.runs;
  const int last_step = setup.last_step;
  const std::size_t total_contacts = setup.total_contacts;
  auto step_index = [dt](double steps_d, const std::string& what) {
    return detail::step_index(steps_d, dt, what);
  };

  const int steps = opt.end_time_s > 0 ? step_index(std::floor(opt.end_time_s / dt + 1e-9), "the end time") + 1
                                        : last_step + 1;
  if (dw && (static_cast<double>(dw->Q.cols() - 1) * dw->dt_s < (steps - 1) * dt - 1e-9))
    throw std::invalid_argument(fmt::format("vbi: the deck wind covers {:.6g} s, the run needs {:.6g} s",
                                            static_cast<double>(dw->Q.cols() - 1) * dw->dt_s, (steps - 1) * dt));

  // Up-front memory estimate (issue 10): the deck's modal and monitor histories and every
  // vehicle's histories (doubles), as much again for the in-memory HDF5 image of the writer.
  {
    double per_step = 1.0 + static_cast<double>(m) + 6.0 * static_cast<double>(sc.monitor_nodes.size());
    double vehicle_values = 0;
    for (const VehicleRun& r : runs)
      vehicle_values += static_cast<double>(std::max(0, std::min(r.s1, steps - 1) - r.s0 + 1)) *
                        (static_cast<double>(r.pass->model.num_dofs() + 2 * r.pass->model.wheels.size()) + 13.0);
    meshio::require_memory(2.0 * sizeof(double) * (per_step * steps + vehicle_values),
                           fmt::format("this crossing ({} steps of {:.3g} s, {} modes, {} vehicles)", steps, dt, m,
                                       runs.size()),
                           "coarsen dt_s, shorten end_time_s or monitor fewer nodes");
  }

  RunResult res;
  res.dt_s = dt;
  res.steps = steps;
  res.t_s = Eigen::VectorXd::LinSpaced(steps, 0.0, (steps - 1) * dt);
  res.q_b.setZero(steps, m);
  const auto nmon = static_cast<Eigen::Index>(sc.monitor_nodes.size());
  Eigen::MatrixXd phi_mon(6 * nmon, m);
  for (Eigen::Index i = 0; i < nmon; ++i) {
    const int node = sc.monitor_nodes[static_cast<std::size_t>(i)];
    if (node < 0 || node >= static_cast<int>(basis.num_nodes()))
      throw std::invalid_argument(fmt::format("vbi: monitor node index {} out of range", node));
    phi_mon.middleRows(6 * i, 6) = basis.shapes.middleCols(6 * node, 6).transpose();
  }
  res.monitor.setZero(steps, 6 * nmon);
  res.vehicles.resize(runs.size());
  for (std::size_t v = 0; v < runs.size(); ++v) {
    VehicleRun& r = runs[v];
    r.s1 = std::min(r.s1, steps - 1);
    VehicleHistory& h = res.vehicles[v];
    h.first_step = r.s0;
    h.steps = std::max(0, r.s1 - r.s0 + 1);
    const auto ns = static_cast<Eigen::Index>(h.steps);
    const auto nw = static_cast<Eigen::Index>(r.pass->model.wheels.size());
    h.t_s.setZero(ns);
    h.x_ref_m.setZero(ns);
    h.q.setZero(ns, r.pass->model.num_dofs());
    h.Fz_n.setZero(ns, nw);
    h.Fy_n.setZero(ns, nw);
    for (Eigen::VectorXd* vec : {&h.U_r_mps, &h.psi_rad, &h.side_force_n, &h.across_wind_local_mps}) vec->setZero(ns);
    h.wind_load.setZero(ns, 6);
    h.on_deck.assign(static_cast<std::size_t>(ns), 0);
    r.hist = &h;
  }

  // Work space for the coupled contacts of one step (at most all contacts at once).
  const auto ncmax = static_cast<Eigen::Index>(std::max<std::size_t>(total_contacts, 1));
  Eigen::MatrixXd U(m, ncmax), Ut(m, ncmax), W(m, ncmax), P(ncmax, ncmax), Cap(ncmax, ncmax);
  Eigen::MatrixXd Sl(m, ncmax);  // d/dx of U's columns
  Eigen::VectorXd s_rhs(ncmax), lam(ncmax), wy(ncmax), wq(ncmax), ucoef(ncmax);
  // The wheels of an axle share x: the lateral columns of the second wheel are those of the
  // first, and inside a 2-node element the first four entries of a vertical stencil (the Hermite
  // UZ part) do not depend on y_rel, so their sums serve both wheels (head_* below).
  Eigen::VectorXd head_u(m), head_s(m), head_ut(m);
  Stencil head_stencil;
  std::vector<int> piv(static_cast<std::size_t>(ncmax));
  struct Owner {  // the contacts of a column: one, or a lateral pair (partner >= 0)
    int vehicle, contact, partner;
    bool operator==(const Owner&) const = default;
  };
  std::vector<Owner> owner(static_cast<std::size_t>(ncmax)), cap_owner(static_cast<std::size_t>(ncmax));
  int cap_n = 0;               // size of the factored capacitance matrix (0: none)
  bool refresh_next = true;
  Eigen::VectorXd tmp_m(m), resid(ncmax);
  // out = H̄ in: block-diagonal, one block per vehicle on the deck.
  auto apply_H = [&](const Eigen::VectorXd& in, Eigen::VectorXd& out) {
    for (const VehicleRun& r : runs)
      if (r.ncols > 0)
        out.segment(r.col0, r.ncols).noalias() =
            r.Hbar.topLeftCorner(r.ncols, r.ncols).lazyProduct(in.segment(r.col0, r.ncols));
  };

  // λ = (I + H̄ W̄ᵀ Ũ)⁻¹ s_rhs for this step's nc columns (owner[0..nc) set).
  auto solve_capacitance = [&](int nc) {
    const bool same_set = nc == cap_n && std::equal(owner.begin(), owner.begin() + nc, cap_owner.begin());
    bool solved = false;
    if (same_set && !refresh_next) {
      // The capacitance matrix changes little from step to step (the contacts move by VΔt):
      // refine with the factors of a recent one, the exact matrix applied matrix-free.
      lam.head(nc) = s_rhs.head(nc);
      lu_solve(Cap, nc, piv, lam.head(nc));
      const double target = kCapacitanceTolerance * std::max(s_rhs.head(nc).norm(), 1e-300);
      for (int it = 0; it < kMaxRefinements; ++it) {
        tmp_m.noalias() = Ut.leftCols(nc) * lam.head(nc);
        wy.head(nc).noalias() = W.leftCols(nc).transpose() * tmp_m;
        apply_H(wy, resid);
        resid.head(nc) = s_rhs.head(nc) - lam.head(nc) - resid.head(nc);
        ++res.capacitance_iterations;
        if (resid.head(nc).norm() <= target) {
          solved = true;
          refresh_next = it >= 7;  // a sweep costs ~1/30 of a factorisation
          break;
        }
        lu_solve(Cap, nc, piv, resid.head(nc));
        lam.head(nc) += resid.head(nc);
      }
    }
    if (!solved) {  // factor the exact capacitance matrix of this step
      P.topLeftCorner(nc, nc).noalias() = W.leftCols(nc).transpose() * Ut.leftCols(nc);
      for (const VehicleRun& r : runs)
        if (r.ncols > 0)
          Cap.block(r.col0, 0, r.ncols, nc).noalias() =
              r.Hbar.topLeftCorner(r.ncols, r.ncols).lazyProduct(P.block(r.col0, 0, r.ncols, nc));
      Cap.topLeftCorner(nc, nc).diagonal().array() += 1.0;
      lu_factor(Cap, nc, piv);
      ++res.capacitance_factorisations;
      cap_n = nc;
      std::copy(owner.begin(), owner.begin() + nc, cap_owner.begin());
      refresh_next = false;
      lam.head(nc) = s_rhs.head(nc);
      lu_solve(Cap, nc, piv, lam.head(nc));
    }
  };

  Eigen::VectorXd q = Eigen::VectorXd::Zero(m), qd = Eigen::VectorXd::Zero(m), qdd = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd Qt = Eigen::VectorXd::Zero(m), Rb(m), ahat_b(m), vhat_b(m), y(m), qn(m);
  Eigen::VectorXd q_pred(m), qd_pred(m), q_prev(m), dq(m), dforce(m), dqn(m);  // the wind ramp's sweeps
  auto deck_load = [&](double t, Eigen::VectorXd& out) {
    if (!dw) return out.setZero(), void();
    if (dw->Q.cols() == 1) return out = dw->Q.col(0), void();
    const double s = t / dw->dt_s;
    const double i = std::clamp(std::floor(s), 0.0, static_cast<double>(dw->Q.cols() - 2));
    const auto k = static_cast<Eigen::Index>(i);
    const double f = s - i;
    out = (1 - f) * dw->Q.col(k) + f * dw->Q.col(k + 1);
  };
  deck_load(0.0, Qt);
  if (dw && opt.bridge_static_start) q = Kb.partialPivLu().solve(Qt);
  // The initial acceleration of the bridge from its equation (0 in static equilibrium).
  qdd = Qt;
  qdd.noalias() -= Kb * q;

  auto wind_of = [&](int v, VehicleRun& r, double t, double x_ref) {
    r.wind = VehicleWindSample{};
    if (sc.vehicle_wind) sc.vehicle_wind(v, t, x_ref, r.wind);
    const auto& map = r.pass->model.wind_load_map;
    if (map.size() > 0) r.fw.noalias() = map * r.wind.load_local;
  };
  auto road_at = [&](const Contact& c, double xw, double& rr, double& rs) {
    if (c.road) c.road->eval(xw, rr, rs);
    else rr = rs = 0;
  };
  auto record = [&](VehicleRun& r, int step, double t, double x_ref) {
    VehicleHistory& h = *r.hist;
    const auto row = static_cast<Eigen::Index>(step - r.s0);
    h.t_s[row] = t;
    h.x_ref_m[row] = x_ref;
    if (h.q.cols() > 0) h.q.row(row) = r.z.transpose();
    for (std::size_t c = 0; c < r.contacts.size(); ++c) {
      const Contact& ct = r.contacts[c];
      (ct.vertical ? h.Fz_n : h.Fy_n)(row, ct.wheel) = -r.T[static_cast<Eigen::Index>(c)];
    }
    for (const MovingForce& f : r.forces) h.Fz_n(row, f.wheel) = f.force_n;
    h.U_r_mps[row] = r.wind.relative_speed_mps;
    h.psi_rad[row] = r.wind.relative_angle_rad;
    h.side_force_n[row] = r.wind.side_force_n;
    h.across_wind_local_mps[row] = r.wind.across_wind_local_mps;
    h.wind_load.row(row) = r.wind.load_local.transpose();
    h.on_deck[static_cast<std::size_t>(row)] = r.on_deck ? 1 : 0;
  };
  // A vehicle enters at rest on its springs on the rigid approach: K_v z = g + f_w + Σ e k r.
  auto enter = [&](int v, VehicleRun& r, double t) {
    const vehicle::VehicleModel& vm = r.pass->model;
    const double x_ref = r.x_entry_ref + r.pass->speed_mps * (t - r.t_entry);
    wind_of(v, r, t, x_ref);
    const int n = vm.num_dofs();
    r.on_deck = false;
    if (n > 0) {
      Eigen::VectorXd f = vm.gravity_load + r.fw, fdyn = f;
      for (const Contact& c : r.contacts) {
        double rr, rs;
        road_at(c, x_ref + r.dir * c.x_local, rr, rs);
        f[c.dof] += c.k * rr;
        fdyn[c.dof] += c.k * rr + c.c * r.pass->speed_mps * rs;
      }
      r.z = vm.K.fullPivLu().solve(f);
      r.zd.setZero();
      r.zdd = vm.M.fullPivLu().solve(fdyn - vm.K * r.z);
      for (std::size_t c = 0; c < r.contacts.size(); ++c) {
        const Contact& ct = r.contacts[c];
        double rr, rs;
        road_at(ct, x_ref + r.dir * ct.x_local, rr, rs);
        r.T[static_cast<Eigen::Index>(c)] = ct.k * (r.z[ct.dof] - rr) - ct.c * r.pass->speed_mps * rs;
      }
    }
    for (const Contact& c : r.contacts) r.on_deck = r.on_deck || r.line->contains(x_ref + r.dir * c.x_local);
    for (const MovingForce& f : r.forces) r.on_deck = r.on_deck || r.line->contains(x_ref + r.dir * f.x_local);
    record(r, r.s0, t, x_ref);
  };

  if (m > 0) res.q_b.row(0) = q.transpose();  // m == 0 (rigid deck): no storage to index
  if (nmon > 0) res.monitor.row(0).noalias() = (phi_mon * q).transpose();
  for (std::size_t v = 0; v < runs.size(); ++v)
    if (runs[v].s0 == 0 && runs[v].s1 >= 0) enter(static_cast<int>(v), runs[v], 0.0);

  const bool coupled = opt.scheme == Scheme::Coupled;
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  for (int step = 1; step < steps; ++step) {
    const double t = step * dt;
    deck_load(t, Qt);
    ahat_b.noalias() = a0 * q + a2 * qd + a3 * qdd;
    vhat_b.noalias() = a1 * q + a4 * qd + a5 * qdd;
    Rb = Qt + ahat_b;
    Rb.noalias() += Cb * vhat_b;
    const bool in_ramp = dw && t < dw->ramp_s;
    const double rr = in_ramp ? buffeting::wind_ramp_factor(t, dw->ramp_s) : 1.0;
    if (in_ramp) {
      // Inside the wind ramp the aeroelastic terms are r C_ae, r² K_ae (modal_wind_loads.hpp);
      // Cb, Kb hold the full-wind ones, so their surplus F(q) = (1 − r) C_ae q̇ + (1 − r²) K_ae q,
      // q̇ = a1 q − v̂, enters as a load: here at the predictor, then solved for below.
      q_pred = q + dt * qd + (0.5 * dt * dt) * qdd;
      qd_pred = a1 * q_pred - vhat_b;
      Rb.noalias() += (1 - rr) * (dw->C_ae * qd_pred);
      Rb.noalias() += (1 - rr * rr) * (dw->K_ae * q_pred);
    }
    y.noalias() = Abinv * Rb;

    int nc = 0, ncontacts = 0;  // coupled columns and contacts on the deck in this step
    for (std::size_t v = 0; v < runs.size(); ++v) {
      VehicleRun& r = runs[v];
      r.ncols = 0;
      if (step <= r.s0 || step > r.s1) continue;
      const vehicle::VehicleModel& vm = r.pass->model;
      const double V = r.pass->speed_mps;
      const double x_ref = r.x_entry_ref + V * (t - r.t_entry);
      const Eigen::MatrixXd& ptab = phi_tab[static_cast<std::size_t>(r.line_index)];
      const Eigen::MatrixXd& atab = abinv_tab[static_cast<std::size_t>(r.line_index)];
      wind_of(static_cast<int>(v), r, t, x_ref);
      r.on_deck = false;
      if (vm.num_dofs() > 0) {
        r.ahat.noalias() = a0 * r.z + a2 * r.zd + a3 * r.zdd;
        r.vhat.noalias() = a1 * r.z + a4 * r.zd + a5 * r.zdd;
        r.Rv = vm.gravity_load + r.fw;
        r.Rv.noalias() += vm.M * r.ahat;
        r.Rv.noalias() += vm.C * r.vhat;
        r.z0.noalias() = r.Avinv * r.Rv;
      }
      double head_x = std::numeric_limits<double>::quiet_NaN(), lateral_x = head_x;
      int lateral_slot = -1;
      std::size_t lateral_contact = 0;
      r.col0 = nc;
      for (const int contact : r.order) {
        const auto c = static_cast<std::size_t>(contact);
        const Contact& ct = r.contacts[c];
        const auto ci = static_cast<Eigen::Index>(c);
        const double xw = x_ref + r.dir * ct.x_local;
        double rr, rs;
        road_at(ct, xw, rr, rs);
        r.rho0[ci] = ct.k * rr + ct.c * V * rs;
        r.t0[ci] = ct.khat * r.z0[ct.dof] - ct.c * r.vhat[ct.dof];
        r.slot[c] = -1;
        if (!r.line->contains(xw)) continue;
        r.on_deck = true;
        ++ncontacts;
        int col = nc;
        if (ct.vertical) {
          const Stencil s = r.line->vertical(xw, ct.y_rel);
          const int head = s.count == 6 ? 4 : 0;
          if (head > 0 && !(head_x == xw && same_head(s, head_stencil, head))) {
            apply_range(s, 0, head, ptab, head_u, head_s);
            apply_range(s, 0, head, atab, head_ut);
            head_x = xw;
            head_stencil = s;
          }
          if (head > 0) {
            U.col(nc) = head_u;
            Sl.col(nc) = head_s;
            Ut.col(nc) = head_ut;
          } else {
            U.col(nc).setZero();
            Sl.col(nc).setZero();
            Ut.col(nc).setZero();
          }
          accumulate_range(s, head, s.count, ptab, U.col(nc), Sl.col(nc));
          accumulate_range(s, head, s.count, atab, Ut.col(nc));
        } else if (lateral_slot >= 0 && lateral_x == xw) {
          const Contact& first = r.contacts[lateral_contact];
          if (first.khat == ct.khat && first.c == ct.c) {
            col = lateral_slot;  // the same a_c and W_c: U H Wᵀ has one column for both
          } else {
            U.col(nc) = U.col(lateral_slot);
            Sl.col(nc) = Sl.col(lateral_slot);
            Ut.col(nc) = Ut.col(lateral_slot);
          }
        } else {
          const Stencil s = r.line->lateral(xw, r.dir);
          apply(s, ptab, U.col(nc), Sl.col(nc));
          apply(s, atab, Ut.col(nc));
          lateral_x = xw;
          lateral_slot = nc;
          lateral_contact = c;
        }
        if (col == nc) {
          W.col(nc) = ct.khat * U.col(nc) + (ct.c * V) * Sl.col(nc);
          owner[static_cast<std::size_t>(nc)] = {static_cast<int>(v), static_cast<int>(c), -1};
          ++nc;
        } else {
          owner[static_cast<std::size_t>(col)].partner = static_cast<int>(c);
        }
        r.rho0[ci] -= ct.c * U.col(col).dot(vhat_b);
        r.slot[c] = col;
      }
      r.ncols = nc - r.col0;
      if (r.ncols > 0) {  // H̄(a, b) = Σ H(c, d) over the contacts c of column a, d of column b
        auto Hb = r.Hbar.topLeftCorner(r.ncols, r.ncols);
        Hb.setZero();
        for (std::size_t c = 0; c < r.contacts.size(); ++c)
          for (std::size_t d = 0; d < r.contacts.size(); ++d)
            if (r.slot[c] >= 0 && r.slot[d] >= 0)
              Hb(r.slot[c] - r.col0, r.slot[d] - r.col0) += r.H(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(d));
      }
      for (const MovingForce& f : r.forces) {
        const double xw = x_ref + r.dir * f.x_local;
        if (!r.line->contains(xw)) continue;
        r.on_deck = true;
        accumulate(r.line->vertical(xw, f.y_rel), atab, -f.force_n, y);
      }
      if (!r.contacts.empty()) {
        if (coupled) r.u.noalias() = r.t0 - r.H * r.rho0;
        else r.u = r.T;  // staggered: the previous step's tensions
        ucoef.segment(r.col0, r.ncols).setZero();
        for (std::size_t c = 0; c < r.contacts.size(); ++c)
          if (r.slot[c] >= 0) ucoef[r.slot[c]] += r.u[static_cast<Eigen::Index>(c)];
      }
    }
    if (nc > 0) y.noalias() += Ut.leftCols(nc) * ucoef.head(nc);
    res.max_coupled_contacts = std::max(res.max_coupled_contacts, ncontacts);
    res.max_coupled_columns = std::max(res.max_coupled_columns, nc);

    // v ← v − Ũ λ with (I + H̄ W̄ᵀ Ũ) λ = H̄ W̄ᵀ v, H̄ block-diagonal per vehicle: the contacts'
    // share of the step's solve, once A_b⁻¹ has been applied.
    auto contact_correction = [&](Eigen::VectorXd& v) {
      if (!coupled || nc == 0) return;
      wy.head(nc).noalias() = W.leftCols(nc).transpose() * v;
      apply_H(wy, s_rhs);
      solve_capacitance(nc);
      v.noalias() -= Ut.leftCols(nc) * lam.head(nc);
    };
    qn = y;
    contact_correction(qn);
    if (in_ramp) {
      // The step's equation with the ramped aeroelastic terms, (A − D) q = b + F0, by fixed point
      // on D from the predictor: q ← q + S D (q − q_prev), S the step's solve (A_b⁻¹ and the
      // capacitance correction). Contraction ≈ ‖(Δt/2) C_ae + (Δt²/4) K_ae‖: a few sweeps.
      q_prev = q_pred;
      bool converged = false;
      for (int it = 0; it < kMaxRampSweeps && !converged; ++it) {
        dq = qn - q_prev;
        dforce.noalias() = ((1 - rr) * a1) * (dw->C_ae * dq);
        dforce.noalias() += (1 - rr * rr) * (dw->K_ae * dq);
        dqn.noalias() = Abinv * dforce;
        contact_correction(dqn);
        q_prev = qn;
        qn += dqn;
        converged = dqn.norm() <= kRampTolerance * std::max(qn.norm(), 1e-300);
      }
      if (!converged)
        throw std::runtime_error(fmt::format(
            "vbi: at t = {:.6g} s inside the wind ramp the aeroelastic terms do not converge in {} sweeps "
            "(too strong for dt_s = {:.3g} s): reduce dt_s",
            t, kMaxRampSweeps, dt));
    }

    // Vehicles from the new bridge state; Newmark updates.
    if (nc > 0) wq.head(nc).noalias() = W.leftCols(nc).transpose() * qn;
    for (std::size_t v = 0; v < runs.size(); ++v) {
      VehicleRun& r = runs[v];
      if (step < r.s0 || step > r.s1) continue;
      const double x_ref = r.x_entry_ref + r.pass->speed_mps * (t - r.t_entry);
      if (step == r.s0) {
        enter(static_cast<int>(v), r, t);
        continue;
      }
      if (!r.contacts.empty()) {
        r.rho = r.rho0;
        for (std::size_t c = 0; c < r.contacts.size(); ++c)
          if (r.slot[c] >= 0) r.rho[static_cast<Eigen::Index>(c)] += wq[r.slot[c]];
        r.T = r.t0;
        r.T.noalias() -= r.H * r.rho;
        r.zn = r.z0;
        r.zn.noalias() += r.AvinvE * r.rho;
        r.zdd = a0 * r.zn - r.ahat;
        r.zd = a1 * r.zn - r.vhat;
        r.z = r.zn;
      }
      record(r, step, t, x_ref);
    }
    qdd = a0 * qn - ahat_b;
    qd = a1 * qn - vhat_b;
    q = qn;
    if (m > 0) res.q_b.row(step) = q.transpose();
    if (nmon > 0) res.monitor.row(step).noalias() = (phi_mon * q).transpose();
  }
  res.loop_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.loop_cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  return res;
}

}  // namespace wvbi::vbi
