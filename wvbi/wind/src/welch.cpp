#include "wvbi/wind/welch.hpp"

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

#include "wvbi/wind/site_model.hpp"
#include "wvbi/wind/wind_check.hpp"

namespace wvbi::wind {

using cplx = std::complex<double>;

std::size_t default_welch_segment(std::size_t len) {
  if (len < 8) throw std::invalid_argument(fmt::format("Welch: a record of {} samples is too short (at least 8)", len));
  std::size_t s = 8;
  while (s * 2 <= len / 4) s *= 2;
  return s;
}

namespace {

// Start of every segment: step = segment (1 − overlap), at least one sample.
std::vector<std::size_t> segment_starts(std::size_t len, const WelchOptions& o) {
  if (o.segment < 8)
    throw std::invalid_argument(fmt::format("Welch: segment of {} samples (at least 8)", o.segment));
  if (o.segment > len)
    throw std::invalid_argument(
        fmt::format("Welch: segment of {} samples is longer than the record ({})", o.segment, len));
  if (!(o.overlap >= 0 && o.overlap <= 0.9))
    throw std::invalid_argument(fmt::format("Welch: overlap {} outside [0, 0.9]", o.overlap));
  const auto step = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(static_cast<double>(o.segment) * (1.0 - o.overlap))));
  std::vector<std::size_t> starts;
  for (std::size_t s = 0; s + o.segment <= len; s += step) starts.push_back(s);
  return starts;
}

// Periodic Hann window (the one whose overlapped sum is flat at 50 %).
std::vector<double> hann(std::size_t n) {
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i)
    w[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n));
  return w;
}

// Windowed, mean-removed segment into `buf`.
void prepare(const double* x, const std::vector<double>& w, std::vector<double>& buf) {
  const std::size_t n = w.size();
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) mean += x[i];
  mean /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) buf[i] = (x[i] - mean) * w[i];
}

// One-sided scale of bin m (1 ≤ m ≤ n/2): 2 Δt / Σ w², the Nyquist bin of an even n once.
double bin_scale(std::size_t m, std::size_t n, double dt, double w2) {
  const bool nyquist = (n % 2 == 0) && m == n / 2;
  return (nyquist ? 1.0 : 2.0) * dt / w2;
}

double sum_squares(const std::vector<double>& w) {
  double s = 0;
  for (double v : w) s += v * v;
  return s;
}

}  // namespace

WelchSpectrum welch_psd(const double* x, std::size_t len, double dt, const WelchOptions& o) {
  if (!(dt > 0)) throw std::invalid_argument("Welch: time step must be > 0");
  const auto starts = segment_starts(len, o);
  const std::size_t n = o.segment, bins = n / 2;
  const auto w = hann(n);
  const double w2 = sum_squares(w);
  Dft dft(n);
  std::vector<double> buf(n);
  std::vector<cplx> X;
  WelchSpectrum s;
  s.f_hz.resize(bins);
  s.psd.assign(bins, 0.0);
  for (std::size_t m = 1; m <= bins; ++m)
    s.f_hz[m - 1] = static_cast<double>(m) / (static_cast<double>(n) * dt);
  for (std::size_t start : starts) {
    prepare(x + start, w, buf);
    dft.transform(buf.data(), X);
    for (std::size_t m = 1; m <= bins; ++m) s.psd[m - 1] += bin_scale(m, n, dt, w2) * std::norm(X[m]);
  }
  s.segments = starts.size();
  for (double& v : s.psd) v /= static_cast<double>(s.segments);
  return s;
}

