// Coupled-solver benchmark (docs/performance.md, "vbi"): one crossing of a 1287-m deck with 74
// modes by the 13-DOF truck at Δt = 0.01 s with the deck wind forces on (Q, C_ae, K_ae), and
// ten trucks at once. The deck is generated (a line of 1-m B31 elements with sine shapes of
// vertical, lateral and torsional families; the solver's cost does not depend on the shapes'
// values), wind and road generation are excluded: only the time loop is timed.
//
//   bench_vbi [--smoke] [--repeat N]
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "vbi_test_models.hpp"
#include "wvbi/vbi/coupled_solver.hpp"
#include "wvbi/vbi/risk.hpp"

using namespace wvbi;

namespace {

struct Case {
  std::string name;
  int vehicles;
  double speed_kmh;
  bool both_directions;
};

buffeting::ModalWindLoads deck_wind(int m, double duration, double dt) {
  buffeting::ModalWindLoads w;
  w.dt_s = dt;
  const auto nt = static_cast<Eigen::Index>(std::ceil(duration / dt)) + 2;
  w.Q.resize(m, nt);
  for (Eigen::Index k = 0; k < nt; ++k)
    for (Eigen::Index i = 0; i < m; ++i) w.Q(i, k) = 50.0 * std::sin(0.37 * static_cast<double>(k) * dt * (1 + i) + i);
  w.C_ae = Eigen::MatrixXd::Zero(m, m);
  w.K_ae = Eigen::MatrixXd::Zero(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      w.C_ae(i, j) = (i == j ? 0.02 : 0.002) / (1 + std::abs(i - j));
      w.K_ae(i, j) = (i == j ? -0.05 : 0.005) / (1 + std::abs(i - j));
    }
  return w;
}

vbi::VehicleWindSource steady_wind(double U, double beta_deg, double V) {
  return [=](int, double, double, vbi::VehicleWindSample& s) {
    const double b = beta_deg * M_PI / 180, dir = V > 0 ? 1 : -1;
    const double u = dir * U * std::sin(b), v = dir * U * std::cos(b) - std::abs(V);
    s.relative_speed_mps = std::hypot(u, v);
    s.relative_angle_rad = std::atan2(std::abs(u), -v);
    s.across_wind_local_mps = u;
    const double side = 0.5 * 1.225 * s.relative_speed_mps * s.relative_speed_mps * 10.5 * std::sin(s.relative_angle_rad);
    s.side_force_n = side;
    s.load_local.setZero();
    s.load_local[1] = u >= 0 ? side : -side;
    s.load_local[3] = -s.load_local[1];
  };
}

}  // namespace

int main(int argc, char** argv) {
  bool smoke = false;
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--smoke")) smoke = true;
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::atoi(argv[++i]);
  }
  vbi::test::BeamSpec s;
  s.L = smoke ? 200 : 1287;
  s.elements = static_cast<int>(s.L);  // 1-m elements
  s.mass_per_m = 30000;
  s.EI = 3e12;
  s.vertical_modes = 30, s.lateral_modes = 24, s.torsion_modes = 20;  // 74 modes
  s.EI_lateral = 3e13;
  s.GJ = 2e12;
  s.polar_mass_per_m = 30000 * 10;
  const modal::ModalBasis basis = vbi::test::ss_beam_basis(s);
  const int m = static_cast<int>(basis.num_modes_stored());
  const vehicle::VehicleModel truck = vbi::test::truck13();
  const std::vector<Case> cases = {{"1 truck, -64.4 km/h", 1, -64.4, false},
                                   {"1 truck, +64.4 km/h", 1, 64.4, false},
                                   {"1 truck, -120 km/h", 1, -120, false},
                                   {"10 trucks, -64.4 km/h, 2 s apart", 10, -64.4, false},
                                   {"10 trucks, +-64.4 km/h, 2 s apart", 10, -64.4, true}};
  const double approach = 50;
  const buffeting::ModalWindLoads wind = deck_wind(m, (s.L + 2 * approach + 40) / (64.4 / 3.6) + 25, 0.05);
  fmt::print("bench_vbi: deck {:.0f} m, {} elements, {} modes, 13-DOF truck, dt = 0.01 s, deck wind on{}\n", s.L,
             s.elements, m, smoke ? " (smoke)" : "");
  double worst1 = 0, worst10 = 0, worst1_cpu = 0, worst10_cpu = 0;
  for (const Case& c : cases) {
    if (smoke && c.vehicles > 1 && c.both_directions) continue;
    vbi::Scenario sc = vbi::test::one_lane(basis, 0.73);
    sc.approach_length_m = approach;
    sc.damping_ratio = {0.01};
    sc.deck_wind = &wind;
    for (int k = 0; k < c.vehicles; ++k) {
      const double v = (c.both_directions && k % 2 ? -1 : 1) * c.speed_kmh / 3.6;
      sc.vehicles.push_back({truck, 0, v, 2.0 * k});
    }
    sc.vehicle_wind = steady_wind(22.35, 45, c.speed_kmh / 3.6);
    vbi::SolverOptions opt;
    opt.dt_s = 0.01;
    double best_wall = 1e300, cpu = 1e300;  // each the best of the repeats (a loaded machine)
    int steps = 0, contacts = 0, rank = 0;
    long long facts = 0, sweeps = 0;
    for (int r = 0; r < (smoke ? 1 : repeat); ++r) {
      const vbi::RunResult res = vbi::run_coupled(sc, opt);
      best_wall = std::min(best_wall, res.loop_wall_s);
      cpu = std::min(cpu, res.loop_cpu_s);
      steps = res.steps;
      contacts = res.max_coupled_contacts;
      rank = res.max_coupled_columns;
      facts = res.capacitance_factorisations;
      sweeps = res.capacitance_iterations;
      const vbi::RiskHistory risk = vbi::risk_ratios(truck, res.vehicles[0]);
      if (!risk.peak_y.found || !res.q_b.allFinite()) {
        fmt::print(stderr, "bench_vbi: {}: run not finite or never on the deck\n", c.name);
        return 1;
      }
    }
    fmt::print("  {:<36} {:>6} steps, coupled contacts <= {:>3} (capacitance rank <= {:>3}), {} factorisations, {} sweeps: time loop {:8.1f} ms wall, {:8.1f} ms CPU (best of {})\n",
               c.name, steps, contacts, rank, facts, sweeps, best_wall * 1e3, cpu * 1e3, smoke ? 1 : repeat);
    (c.vehicles == 1 ? worst1 : worst10) = std::max(c.vehicles == 1 ? worst1 : worst10, best_wall);
    (c.vehicles == 1 ? worst1_cpu : worst10_cpu) = std::max(c.vehicles == 1 ? worst1_cpu : worst10_cpu, cpu);
  }
  fmt::print("worst single-truck crossing: {:.1f} ms wall, {:.1f} ms CPU (target 50 ms); worst ten-truck run: {:.1f} ms "
             "wall, {:.1f} ms CPU (target 300 ms)\n",
             worst1 * 1e3, worst1_cpu * 1e3, worst10 * 1e3, worst10_cpu * 1e3);
  return 0;
}
