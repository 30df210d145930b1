#pragma once
// Wind on a moving vehicle, called by the coupled solver at every time step (no allocation):
// the total wind interpolated linearly in x between the wind points adjacent to the vehicle's
// reference point, scaled by the shielding ramp of paper Sect. 5.4, turned into the relative
// wind of Eq. (3)-(4) and into the six actions of Eq. (1).

#include <Eigen/Core>

#include <vector>

#include "wvbi/vehicle/vehicle_aero.hpp"
#include "wvbi/vehicle/vehicle_model.hpp"

namespace wvbi::vehicle {

// Sect. 5.4: the wind on the vehicle grows linearly from 0 when its front wheels are at
// `start_x_m` (start of the approach slab / of the analysis) to its full value when they reach
// `deck_entry_x_m` (the bridge joint the vehicle drives onto). Both in SP x; the driving
// direction is the sign of deck_entry - start. start == deck_entry: no ramp (full wind).
struct ShieldingRamp {
  double start_x_m = 0, deck_entry_x_m = 0;
  double factor(double front_x_m) const;
};

// A strided view of one time step of a node x time wind record (a column of a row-major
// (nodes, samples) matrix has stride = samples), so the solver passes it without a copy.
using NodeValues = Eigen::Ref<const Eigen::VectorXd, 0, Eigen::InnerStride<>>;

struct VehicleWindState {
  double u_tot_mps = 0, v_tot_mps = 0;  // at the vehicle, after the ramp (SP axes)
  double ramp = 1;
  // u_tot in vehicle axes (+ towards y_v, the vehicle's left): the across-vehicle wind whose
  // sign tells the windward side (vbi's VehicleWindSample::across_wind_local_mps).
  double across_wind_local_mps = 0;
  RelativeWind relative;
  WindLoad6 load = WindLoad6::Zero();   // vehicle-local axes, at the aerodynamic reference point
};

// Distance along x_v from the reference point to the front axle (the largest wheel x_m): the
// front wheels of a vehicle with reference point at x_ref are at x_ref + sign(V_d)·offset.
double front_axle_offset_m(const VehicleModel& m);

class VehicleWindLoads {
 public:
  // `node_x_m`: x of the wind points, strictly ascending (the wind file's points).
  VehicleWindLoads(AeroCoefficients coefficients, std::vector<double> node_x_m,
                   ShieldingRamp ramp);

  // The wind state of a vehicle with reference point at `ref_x_m` and front wheels at
  // `front_x_m` (SP x), signed speed v_d (paper's V_d), given u_tot and v_tot at every wind
  // point for this step. Outside the points' range the nearest end point's wind is used.
  VehicleWindState evaluate(double ref_x_m, double front_x_m, double v_d_mps, const NodeValues& u_tot,
                            const NodeValues& v_tot) const;

  // Linear interpolation of node values at x (clamped at the ends).
  double interpolate(double x_m, const NodeValues& values) const;

  const AeroCoefficients& coefficients() const { return coefficients_; }

 private:
  AeroCoefficients coefficients_;
  std::vector<double> x_;
  ShieldingRamp ramp_;
};

}  // namespace wvbi::vehicle
