#pragma once
// Time histories of one coupled run (written by vbi_h5, layout in docs/formats.md "VBI run").

#include <Eigen/Core>

#include <string>
#include <vector>

namespace wvbi::vbi {

struct VehicleHistory {
  int first_step = 0;          // global step of row 0 (the vehicle's entry)
  int steps = 0;               // rows
  Eigen::VectorXd t_s, x_ref_m;
  Eigen::MatrixXd q;           // steps x n: vehicle DOFs (absolute, gravity included)
  // steps x wheels: force of the road on each wheel, vertical (+ up: compression) and lateral
  // (vehicle axes, + towards the vehicle's left). Paper F_{c,Z} and F_{c,Y}.
  Eigen::MatrixXd Fz_n, Fy_n;
  Eigen::VectorXd U_r_mps, psi_rad, side_force_n, across_wind_local_mps;
  Eigen::MatrixXd wind_load;   // steps x 6, vehicle axes
  std::vector<unsigned char> on_deck;  // 1 while any wheel is on the deck line
};

struct RunResult {
  double dt_s = 0;
  int steps = 0;               // rows of the bridge histories (t = 0 .. (steps-1) dt)
  Eigen::VectorXd t_s;
  Eigen::MatrixXd q_b;         // steps x m: bridge modal coordinates
  Eigen::MatrixXd monitor;     // steps x (6 * monitors): UX..RZ at each monitor node
  std::vector<VehicleHistory> vehicles;
  int max_coupled_contacts = 0;  // most contacts coupled to the deck in any step
  int max_coupled_columns = 0;   // largest rank of the contact coupling (capacitance size) in any step
  // Capacitance solves: exact factorisations and refinement sweeps (docs/vbi.md).
  long long capacitance_factorisations = 0, capacitance_iterations = 0;
  double loop_wall_s = 0, loop_cpu_s = 0;  // the time loop only
};

}  // namespace wvbi::vbi
