#pragma once
// The report's figures as gnuplot line plots (meshio/gnuplot.hpp), one function per paper figure,
// from data already read by each format's own reader. No file access here, so each figure can be
// checked from known data.

#include <string>
#include <vector>

#include "meshio/gnuplot.hpp"
#include "wvbi/study/risk_statistics.hpp"
#include "wvbi/vbi/risk.hpp"
#include "wvbi/vbi/vbi_h5.hpp"
#include "wvbi/wind/welch.hpp"

namespace wvbi::report {

// Paper Fig. 16: mean peak η_o, η_s, η_y over records against β with ±1σ bands, and every
// crossing's peak as a point.
plot::Figure risk_figure(const std::vector<study::AngleStatistics>& by_angle,
                         const std::vector<study::CrossingPeaks>& crossings);

// Paper Fig. 8: reduced spectra f G / σ² against f L / Û of û, v̂, ŵ at one node, Welch estimate
// and target.
plot::Figure spectra_figure(const wind::NodeSpectra& s, double beta_deg);

// Paper Fig. 12: coherence of a node pair against frequency: GP û (lags removed) and SP u,
// against γ̂ of Eq. (8) and γ of Eq. (8) at β = 90°.
plot::Figure coherence_figure(const wind::PairCoherence& p, double beta_deg,
                              long long id_a, long long id_b);

// Paper Fig. 14: peak deck displacement along the deck, one line per β, mean over the runs of
// that β with a ±1σ band when there are several.
struct DeckPeaks {
  double beta_deg = 0;
  int runs = 0;
  std::vector<double> x_m;
  std::vector<double> mean, std;  // over the runs (σ: sample, n − 1; 0 for one run)
};
// `dof`: "p" (lateral, UY) or "h" (vertical, UZ).
plot::Figure deck_peak_figure(const std::vector<DeckPeaks>& groups, const std::string& dof);

// Paper Fig. 15: one vehicle's crossing against the position of its reference point: relative
// wind angle ψ, relative speed U_r, lateral and vertical wheel forces, risk ratios (Eq. 28).
std::vector<plot::Figure> crossing_figures(const vbi::VehicleHistory& h, const vbi::RiskHistory& r,
                                           const vbi::VehicleInfo& v);

// A long record thinned for plotting to at most 2·buckets points: the minimum and the maximum
// of each of `buckets` consecutive runs of samples, in their order, so every peak stays visible.
// Shorter series are returned as they are.
void thin_for_plot(std::vector<double>& x, std::vector<double>& y, std::size_t buckets);

}  // namespace wvbi::report
