#pragma once
// Zero-frequency modes explained (issue 10, "Models"): which parts of a model are disconnected
// from each other, which of them float free, and whether the near-zero modes a solve returned
// are rigid-body motions of free parts or mechanisms (motion without stiffness inside a part,
// e.g. a girder whose torsion no bearing restrains), reported by count and location.

#include <cstdint>
#include <string>
#include <vector>

#include "modal/eigensolver.hpp"
#include "modal/fe_system.hpp"

namespace wvbi::modal {

struct ModelPart {
  int nodes = 0;                        // nodes of the part (with stiffness or mass)
  std::int64_t first_node = 0, last_node = 0;  // smallest and largest node id in it
  bool grounded = false;                // some DOF of it is fixed (*BOUNDARY)
  int zero_modes = 0;                   // zero modes whose kinetic energy is mostly here
  int rigid_body_modes = 0;             // of those, the rigid motions of a free part (≤ 6)
  int mechanisms = 0;                   // the rest: motion without stiffness inside the part
  // Where the mechanisms move: the DOF (UX … RZ) holding most of their kinetic energy, and the
  // nodes that hold 99 % of it (count and id range).
  std::string mechanism_dof;
  int mechanism_nodes = 0;
  std::int64_t mechanism_first_node = 0, mechanism_last_node = 0;
};

struct ZeroModeReport {
  double zero_level_omega2 = 0;    // |ω²| at or below this counts as zero (1e-12·mean K_ii/M_ii)
  int zero_modes = 0;              // among the returned modes
  std::vector<ModelPart> parts;    // connected parts (elements and constraints), by first node
  std::vector<std::string> messages;  // one line per finding, for the log
};

// Parts from the connectivity of K_full and T; zero modes from `eig` (mode shapes in the
// reduced DOFs of `sys`). Cheap: one pass over K_full, T, and the zero modes only.
ZeroModeReport diagnose_zero_modes(const FeSystem& sys, const EigenResult& eig);

}  // namespace wvbi::modal
