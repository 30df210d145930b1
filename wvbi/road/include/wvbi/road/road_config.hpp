#pragma once
// The typed configuration of the road roughness of the wheel lines (paper Sect. 4, Eq. 15-16;
// Sect. 5.4, Eq. 27), read from one YAML mapping. Keys in docs/road.md; the pipeline's
// `kind: road` step and the `wvbi road` subcommand read the same block.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "meshio/diagnostics.hpp"

namespace wvbi::road {

// How the second wheel line is correlated with the first (docs/road.md, "Two wheel lines").
enum class LineCorrelation {
  isotropic,    // cross-PSD of the two lines = G_d,x of Eq. (16) for an isotropic surface
  paper_eq15b,  // Eq. (15b) exactly as printed (cross-PSD sqrt(G_d G_d,x), see docs)
  independent,  // no correlation (G_d,x = 0)
};

struct RoadConfig {
  // Eq. (27): G_d(n) = G_d(n0) (n/n0)^-w.
  std::string iso_class;     // "A".."H", or empty when gd_n0_m3 is given directly
  double gd_n0_m3 = 16e-6;   // G_d(n0), m^3 (m^2 per cycle/m)
  double n0_cpm = 0.1;       // reference spatial frequency, cycles/m
  double waviness = 2.0;     // w
  // Band [n1, n2] of the discrete frequencies n_m = n1 + m dn (Eq. 15), cycles/m.
  double n_min_cpm = 6.3e-4, n_max_cpm = 20.0, dn_cpm = 1e-4;
  double dx_m = 0.01;        // sample spacing along x
  // SP x of the deck ends and the approach slab lengths before/after them.
  double deck_x_start_m = 0, deck_x_end_m = 0;
  double approach_before_m = 0, approach_after_m = 0;
  // Wheel lines at SP y = centre_y_m -+ half_spacing_m (b of Eq. 16).
  double centre_y_m = 0, half_spacing_m = 0;
  LineCorrelation correlation = LineCorrelation::isotropic;
  bool slope = true;         // also synthesise dr/dx (one more inverse FFT per line)
  bool has_seed = false;
  std::uint64_t seed = 0;
  std::int64_t record = 0;

  // Derived sizes (valid after a successful parse).
  std::int64_t bins() const;         // number of frequencies N_n
  std::int64_t fft_length() const;   // N = 1/(dn dx)
  std::int64_t samples() const;      // profile samples over approaches + deck
  double x_first_m() const { return deck_x_start_m - approach_before_m; }
};

// ISO 8608 class letter -> geometric mean G_d(n0) (m^3): A = 16e-6, each further class x4.
// Returns 0 for an unknown letter.
double iso8608_gd_n0(const std::string& cls);

const char* correlation_name(LineCorrelation c);

// Reads `node` (a mapping). Every problem goes to `diag` with file:line:col; nothing is thrown.
RoadConfig parse_road_config(const YAML::Node& node, const std::string& file, Diagnostics& diag);

// The configuration in canonical YAML (every default filled in, keys sorted): hashed by the
// pipeline and stored in road.h5, from which read_road_file re-parses it.
YAML::Node canonical_yaml(const RoadConfig& c);

}  // namespace wvbi::road
