#pragma once
// What `wvbi vehicle` shows and writes besides the HDF5: the DOF list, natural frequencies and
// mode shapes on the suspension, static wheel loads (text), and the same as CSV.

#include <cstdio>
#include <string>
#include <vector>

#include "wvbi/vehicle/vehicle_h5.hpp"

namespace wvbi::vehicle {

void print_vehicle_report(std::FILE* out, const VehicleFile& v);

// <prefix>_modes.csv (mode, frequency, damping ratio, dominant DOF, one column per DOF of the
// shape scaled to max |φ| = 1) and <prefix>_wheels.csv (contact points, tyre data, static load).
// Returns the two paths written.
std::pair<std::string, std::string> write_vehicle_csv(const VehicleFile& v, const std::string& prefix);
// The two names write_vehicle_csv(v, prefix) writes.
std::vector<std::string> vehicle_csv_paths(const std::string& prefix);

}  // namespace wvbi::vehicle
