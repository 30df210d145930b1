// The set-up of a coupled run (coupled_setup.hpp).
#include "coupled_setup.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "wvbi/buffeting/buffeting_config.hpp"  // modal_damping

namespace wvbi::vbi::detail {

namespace {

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

BridgeBlock bridge_block(const Scenario& sc, double a0, double a1) {
  const modal::ModalBasis& basis = *sc.basis;
  const auto m = static_cast<Eigen::Index>(basis.num_modes_stored());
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
  Eigen::MatrixXd Abinv = Ab_lu.inverse();
  if (!Abinv.allFinite()) throw std::invalid_argument("vbi: the bridge's Newmark matrix is singular");

  std::vector<Eigen::MatrixXd> phi_tab, abinv_tab;
  for (const DeckLine& line : sc.deck_lines) {
    phi_tab.push_back(line.shape_table(basis));
    abinv_tab.push_back(Abinv * phi_tab.back());
  }
  return {std::move(Cb), std::move(Kb), std::move(Abinv), std::move(phi_tab), std::move(abinv_tab)};
}

int step_index(double steps_d, double dt, const std::string& what) {
  constexpr double kMaxSteps = 1.0e9;
  if (!(steps_d >= 0 && steps_d < kMaxSteps))
    throw std::invalid_argument(fmt::format(
        "vbi: {} falls at step {:.3g} of dt = {:.3g} s; at most {:.0e} steps (coarsen dt_s, or check "
        "the vehicle speed and entry time)", what, steps_d, dt, kMaxSteps));
  return static_cast<int>(steps_d);
}

VehicleSetup prepare_vehicles(const Scenario& sc, double dt, double a0, double a1) {
  std::vector<VehicleRun> runs(sc.vehicles.size());
  auto step_index = [dt](double steps_d, const std::string& what) {
    return detail::step_index(steps_d, dt, what);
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
  return {std::move(runs), last_step, total_contacts};
}

}  // namespace wvbi::vbi::detail
