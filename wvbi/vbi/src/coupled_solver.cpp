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

#include "wvbi/buffeting/buffeting_config.hpp"  // modal_damping

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "meshio/memory_budget.hpp"
#include "small_lu.hpp"
#include "stencil_sums.hpp"

namespace wvbi::vbi {

namespace {

// The capacitance system is solved to this relative residual (else refactored exactly).
constexpr double kCapacitanceTolerance = 1e-13;
constexpr int kMaxRefinements = 12;

struct Contact {
  int wheel = 0;
  bool vertical = true;
  int dof = 0;
  double k = 0, c = 0, khat = 0;
  double x_local = 0;     // wheel x_m (vehicle axes)
  double y_rel = 0;       // global y of the wheel minus the girder's centroid y
  const RoadLine* road = nullptr;  // vertical contacts only; nullptr: smooth
};

struct MovingForce {   // a wheel without a DOF: a constant force on the deck
  int wheel = 0;
  double force_n = 0;  // downwards
  double x_local = 0, y_rel = 0;
};

struct VehicleRun {
  const VehiclePass* pass = nullptr;
  const DeckLine* line = nullptr;
  int line_index = 0;
  double dir = 1, x_entry_ref = 0, t_entry = 0;
  int s0 = 0, s1 = 0;  // first and last step on the road
  std::vector<Contact> contacts;
  std::vector<MovingForce> forces;
  Eigen::MatrixXd Avinv, AvinvE, H;
  Eigen::VectorXd z, zd, zdd, zn, Rv, ahat, vhat, z0, fw;
  Eigen::VectorXd rho0, t0, rho, T, u;
  std::vector<int> slot;  // contact -> coupled column in this step (-1: off the deck)
  std::vector<int> order;  // contacts by x along the vehicle, vertical first: an axle's wheels adjacent
  // This step's coupled columns [col0, col0 + ncols) and H on them, H̄ = Sᵀ H S (S: contacts to
  // columns; a lateral wheel pair with the same a_c and W_c shares one column).
  int col0 = 0, ncols = 0;
  Eigen::MatrixXd Hbar;
  VehicleWindSample wind;
  VehicleHistory* hist = nullptr;
  bool on_deck = false;
};

void check_road(const RoadLine* road, double x0, double x1, const std::string& lane, int vehicle) {
  if (!road || road->empty()) return;
  if (road->dx_m <= 0 || road->r_m.size() < 2)
    throw std::invalid_argument(fmt::format("vbi: lane '{}': a road profile needs dx_m > 0 and two samples", lane));
  const double tol = 1e-9 * std::max(1.0, std::abs(x1 - x0));
  if (x0 < road->x0_m - tol || x1 > road->x_end() + tol)
    throw std::invalid_argument(fmt::format(
        "vbi: lane '{}': vehicle {} travels x = {:.6g} .. {:.6g} m, but the road profile covers only {:.6g} .. "
        "{:.6g} m (approach slabs included)",
        lane, vehicle, x0, x1, road->x0_m, road->x_end()));
}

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

  // Bridge block: M = I, C' = 2ζω + C_ae, K' = ω² + K_ae.
  Eigen::MatrixXd Cb = Eigen::MatrixXd::Zero(m, m), Kb = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd zeta;
  try {
    zeta = buffeting::modal_damping(sc.damping_ratio, m);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("vbi: " + std::string(e.what()));
  }
  for (Eigen::Index i = 0; i < m; ++i) {
    Cb(i, i) = 2 * zeta[i] * basis.omega_rad_s[i];
    Kb(i, i) = basis.omega_rad_s[i] * basis.omega_rad_s[i];
  }
  const buffeting::ModalWindLoads* dw = sc.deck_wind;
  if (dw) {
    if (dw->Q.rows() != m || dw->C_ae.rows() != m || dw->C_ae.cols() != m || dw->K_ae.rows() != m ||
        dw->K_ae.cols() != m)
      throw std::invalid_argument(fmt::format("vbi: the deck wind has {} modes (Q), C_ae {}x{}, K_ae {}x{}; the modal "
                                              "basis has {}",
                                              dw->Q.rows(), dw->C_ae.rows(), dw->C_ae.cols(), dw->K_ae.rows(),
                                              dw->K_ae.cols(), m));
    if (!(dw->dt_s > 0) || dw->Q.cols() < 1) throw std::invalid_argument("vbi: the deck wind has no time steps");
    Cb += dw->C_ae;
    Kb += dw->K_ae;
  }
  const Eigen::MatrixXd Ab = Kb + a1 * Cb + a0 * Eigen::MatrixXd::Identity(m, m);
  const Eigen::PartialPivLU<Eigen::MatrixXd> Ab_lu(Ab);
  const Eigen::MatrixXd Abinv = Ab_lu.inverse();
  if (!Abinv.allFinite()) throw std::invalid_argument("vbi: the bridge's Newmark matrix is singular");

