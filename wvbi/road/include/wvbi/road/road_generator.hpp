#pragma once
// Synthesis of the two wheel-line profiles of Eq. (15a)-(15b) by inverse FFT (docs/road.md).
// The discrete frequencies n_m = n1 + m dn are not multiples of 1/(N dx) in general (the paper's
// n1 = 6.3e-4 with dn = 1e-4 is not), so each line is r(x_k) = Re[e^{i2π n1 k dx} y_k] with
// y = inverse DFT (length N = 1/(dn dx)) of the complex amplitudes: the same sum of cosines as
// Eq. (15) to round-off, at the cost of one complex FFT per series.

#include <cstdint>
#include <memory>
#include <vector>

#include "wvbi/road/road_config.hpp"
#include "wvbi/road/road_profile.hpp"

namespace wvbi::road {

// Stream tag of the road phases in the counter-based generator of the wind
// (meshio/random_phases.hpp): the wind uses component tags 0, 1, 2, so road and wind streams of the
// same (seed, record) are different keys of the same bijective mixing.
inline constexpr std::uint64_t kRoadStreamTag = 0x524F4144;  // "ROAD"

// Random phases of Eq. (15) as fractions u of a turn (θ = 2π u), for `count` consecutive
// frequencies starting at n1 = `n_min_cpm`. Indexed by the absolute frequency index
// round(n_m / dn), so the same (seed, record) gives the same phase at the same frequency
// whatever the band, the length or the spacing.
struct RoadPhases {
  std::vector<double> theta, phi;  // θ_m (both lines), φ_m (line 1 only)
};
RoadPhases road_phases(std::uint64_t seed, std::int64_t record, double n_min_cpm, double dn_cpm,
                       std::int64_t count);

// Amplitudes of the θ and φ terms of line 1 relative to sqrt(2 G_d dn), for coherence ρ = G_d,x/G_d.
struct LineOneWeights {
  double theta = 0, phi = 1;
};
LineOneWeights line_one_weights(LineCorrelation c, double rho);

// ρ_m = G_d,x(n_m)/G_d(n_m) of every synthesised frequency for the configured correlation
// (0 for independent lines; frequencies where ρ no longer changes a double amplitude are 0).
std::vector<double> line_coherence(const RoadConfig& c, int threads);

// ρ(n_m) of Eq. (16) at every synthesised frequency, without that cutoff (0 for independent
// lines): the target the writer records. Computed once per frequency grid and line pair in a
// process (shared with generate_road), on up to `threads` threads; the values do not depend on it.
std::shared_ptr<const std::vector<double>> target_coherence(const RoadConfig& c, int threads);

struct RoadReport {
  double seconds_coefficients = 0, seconds_fft = 0, seconds_output = 0;
  std::int64_t fft_length = 0, bins = 0;
  std::int64_t fft_split = 1;  // the N-point transform as fft_split transforms of N/fft_split
};

// The two lines over the approaches and the deck. `threads` (>= 1) only splits the independent
// series; the result does not depend on it. Throws std::runtime_error if FFTW fails or a value
// is not finite.
RoadProfile generate_road(const RoadConfig& c, std::uint64_t seed, int threads,
                          RoadReport* report = nullptr);

}  // namespace wvbi::road
