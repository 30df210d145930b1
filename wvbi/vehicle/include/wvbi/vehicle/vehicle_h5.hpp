#pragma once
// vehicle.h5 (docs/formats.md, "Vehicle"): the assembled model of the contract, its
// aerodynamic data and its modes. One writer, one reader; the schema version is checked on read.

#include <string>

#include "meshio/h5io.hpp"
#include "wvbi/vehicle/vehicle_aero.hpp"
#include "wvbi/vehicle/vehicle_model.hpp"
#include "wvbi/vehicle/vehicle_modes.hpp"

namespace wvbi::vehicle {

inline const h5::Schema kVehicleSchema{"wvbi.vehicle", 1};  // root attributes schema, schema_version

struct VehicleFile {
  VehicleModel model;
  AeroSpec aero;  // AeroCoefficients(aero) evaluates it
  VehicleModes modes;
  std::string source;  // where the vehicle's values come from
};

// Writes `path` (the caller publishes it atomically); refuses non-finite data.
void write_vehicle_file(const std::string& path, const VehicleFile& v, const h5::Provenance& prov);
// Reads a file written by write_vehicle_file; throws std::runtime_error naming the file on a
// wrong schema or version, a missing dataset or inconsistent shapes.
VehicleFile read_vehicle_file(const std::string& path);

}  // namespace wvbi::vehicle
