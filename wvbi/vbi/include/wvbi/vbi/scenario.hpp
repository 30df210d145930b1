#pragma once
// What the coupled solver is given (docs/vbi.md): the bridge's modes and deck lines, lanes with
// their wheel-line roughness, the vehicles with their lanes, speeds and entry times, the deck
// wind in modal form and a source of the wind forces on each vehicle.

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

#include "modal/modal_basis.hpp"
#include "wvbi/buffeting/modal_wind_loads.hpp"
#include "wvbi/vbi/deck_line.hpp"
#include "wvbi/vehicle/vehicle_model.hpp"

namespace wvbi::vbi {

// A wheel-line roughness profile r(x) (m, + up) sampled every dx_m from x0_m along global X:
// with slope samples, the C1 cubic Hermite through values and slopes (what the road stage
// stores: its spectral slope); without, linear between samples. Empty: a smooth road.
struct RoadLine {
  double x0_m = 0, dx_m = 0;
  std::vector<double> r_m;
  std::vector<double> dr_dx;  // slope at the samples (optional)
  bool empty() const { return r_m.empty(); }
  double x_end() const { return x0_m + dx_m * static_cast<double>(r_m.empty() ? 0 : r_m.size() - 1); }
  // r and dr/dx at x (x inside [x0_m, x_end()], checked by the solver at set-up).
  void eval(double x, double& r, double& slope) const;
};

struct Lane {
  std::string name;
  int deck_line = 0;          // index into Scenario::deck_lines
  // y of the lane's centreline minus the girder's centroid y (DeckLine::y_centroid), m, + towards
  // +y. A wheel at global y sees the deck surface move by UZ + (y - y_centroid) RX.
  double eccentricity_m = 0;
  // The wheel line on the -y side of the lane centre and the one on its +y side. For winds from
  // -y (β in [0°, 180°]) these are the paper's windward r_W and leeward r_L lines (Eq. 15).
  RoadLine road_minus_y, road_plus_y;
};

// The wind on one vehicle at one instant (what Eq. 1, 3 and 4 give, computed by the caller).
struct VehicleWindSample {
  double relative_speed_mps = 0;   // U_r, Eq. (3)
  double relative_angle_rad = 0;   // ψ, Eq. (4)
  double side_force_n = 0;         // f^S_{v,w}, Eq. (1a), for η_s
  // Across-vehicle component of the total wind in vehicle axes (+ towards the vehicle's left,
  // y_v): its sign says which side the wind comes from (leeward/windward wheels, Eq. 28a).
  double across_wind_local_mps = 0;
  // [F_x, F_y, F_z, M_x, M_y, M_z] at the aerodynamic reference point, vehicle axes (N, N·m):
  // multiplied by VehicleModel::wind_load_map into the vehicle's equations.
  Eigen::Matrix<double, 6, 1> load_local = Eigen::Matrix<double, 6, 1>::Zero();
};
// Called once per step for every vehicle on the road: vehicle index, time, x of its reference
// point. Must not allocate (it runs inside the time loop).
using VehicleWindSource = std::function<void(int vehicle, double t_s, double x_ref_m, VehicleWindSample& out)>;

struct VehiclePass {
  vehicle::VehicleModel model;
  int lane = 0;
  double speed_mps = 0;       // signed: > 0 drives towards +x, < 0 towards -x (paper V_d)
  double entry_time_s = 0;    // when its front wheels are at the start of the approach slab
};

struct Scenario {
  const modal::ModalBasis* basis = nullptr;  // the modes (mass-normalised, M = I)
  std::vector<DeckLine> deck_lines;
  std::vector<Lane> lanes;
  std::vector<VehiclePass> vehicles;
  // Rigid approach slab before and after the deck, along the driving direction, m: vehicles
  // start at rest on their springs with their front wheels at its far end.
  double approach_length_m = 0;
  // Modal damping ratios ζ of the bridge (C_b = 2ζω): one for every mode, or one per mode.
  std::vector<double> damping_ratio{0.0};
  // Deck wind (Q, C_ae, K_ae of ModalWindLoads), nullptr: none. Its record must cover the run.
  const buffeting::ModalWindLoads* deck_wind = nullptr;
  VehicleWindSource vehicle_wind;  // empty: no wind on the vehicles
  std::vector<int> monitor_nodes;  // node indices of the basis whose response is recorded
};

enum class Scheme {
  Coupled,    // bridge and vehicles solved together at every step (default)
  Staggered,  // the bridge takes the contact forces of the previous step (MDyn's public code)
};

struct SolverOptions {
  double dt_s = 0.01;
  Scheme scheme = Scheme::Coupled;
  double newmark_gamma = 0.5, newmark_beta = 0.25;  // average acceleration: unconditionally stable
  // End of the run: 0 = when the last vehicle has left the far approach slab.
  double end_time_s = 0;
  // Start the bridge in static equilibrium under the deck wind of t = 0 (else at rest at q = 0).
  bool bridge_static_start = true;
};

}  // namespace wvbi::vbi
