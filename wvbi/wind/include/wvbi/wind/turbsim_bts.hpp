#pragma once
// TurbSim full-field binary files (.bts, "AeroDyn FF" format 7/8 of NREL's TurbSim user guide;
// the layout as OpenFAST's TurbSim writes and InflowWind reads it), both ways:
//   - `BtsFile` is the file as it is (TurbSim axes, int16 quantisation decoded to double);
//   - `wind_to_bts` / `bts_to_wind` map it to and from wvbi's wind field (`WindFile`, the same
//     in-memory field read_wind_file gives), so that a .bts drives buffeting and vbi.
// Axes (docs/conventions.md, "TurbSim files"): X_t downwind = SP +y (the across-deck mean wind
// of β in [0°, 180°] blows to +y), Z_t = z up, Y_t = Z_t × X_t = −(x − x_center_m). So
// u_t = u_tot, v_t = −v_tot, w_t = w_tot and the grid's lateral index runs from the largest x
// to the smallest. docs/interop.md states the limits.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "wvbi/wind/wind_h5.hpp"

namespace wvbi::wind {

struct BtsFile {
  bool periodic = false;         // file id 8 (periodic) or 7 (not)
  int ny = 0, nz = 0;            // grid points laterally (Y_t) and vertically (Z_t)
  int n_tower = 0;               // tower points below the grid (read, not mapped to the deck)
  double dy_m = 0, dz_m = 0, dt_s = 0;
  double u_hub_mps = 0, hub_height_m = 0, z_bottom_m = 0;
  std::string description;
  // Velocities in TurbSim axes, m/s: grid[c] is (ny * nz) x steps, row = iz * ny + iy (iy
  // fastest, iz = 0 at the bottom, iy = 0 at Y_t = -(ny - 1) dy / 2), c = 0, 1, 2 for u, v, w.
  std::array<h5::RowMatrix, 3> grid;
  std::array<h5::RowMatrix, 3> tower;  // n_tower x steps (top to bottom)
  // The int16 scaling of each component as stored: value = (int16 - offset) / slope.
  std::array<double, 3> slope{1, 1, 1}, offset{0, 0, 0};

  Eigen::Index steps() const { return grid[0].cols(); }
  // The largest change of a component-c value by a write_bts / read_bts round trip: half an int16
  // step of this file's scaling, (max - min) / 131068 of the component's range.
  double quantisation_bound(int c) const;
};

// Throws std::runtime_error naming the file and what is wrong (size, id, counts).
BtsFile read_bts(const std::string& path);
// Scales each component over its range (float32 slope and offset chosen so that no value clips),
// publishes atomically. Throws std::invalid_argument for a non-finite value or an empty grid.
void write_bts(const std::string& path, const BtsFile& bts);

// The wind field on its points as a .bts grid. The points must be a full rectangular grid in
// (x, z) with uniform spacings (one row of deck points is a grid with nz = 1); otherwise
// std::invalid_argument says why (the first point off the grid, the uneven spacing, ...).
BtsFile wind_to_bts(const WindFile& wind, const std::string& description);

// Where a .bts grid sits on the bridge and from which direction it blows.
struct BtsPlacement {
  double x_center_m = 0;           // SP x of the grid's lateral centre (Y_t = 0)
  std::optional<double> beta_deg;  // β; absent: from the record's mean flow, atan2(ū_y, ū_x)
  double z_offset_m = 0;           // added to the file's heights (z = Z_t + z_offset_m)
  // Height (z, after z_offset_m) of the deck wind line: only the grid row nearest to it is
  // mapped, since buffeting and vbi take one line of points along the deck. Absent: every row.
  std::optional<double> z_m;
};
// The .bts as wvbi's wind field: points sorted by x (then z), t from 0, U = the record's mean
// horizontal speed at each point, lag_s = 0 (a frozen-plane field carries its own lags).
// With placement.z_m, the one row nearest to it; std::invalid_argument if z_m lies more than
// half a row spacing outside the grid. `source` names the file in messages and in the field's
// configuration.
WindFile bts_to_wind(const BtsFile& bts, const BtsPlacement& placement, const std::string& source);

// True if the file starts like a .bts (id 7 or 8 and a size that fits its header).
bool looks_like_bts(const std::string& path);

}  // namespace wvbi::wind
