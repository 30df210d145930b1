#pragma once
// The set-up of a coupled run (internal to wvbi_vbi): the bridge's Newmark block with the
// deck-wind aeroelastic terms, and per vehicle its timeline, wheel contacts and the condensed
// blocks of coupled_solver.cpp's header comment. Everything here runs once, before the time loop.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "wvbi/vbi/coupled_solver.hpp"

namespace wvbi::vbi::detail {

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

// M = I, C' = 2ζω + C_ae, K' = ω² + K_ae (full-wind aeroelastic terms), A_b⁻¹ of the Newmark
// matrix A_b = K' + a1 C' + a0 I, and per deck line its shape table and A_b⁻¹ times it.
struct BridgeBlock {
  Eigen::MatrixXd Cb, Kb, Abinv;
  std::vector<Eigen::MatrixXd> phi_tab, abinv_tab;
};
BridgeBlock bridge_block(const Scenario& sc, double a0, double a1);

// A step index from a time / dt in double: a tiny dt or a very slow vehicle must be refused
// with the figure, not wrap an int.
int step_index(double steps_d, double dt, const std::string& what);

struct VehicleSetup {
  std::vector<VehicleRun> runs;
  int last_step = 0;              // the last step any vehicle is on the road
  std::size_t total_contacts = 0;
};
// Validates every vehicle, its lane and its road coverage; throws std::invalid_argument.
VehicleSetup prepare_vehicles(const Scenario& sc, double dt, double a0, double a1);

}  // namespace wvbi::vbi::detail
