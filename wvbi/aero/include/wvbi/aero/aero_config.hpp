#pragma once
// The `aero` block (docs/aero.md): the deck's cross-sections with their coefficient tables (CSV,
// inline YAML or OpenFOAM forceCoeffs output), α_s, the slope window, and the deck layout.
// Parsing reads the tables and fits them, so that every problem (a missing file, a NaN in a CSV
// row, α_s outside a table, a window with too few angles) is reported as file:line:col at parse
// time, all at once, before any stage runs.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "meshio/config_reader.hpp"
#include "meshio/diagnostics.hpp"
#include "wvbi/aero/aero_model.hpp"

namespace wvbi::aero {

struct AeroConfig {
  AeroModel model;                                // fitted, ready to write
  std::vector<std::filesystem::path> input_files;  // tables read (hashed by the pipeline)
  YAML::Node canonical;                            // every default filled in
  // Per section: how an OpenFOAM table was averaged (window per case), for the log; empty for
  // other sources.
  std::vector<std::string> notes;
};

// `base_dir` resolves relative file names. Errors go to `diag`; nothing is thrown for bad input.
AeroConfig parse_aero_config(const YAML::Node& node, const std::string& file,
                             const std::filesystem::path& base_dir, Diagnostics& diag);

// Constant deck coefficients given inline by a stage that reads them instead of an aero file:
// `KEY: {B_m, D_m, CD, CL, CM, dCD_per_rad, dCL_per_rad, dCM_per_rad}` (wind axes, per rad).
DeckCoefficients parse_constant_coefficients(config::ConfigReader& parent,
                                             const std::string& key = "coefficients");
YAML::Node constant_coefficients_yaml(const DeckCoefficients& c);  // the same keys, canonical

}  // namespace wvbi::aero