WelchCoherence welch_coherence(const double* a, const double* b, std::size_t len, double dt,
                               double delay_s, const WelchOptions& o) {
  if (!(dt > 0)) throw std::invalid_argument("Welch: time step must be > 0");
  if (!std::isfinite(delay_s)) throw std::invalid_argument("Welch: delay is not finite");
  // a(t) ≈ b(t − d): pair a[i + k] with b[i] for the whole samples k of d (either sign).
  const long long k = std::llround(delay_s / dt);
  const std::size_t shift = static_cast<std::size_t>(std::llabs(k));
  if (shift >= len)
    throw std::invalid_argument(fmt::format(
        "Welch: a delay of {} s is longer than the record ({} s)", delay_s, static_cast<double>(len) * dt));
  const double* pa = k >= 0 ? a + shift : a;
  const double* pb = k >= 0 ? b : b + shift;
  const std::size_t used = len - shift;
  // The sub-sample remainder of the delay turns every segment's cross-spectrum by the same
  // phase at each frequency, which the magnitude in Eq. (26) does not see.
  const auto starts = segment_starts(used, o);
  const std::size_t n = o.segment, bins = n / 2;
  const auto w = hann(n);
  Dft dft(n);
  std::vector<double> buf(n);
  std::vector<cplx> X, Y;
  std::vector<double> saa(bins, 0.0), sbb(bins, 0.0);
  std::vector<cplx> sab(bins, 0.0);
  for (std::size_t start : starts) {
    prepare(pa + start, w, buf);
    dft.transform(buf.data(), X);
    prepare(pb + start, w, buf);
    dft.transform(buf.data(), Y);
    for (std::size_t m = 1; m <= bins; ++m) {
      saa[m - 1] += std::norm(X[m]);
      sbb[m - 1] += std::norm(Y[m]);
      sab[m - 1] += X[m] * std::conj(Y[m]);
    }
  }
  WelchCoherence c;
  c.segments = starts.size();
  c.f_hz.resize(bins);
  c.coherence.resize(bins);
  for (std::size_t m = 1; m <= bins; ++m) {
    const double f = static_cast<double>(m) / (static_cast<double>(n) * dt);
    const double d = std::sqrt(saa[m - 1] * sbb[m - 1]);
    c.f_hz[m - 1] = f;
    c.coherence[m - 1] = d > 0 ? std::min(1.0, std::abs(sab[m - 1]) / d) : 0.0;  // Eq. (26)
  }
  return c;
}

namespace {

SiteModel site_of(const WindFile& w) {
  WindPoints pts;
  pts.x.assign(w.x.data(), w.x.data() + w.x.size());
  pts.z.assign(w.z.data(), w.z.data() + w.z.size());
  pts.id = w.node_id;
  return build_site_model(w.config, pts);
}

void check_node(const WindFile& w, std::size_t j) {
  if (j >= static_cast<std::size_t>(w.x.size()))
    throw std::invalid_argument(
        fmt::format("wind: node index {} out of range (the field has {} points)", j, w.x.size()));
}

}  // namespace

NodeSpectra node_spectra(const WindFile& w, std::size_t node, const WelchOptions& o) {
  check_node(w, node);
  const SiteModel site = site_of(w);
  const SpectrumModel spectrum(w.config.spectrum, site);
  const auto gp = gp_components(w);
  const auto row = static_cast<Eigen::Index>(node);
  const auto len = static_cast<std::size_t>(w.u_tot.cols());
  NodeSpectra s;
  s.node = node;
  s.x_m = w.x[row];
  s.z_m = w.z[row];
  s.U_mps = w.U[row];
  for (int c = 0; c < kComponents; ++c) {
    const auto k = static_cast<std::size_t>(c);
    s.sigma_mps[k] = site.sigma[k][node];
    s.length_m[k] = site.length[k][node];
    s.measured[k] = welch_psd(gp[k].row(row).data(), len, w.config.dt_s, o);
    s.target[k].reserve(s.measured[k].f_hz.size());
    for (double f : s.measured[k].f_hz) s.target[k].push_back(spectrum(c, node, f));  // Eq. (23)
  }
  return s;
}

PairCoherence pair_coherence(const WindFile& w, std::size_t a, std::size_t b,
                             const WelchOptions& o) {
  check_node(w, a);
  check_node(w, b);
  if (a == b) throw std::invalid_argument("wind: the coherence needs two different nodes");
  const SiteModel site = site_of(w);
  SiteModel normal = site;  // Eq. (8) with β = 90°: the separation along the deck itself
  normal.sin_beta = 1.0;
  const auto gp = gp_components(w);
  const auto ra = static_cast<Eigen::Index>(a), rb = static_cast<Eigen::Index>(b);
  const auto len = static_cast<std::size_t>(w.u_tot.cols());
  const double dt = w.config.dt_s;
  PairCoherence p;
  p.a = a;
  p.b = b;
  p.distance_m = std::abs(w.x[ra] - w.x[rb]);
  // Stored GP turbulence is delayed by its node's lag, û_j(t) = ũ_j(t − Δt_j) (Eq. 11).
  p.gp_u = welch_coherence(gp[0].row(ra).data(), gp[0].row(rb).data(), len, dt,
                           w.lag_s[ra] - w.lag_s[rb], o);
  // Across-deck turbulence at the structure (Eq. 13a): u = u_tot − Û sin β; its mean is removed
  // per segment anyway, so the totals are used as they are.
  p.sp_u = welch_coherence(w.u_tot.row(ra).data(), w.u_tot.row(rb).data(), len, dt, 0.0, o);
  for (double f : p.gp_u.f_hz) {
    p.target_projected.push_back(target_coherence(w.config, site, 0, a, b, f));
    p.target_normal.push_back(target_coherence(w.config, normal, 0, a, b, f));
  }
  return p;
}

}  // namespace wvbi::wind
