#pragma once
// The deck wind actions of paper Eq. (18)–(20) in modal form: the contract between the deck
// force model (wvbi/buffeting, used by the `buffeting` stage) and the coupled solver `vbi`,
// which adds the same terms to the bridge's modal equations.
//
//   M q̈ + (C + C_ae) q̇ + (K + K_ae) q = Q(t)        (modal, m modes, mass-normalised: M = I)
//
// Q holds the mean (Eq. 18) and buffeting (Eq. 19) forces projected on the modes at every time
// step of the wind field; C_ae and K_ae are the self-excited terms of Eq. (20) written as
// constant modal aeroelastic damping and stiffness (the sign is that of the left-hand side:
// f_se = -C_ae q̇ - K_ae q).
//
// The wind ramp of paper Sect. 5.3 grows the wind speed linearly, U(t) = r(t) U with
// r = min(1, t / ramp_s). The quasi-steady forces then scale as: mean and buffeting with r²
// (Eq. 18, 19: ½ρ(rŪ)² and ½ρ(rŪ)(ru)), the aeroelastic damping with r and the aeroelastic
// stiffness with r² (Eq. 20: ½ρŪ and ½ρŪ²). Q already holds the r² factor; C_ae and K_ae are
// the full-wind values, and an integrator applies r C_ae and r² K_ae at time t.

#include <Eigen/Core>
#include <algorithm>

namespace wvbi::buffeting {

struct ModalWindLoads {
  double dt_s = 0;         // time step of the wind field (= of Q's columns)
  Eigen::MatrixXd Q;       // m x nt, generalised forces φᵀF (N·m/√kg for mass-normalised φ)
  Eigen::MatrixXd C_ae;    // m x m, at the full wind speed
  Eigen::MatrixXd K_ae;    // m x m, at the full wind speed
  double ramp_s = 0;       // the wind speed ramp (0: none); Q's column k is at t = k dt_s
};

// The wind-speed factor r(t) of the ramp: t / ramp_s until ramp_s, then 1 (1 without a ramp).
inline double wind_ramp_factor(double t_s, double ramp_s) {
  return ramp_s > 0 ? std::clamp(t_s / ramp_s, 0.0, 1.0) : 1.0;
}

}  // namespace wvbi::buffeting
