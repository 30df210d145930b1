#pragma once
// The wind-field HDF5 file (docs/formats.md, "Wind field (HDF5)"): written component by
// component straight from the generator's buffers (no copy of the field), read back for
// `wvbi wind-check` and later stages.

#include <array>
#include <cstdint>
#include <string>

#include "meshio/h5io.hpp"
#include "wvbi/wind/wind_config.hpp"
#include "wvbi/wind/wind_generator.hpp"

namespace wvbi::wind {

// The one writer and reader of the format (its consumers use read_wind_file()).
inline const h5::Schema kWindFieldSchema{"wvbi-wind-field", 1};

// Writes `field` (GP components first if c.write_gp, then Eq. (12) in place and the totals).
// `prov.extra` gets every input parameter; identical inputs give identical bytes.
void write_wind_file(const std::string& path, WindField& field, const WindConfig& c,
                     std::uint64_t seed, h5::Provenance prov);

struct WindFile {
  WindConfig config;  // re-parsed from the stored canonical configuration
  std::uint64_t seed = 0;
  Eigen::VectorXd t, x, z, U, lag_s;
  std::vector<std::int64_t> node_id;
  h5::RowMatrix u_tot, v_tot, w_tot;  // node x time
  // gp/u_hat, gp/v_hat, gp/w_hat (node x time) when written with write_gp: true; else empty.
  std::array<h5::RowMatrix, 3> gp_hat;
  double sin_beta = 1, cos_beta = 0, v_hat_sign = 1;
};

WindFile read_wind_file(const std::string& path);

}  // namespace wvbi::wind
