#pragma once
// road.h5 (docs/formats.md, "Road profiles (HDF5)"): the one writer and the one reader of the
// road stage's output. The coupled solver reads it with read_road_file() and evaluates
// RoadFile::profile at the wheels.

#include <cstdint>
#include <string>

#include "meshio/h5io.hpp"
#include "wvbi/road/road_config.hpp"
#include "wvbi/road/road_profile.hpp"

namespace wvbi::road {

// Name and version of the layout below (root attributes schema, schema_version); read_road_file
// refuses any other.
inline const h5::Schema kRoadSchema{"wvbi-road-profiles", 2};

struct RoadFile {
  RoadConfig config;  // re-parsed from the stored canonical configuration
  std::uint64_t seed = 0;
  RoadProfile profile;
};

// Writes `p` (from generate_road(c, seed, ...)) to `path` atomically (a temporary file in the
// same directory, renamed at the end). Refuses non-finite values. `prov.extra` gets every input
// parameter; identical inputs give identical bytes.
void write_road_file(const std::string& path, const RoadProfile& p, const RoadConfig& c,
                     std::uint64_t seed, h5::Provenance prov);

// Throws std::runtime_error naming the file for anything that is not a road file of this
// schema version or whose datasets disagree in shape.
RoadFile read_road_file(const std::string& path);

// CSV of the samples: `x_m,r0_m,r1_m` (+ `,slope0,slope1` when present), '#' header lines
// with the wheel-line y. Atomic like the HDF5.
void write_road_csv(const std::string& path, const RoadProfile& p);

// The summary `wvbi road` prints: each line's rms against the ensemble target sqrt(sum G_d dn).
std::string format_road_summary(const RoadFile& f);

}  // namespace wvbi::road