  std::vector<Eigen::MatrixXd> phi_tab, abinv_tab;
  for (const DeckLine& line : sc.deck_lines) {
    phi_tab.push_back(line.shape_table(basis));
    abinv_tab.push_back(Abinv * phi_tab.back());
  }

  // Vehicles: timeline, contacts, condensed blocks.
  std::vector<VehicleRun> runs(sc.vehicles.size());
  // A step index from a time / dt in double: a tiny dt or a very slow vehicle must be refused
  // with the figure, not wrap an int.
  auto step_index = [&](double steps_d, const std::string& what) {
    constexpr double kMaxSteps = 1.0e9;
    if (!(steps_d >= 0 && steps_d < kMaxSteps))
      throw std::invalid_argument(fmt::format(
          "vbi: {} falls at step {:.3g} of dt = {:.3g} s; at most {:.0e} steps (coarsen dt_s, or check "
          "the vehicle speed and entry time)", what, steps_d, dt, kMaxSteps));
    return static_cast<int>(steps_d);
  };
  int last_step = 0;
  std::size_t total_contacts = 0;
  for (std::size_t v = 0; v < sc.vehicles.size(); ++v) {
    const VehiclePass& p = sc.vehicles[v];
    const vehicle::VehicleModel& vm = p.model;
    VehicleRun& r = runs[v];
    r.pass = &p;
    if (p.lane < 0 || p.lane >= static_cast<int>(sc.lanes.size()))
      throw std::invalid_argument(fmt::format("vbi: vehicle {} is on lane {}, there are {}", v, p.lane, sc.lanes.size()));
    const Lane& lane = sc.lanes[static_cast<std::size_t>(p.lane)];
    if (lane.deck_line < 0 || lane.deck_line >= static_cast<int>(sc.deck_lines.size()))
      throw std::invalid_argument(fmt::format("vbi: lane '{}' refers to deck line {}", lane.name, lane.deck_line));
    r.line_index = lane.deck_line;
    r.line = &sc.deck_lines[static_cast<std::size_t>(lane.deck_line)];
    if (!(std::abs(p.speed_mps) > 0)) throw std::invalid_argument(fmt::format("vbi: vehicle {} has no speed", v));
    if (vm.wheels.empty() || vm.static_wheel_load_n.size() != vm.wheels.size())
      throw std::invalid_argument(fmt::format("vbi: vehicle {} ('{}') has {} wheels and {} static loads", v, vm.name,
                                              vm.wheels.size(), vm.static_wheel_load_n.size()));
    r.dir = p.speed_mps > 0 ? 1.0 : -1.0;
    double xmin = vm.wheels.front().x_m, xmax = xmin;
    for (const auto& w : vm.wheels) xmin = std::min(xmin, w.x_m), xmax = std::max(xmax, w.x_m);
    const double near_edge = r.dir > 0 ? r.line->x_start() : r.line->x_end();
    const double far_edge = r.dir > 0 ? r.line->x_end() : r.line->x_start();
    r.x_entry_ref = near_edge - r.dir * (sc.approach_length_m + xmax);
    const double exit_ref = far_edge + r.dir * (sc.approach_length_m - xmin);  // rear wheel at the slab's end
    r.t_entry = p.entry_time_s;
    r.s0 = step_index(std::ceil(p.entry_time_s / dt - 1e-9), fmt::format("vehicle {}'s entry", v));
    r.s1 = step_index(std::floor((p.entry_time_s + std::abs(exit_ref - r.x_entry_ref) / std::abs(p.speed_mps)) / dt + 1e-9),
                      fmt::format("vehicle {}'s exit", v));
    last_step = std::max(last_step, r.s1);
    // Wheel travel for the road check.
    const double xa = std::min(r.x_entry_ref, exit_ref) + std::min(r.dir * xmin, r.dir * xmax);
    const double xb = std::max(r.x_entry_ref, exit_ref) + std::max(r.dir * xmin, r.dir * xmax);
    check_road(&lane.road_minus_y, xa, xb, lane.name, static_cast<int>(v));
    check_road(&lane.road_plus_y, xa, xb, lane.name, static_cast<int>(v));

    const int n = vm.num_dofs();
    for (std::size_t w = 0; w < vm.wheels.size(); ++w) {
      const vehicle::WheelContact& wc = vm.wheels[w];
      const double y_side = r.dir * wc.y_m;
      const double y_rel = lane.eccentricity_m + y_side;
      const RoadLine* road = y_side > 0 ? &lane.road_plus_y : &lane.road_minus_y;
      if (road->empty()) road = nullptr;
      if (wc.dof_vertical >= n || wc.dof_lateral >= n)
        throw std::invalid_argument(fmt::format("vbi: vehicle '{}' wheel '{}' refers to DOF beyond {}", vm.name, wc.name, n));
      if (wc.dof_vertical < 0) {
        r.forces.push_back({static_cast<int>(w), vm.static_wheel_load_n[w], wc.x_m, y_rel});
      } else {
        r.contacts.push_back({static_cast<int>(w), true, wc.dof_vertical, wc.k_vertical_n_per_m, wc.c_vertical_ns_per_m,
                              wc.k_vertical_n_per_m + a1 * wc.c_vertical_ns_per_m, wc.x_m, y_rel, road});
      }
      if (wc.dof_lateral >= 0 && wc.k_lateral_n_per_m > 0)
        r.contacts.push_back({static_cast<int>(w), false, wc.dof_lateral, wc.k_lateral_n_per_m, wc.c_lateral_ns_per_m,
                              wc.k_lateral_n_per_m + a1 * wc.c_lateral_ns_per_m, wc.x_m, y_rel, nullptr});
    }
    const auto nc = static_cast<Eigen::Index>(r.contacts.size());
    total_contacts += r.contacts.size();
    if (n > 0) {
      if (vm.M.rows() != n || vm.M.cols() != n || vm.C.rows() != n || vm.K.rows() != n || vm.gravity_load.size() != n)
        throw std::invalid_argument(fmt::format("vbi: vehicle '{}': M, C, K, gravity sizes differ", vm.name));
      const Eigen::MatrixXd Av = vm.K + a1 * vm.C + a0 * vm.M;
      r.Avinv = Eigen::PartialPivLU<Eigen::MatrixXd>(Av).inverse();
      const Eigen::FullPivLU<Eigen::MatrixXd> klu(vm.K);
      if (!klu.isInvertible() || !r.Avinv.allFinite())
        throw std::invalid_argument(fmt::format(
            "vbi: vehicle '{}': its stiffness on a fixed road is singular (a DOF without springs?)", vm.name));
      Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, nc);
      for (Eigen::Index c = 0; c < nc; ++c) E(r.contacts[static_cast<std::size_t>(c)].dof, c) = 1;
      r.AvinvE = r.Avinv * E;
      const Eigen::MatrixXd G = E.transpose() * r.AvinvE;
      Eigen::VectorXd khat(nc);
      for (Eigen::Index c = 0; c < nc; ++c) khat[c] = r.contacts[static_cast<std::size_t>(c)].khat;
      r.H = Eigen::MatrixXd::Identity(nc, nc) - khat.asDiagonal() * G;
      if (vm.wind_load_map.size() > 0 && (vm.wind_load_map.rows() != n || vm.wind_load_map.cols() != 6))
        throw std::invalid_argument(fmt::format("vbi: vehicle '{}': wind_load_map is {}x{}, expected {}x6", vm.name,
                                                vm.wind_load_map.rows(), vm.wind_load_map.cols(), n));
    }
    for (Eigen::VectorXd* vec : {&r.z, &r.zd, &r.zdd, &r.zn, &r.Rv, &r.ahat, &r.vhat, &r.z0, &r.fw}) vec->setZero(n);
    for (Eigen::VectorXd* vec : {&r.rho0, &r.t0, &r.rho, &r.T, &r.u}) vec->setZero(nc);
    r.slot.assign(static_cast<std::size_t>(nc), -1);
    r.order.resize(static_cast<std::size_t>(nc));
    std::iota(r.order.begin(), r.order.end(), 0);
    std::stable_sort(r.order.begin(), r.order.end(), [&](int a, int b) {
      const Contact &ca = r.contacts[static_cast<std::size_t>(a)], &cb = r.contacts[static_cast<std::size_t>(b)];
      return ca.x_local != cb.x_local ? ca.x_local < cb.x_local : ca.vertical && !cb.vertical;
    });
    r.Hbar.setZero(nc, nc);
  }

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

