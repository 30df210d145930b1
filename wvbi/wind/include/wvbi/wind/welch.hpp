#pragma once
// Welch estimates of wind records (paper Sect. 5.2, Figs. 8 and 12): one-sided auto-spectra and
// the root coherence of Eq. (26) from averaged, Hann-windowed, overlapping FFT segments (FFTW),
// with the target spectrum and the target coherence of Eq. (8) at the same frequencies. Used by
// the `report` stage; `wvbi wind-check` keeps its band-averaged full-record periodogram.

#include <array>
#include <cstddef>
#include <vector>

#include "wvbi/wind/wind_h5.hpp"

namespace wvbi::wind {

// Segments of `segment` samples (≥ 8), consecutive segments overlapping by `overlap` (in
// [0, 0.9]) of a segment; a Hann window on each.
struct WelchOptions {
  std::size_t segment = 0;
  double overlap = 0.5;
};

// The default segment of a record of `len` samples: the largest power of two ≤ len / 4 (seven
// half-overlapping segments at least), but at least 8 samples. Throws for len < 8.
std::size_t default_welch_segment(std::size_t len);

// Frequencies f_m = m / (segment Δt), m = 1 .. segment/2 (the mean, m = 0, is left out).
struct WelchSpectrum {
  std::vector<double> f_hz;
  std::vector<double> psd;   // one-sided G(f), (unit of x)² / Hz
  std::size_t segments = 0;  // number averaged
};

struct WelchCoherence {
  std::vector<double> f_hz;
  std::vector<double> coherence;  // |Σ G_ab| / sqrt(Σ G_aa Σ G_bb), Eq. (26), in [0, 1]
  std::size_t segments = 0;
};

// One-sided Welch PSD of x[0..len), sampled every dt: the mean over segments of
// 2 |X_m|² Δt / Σ w_n² (the Nyquist bin not doubled), so that Σ G Δf is the variance of a
// stationary record. The segment mean is removed first. Throws std::invalid_argument for a
// segment longer than the record, shorter than 8 or an overlap outside [0, 0.9].
WelchSpectrum welch_psd(const double* x, std::size_t len, double dt, const WelchOptions& o);

// Root coherence of a and b (Eq. 26) from Welch cross-spectra. `delay_s` is how much later the
// common process reaches a than b (a(t) ≈ b(t − delay_s)): b is shifted by the whole samples of
// the delay before segmenting (a remainder below Δt/2 only turns the phase of the cross-spectrum),
// so a pure delay does not lower the coherence (the Taylor lags of Eq. 11 between nodes of the generation plane).
WelchCoherence welch_coherence(const double* a, const double* b, std::size_t len, double dt,
                               double delay_s, const WelchOptions& o);

// The figures of a stored field at one node: Welch spectra of the GP components û, v̂, ŵ (Eq. 11,
// recovered from the totals) against the target one-sided spectra of the field's configuration
// (Eq. 23 for Kaimal), in the reduced form of paper Fig. 8: x = f L^i / Û_j, y = f G / σ_j^i².
struct NodeSpectra {
  std::size_t node = 0;  // 0-based, x order
  double x_m = 0, z_m = 0, U_mps = 0;
  std::array<double, kComponents> sigma_mps{}, length_m{};
  std::array<WelchSpectrum, kComponents> measured;
  std::array<std::vector<double>, kComponents> target;  // G^i_jj(f) at measured[i].f_hz
};
NodeSpectra node_spectra(const WindFile& w, std::size_t node, const WelchOptions& o);

// Coherence of a node pair (paper Fig. 12): of the GP along-flow turbulence û with the Taylor
// lags removed, against Eq. (8) (γ̂, the projected distance) and against Eq. (8) with β = 90°
// (γ, the distance along the deck); and of the turbulent across-deck component u = u_tot − Û sin β
// at the structure (Eq. 13a, 14a), where no lag is removed.
struct PairCoherence {
  std::size_t a = 0, b = 0;  // 0-based, x order
  double distance_m = 0;     // |x_a − x_b| along the deck
  WelchCoherence gp_u, sp_u;
  std::vector<double> target_projected;  // γ̂ of Eq. (8) at gp_u.f_hz
  std::vector<double> target_normal;     // γ (β = 90°) at gp_u.f_hz
};
PairCoherence pair_coherence(const WindFile& w, std::size_t a, std::size_t b,
                             const WelchOptions& o);

}  // namespace wvbi::wind
