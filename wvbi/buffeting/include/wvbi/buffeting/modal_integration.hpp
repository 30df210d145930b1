#pragma once
// Time integration of the linear coupled modal system (mass-normalised modes, M = I)
//
//   q̈ + (C + C_ae) q̇ + (K + K_ae) q = Q(t),   C = diag(2 ξ_k ω_k), K = diag(ω_k²)
//
// by Newmark's average-acceleration scheme (γ = ½, β = ¼), from rest. Why this scheme: it is
// the trapezoidal rule on the first-order form, A-stable, so unconditionally stable for any
// stable (C_ae, K_ae) however non-symmetric, without numerical damping (it must not hide the
// aeroelastic damping being modelled); it is second-order accurate (period error (ωΔt)²/12,
// 0.3 % at 3 Hz and Δt = 0.01 s); and, unlike the exact piecewise-linear solution, it needs no
// eigen-decomposition of the non-symmetric 2m × 2m state matrix (ill-conditioned when modes
// coalesce) and is the scheme the coupled vehicle–bridge solver uses, whose matrices change.
//
// The m × m system S = I + (Δt/2)(C+C_ae) + (Δt/2)²(K+K_ae) is factored once; every step is
// one m × 2m matrix–vector product plus O(m) work, with no allocation. Inside a wind ramp
// (loads.ramp_s > 0) the aeroelastic terms are r C_ae and r² K_ae with r = t / ramp_s, so those
// steps refactor S with the matrices of the step's end (the same trapezoidal rule, each end with
// its own matrices; still A-stable and second order). The force terms for
// all steps are blocked matrix products, and q̈ is recovered at the end by two products.

#include <Eigen/Core>

#include "wvbi/buffeting/modal_wind_loads.hpp"

namespace wvbi::buffeting {

struct ModalResponse {
  double dt_s = 0;
  Eigen::MatrixXd q, qd, qdd;  // m × nt (column k = time k Δt), kg^½·m (mass-normalised modes)
};

// ξ has one value per mode (the caller expands a single value). The loads are consumed: Q's
// storage becomes q̈ (no second m × nt buffer). The force terms and q̈ are formed on up to
// `threads` threads by fixed column blocks (the same bits for any thread count); the step
// recursion is sequential. Throws std::invalid_argument on size mismatch or non-positive Δt.
ModalResponse integrate_newmark(const Eigen::VectorXd& omega_rad_s, const Eigen::VectorXd& xi,
                                ModalWindLoads&& loads, int threads = 1);

// Static response (K + K_ae) q = Q (the mean deflection). Throws std::runtime_error if the
// matrix is singular (e.g. a rigid-body mode with ω = 0 and no aeroelastic stiffness).
Eigen::VectorXd static_response(const Eigen::VectorXd& omega_rad_s, const Eigen::MatrixXd& K_ae,
                                const Eigen::VectorXd& Q);

}  // namespace wvbi::buffeting
