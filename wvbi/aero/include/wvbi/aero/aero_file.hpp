#pragma once
// The aero stage's outputs: aero.h5 (one writer, one reader; layout in docs/formats.md, "Deck
// aerodynamic coefficients (HDF5)", schema "wvbi-aero" version kAeroSchema.version, checked on
// read) and the CSV summaries (the tables and the fitted curves).

#include <string>

#include "meshio/h5io.hpp"
#include "wvbi/aero/aero_model.hpp"

namespace wvbi::aero {

inline const h5::Schema kAeroSchema{"wvbi-aero", 1};  // root attributes schema, schema_version

// Writes `path` (truncating). Throws std::runtime_error if any value to be written is not finite
// (nothing non-finite is written as a success) or HDF5 fails. The caller publishes atomically.
void write_aero_file(const AeroModel& model, const std::string& path,
                     const h5::Provenance& provenance);

// Reads a file written by write_aero_file. Throws std::runtime_error naming the file if it is not
// an aero file, if its schema is not kAeroSchema, or if it is inconsistent.
AeroModel read_aero_file(const std::string& path);

// CSV, one header line, numbers in the shortest form that reads back to the same double:
//  tables: section,alpha_deg,CD,CL,CM,CD_std,CL_std,CM_std   (std columns empty if unknown)
//  fitted: section,alpha_deg,CD,CL,CM,dCD_per_rad,dCL_per_rad,dCM_per_rad
//  at α_s: section,alpha_s_deg,B_m,D_m,CD,CL,CM,dCD_per_rad,dCL_per_rad,dCM_per_rad,fit_points,
//          fit_half_width_deg
std::string format_table_csv(const AeroModel& model);
std::string format_fit_csv(const AeroModel& model);
std::string format_alpha_s_csv(const AeroModel& model);
// Writes PREFIX_table.csv, PREFIX_fit.csv and PREFIX_alpha_s.csv (each atomically); returns
// their paths.
std::vector<std::string> write_aero_csv(const AeroModel& model, const std::string& prefix);
// The names write_aero_csv(model, prefix) writes, known before the model is.
std::vector<std::string> aero_csv_paths(const std::string& prefix);

// The table `wvbi aero` prints: every section's coefficients and slopes at its alpha_s.
std::string format_alpha_s_table(const AeroModel& model);

}  // namespace wvbi::aero