  Eigen::VectorXd q = Eigen::VectorXd::Zero(m), qd = Eigen::VectorXd::Zero(m), qdd = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd Qt = Eigen::VectorXd::Zero(m), Rb(m), ahat_b(m), vhat_b(m), y(m), qn(m);
  auto deck_load = [&](double t, Eigen::VectorXd& out) {
    if (!dw) return out.setZero(), void();
    if (dw->Q.cols() == 1) return out = dw->Q.col(0), void();
    const double s = t / dw->dt_s;
    const double i = std::clamp(std::floor(s), 0.0, static_cast<double>(dw->Q.cols() - 2));
    const auto k = static_cast<Eigen::Index>(i);
    const double f = s - i;
    out = (1 - f) * dw->Q.col(k) + f * dw->Q.col(k + 1);
  };
  if (dw && opt.bridge_static_start) {
    deck_load(0.0, Qt);
    q = Kb.partialPivLu().solve(Qt);
  }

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

    if (coupled && nc > 0) {
      // q = y − Ũ λ with (I + H̄ W̄ᵀ Ũ) λ = H̄ W̄ᵀ y, H̄ block-diagonal per vehicle.
      wy.head(nc).noalias() = W.leftCols(nc).transpose() * y;
      apply_H(wy, s_rhs);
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
      qn = y;
      qn.noalias() -= Ut.leftCols(nc) * lam.head(nc);
    } else {
      qn = y;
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
