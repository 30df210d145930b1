#pragma once
// Counter-based random phases (shared by the wind and road generators): θ(seed, record, component, node, frequency) is a pure function
// (SplitMix64 finaliser chain), so every β sees the same phases for the same seed (the paper
// reuses them to compare angles) and no result depends on threads or evaluation order.

#include <cstdint>
#include <numbers>

namespace wvbi {

inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Key of one (seed, record, component, node) stream; the frequency index is its counter.
inline std::uint64_t phase_stream(std::uint64_t seed, std::uint64_t record, std::uint64_t comp,
                                  std::uint64_t node) {
  std::uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ record);
  h = splitmix64(h ^ (comp + 0x51ull));
  return splitmix64(h ^ node);
}

// Uniform variate in [0, 1) for frequency index m of a stream; the phase is θ = 2π u.
inline double phase_fraction(std::uint64_t stream, std::uint64_t m) {
  const std::uint64_t h = splitmix64(stream + m * 0xD1B54A32D192ED03ull);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// Uniform phase in [0, 2π) for frequency index m of a stream.
inline double phase(std::uint64_t stream, std::uint64_t m) {
  return phase_fraction(stream, m) * 2.0 * std::numbers::pi;
}

// e^{iθ} for θ = 2π u, u in [0, 1), by pure arithmetic (no libm call: the generator needs
// 3 N_p N_f of them). Quadrant from u, then Taylor series about π/4 on |x| <= π/4 (truncation
// error < 1e-16); agrees with std::cos/std::sin to a few ulp.
inline void unit_phasor(double u, double& c, double& s) {
  const double q = u * 4.0;
  const int k = static_cast<int>(q);                        // quadrant 0..3
  const double x = (q - k - 0.5) * (std::numbers::pi / 2);  // angle - π/4 within the quadrant
  const double x2 = x * x;
  const double sx =
      x * (1 + x2 * (-1.0 / 6 +
                     x2 * (1.0 / 120 +
                           x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 +
                                                     x2 * (-1.0 / 39916800 +
                                                           x2 * (1.0 / 6227020800 +
                                                                 x2 * (-1.0 / 1307674368000))))))));
  const double cx =
      1 + x2 * (-0.5 +
                x2 * (1.0 / 24 +
                      x2 * (-1.0 / 720 + x2 * (1.0 / 40320 +
                                               x2 * (-1.0 / 3628800 +
                                                     x2 * (1.0 / 479001600 +
                                                           x2 * (-1.0 / 87178291200 +
                                                                 x2 * (1.0 / 20922789888000))))))));
  // angle within the quadrant = π/4 + x
  const double ca = (cx - sx) * std::numbers::sqrt2 * 0.5,
               sa = (sx + cx) * std::numbers::sqrt2 * 0.5;
  // rotate by k π/2
  static constexpr double kc[] = {1, 0, -1, 0}, ks[] = {0, 1, 0, -1};
  c = ca * kc[k] - sa * ks[k];
  s = ca * ks[k] + sa * kc[k];
}

}  // namespace wvbi
