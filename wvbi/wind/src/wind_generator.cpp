// The generator: per-frequency envelope factorisation of the GP coherence matrix, counter-based
// phases, one c2r FFT per node and component (FFTW, one plan), time lags as phase shifts.
// Method: the spectral representation of Veers (1988, paper ref. [16]) with the unit-modulus
// phasors of Shinozuka and Jan (1972, ref. [17]), extended to skew winds by the generation plane
// of paper Sect. 3; coherence Eq. (8) after Solari and Piccardo (2001, ref. [31]).
#include "wvbi/wind/wind_generator.hpp"

#include "meshio/memory_budget.hpp"
#include "meshio/tolerances.hpp"

#include <fftw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <vector>

#include "meshio/huge_pages.hpp"
#include "meshio/parallel.hpp"
#include "meshio/progress.hpp"
#include "wvbi/wind/envelope_ldlt.hpp"
#include "meshio/library_locks.hpp"
#include "meshio/random_phases.hpp"

namespace wvbi::wind {

AlignedBuffer::AlignedBuffer(std::size_t n) : n_(n) {
  // 2 MiB alignment and transparent huge pages: first-touch page faults of the field buffers
  // are otherwise a large share of the generation time (docs/performance.md, "Wind field generation").
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  const std::size_t bytes = ((n * sizeof(double) + kHuge - 1) / kHuge) * kHuge;
  void* p = std::aligned_alloc(kHuge, std::max(bytes, kHuge));
  if (!p) throw std::bad_alloc();
  advise_huge_pages(p, std::max(bytes, kHuge));
  p_.reset(static_cast<double*>(p));
}

void AlignedBuffer::Free::operator()(double* p) const { std::free(p); }

namespace {

using cplx = std::complex<double>;

// Frequencies are processed in blocks so that each node row receives kBlock contiguous bins
// (one scattered write per bin and node would miss the cache 3 N_p N_f times).
constexpr std::size_t kBlock = 16;

struct Workspace {
  explicit Workspace(std::size_t n)
      : ldlt(n), lo(n), xi(n), y(n), lag(n), block(kComponents * n * kBlock * 2) {}
  EnvelopeLdlt ldlt;
  std::vector<std::size_t> lo;
  std::vector<cplx> xi, y, lag;
  std::vector<double> block;  // [comp][node][bin in block][re, im]
  std::array<ComponentReport, kComponents> report{};
  std::array<std::size_t, kComponents> band_sum{};  // integer: exact in any order
};

}  // namespace

WindField generate_gp_field(const WindConfig& c, const WindPoints& points, std::uint64_t seed,
                            int threads) {
  WindField field;
  field.site = build_site_model(c, points);
  const SiteModel& site = field.site;
  const SpectrumModel spectrum(c.spectrum, site);
  const std::size_t n = site.x.size();
  const std::int64_t N = c.samples;
  const std::size_t nbins = static_cast<std::size_t>(N / 2 + 1);
  const std::size_t top = static_cast<std::size_t>(N / 2);  // highest index: Nyquist if N even
  const bool has_nyquist = N % 2 == 0;
  field.dt_s = c.dt_s;
  field.samples = N;
  field.stride = ((2 * nbins + 7) / 8) * 8;
  const double T = static_cast<double>(N) * c.dt_s;  // = 1/Δf
  const double df = 1.0 / T;
  // Up-front memory estimate (issue 10): the three spectrum/series buffers, as much again for
  // the in-memory HDF5 image the writer builds (h5::OutputFile), and the coherence distances
  // (n²/2 per component at most).
  const double nd = static_cast<double>(n);
  meshio::require_memory(
      2.0 * kComponents * nd * static_cast<double>(field.stride) * sizeof(double) +
          kComponents * 0.5 * nd * nd * (sizeof(double) + sizeof(std::size_t)),
      fmt::format("this wind field ({} points x {} time steps x 3 components)", n, N),
      "shorten duration_s, coarsen dt_s or use fewer points");
  for (auto& b : field.data) b = AlignedBuffer(n * field.stride);

  const double umax = *std::max_element(site.U.begin(), site.U.end());
  const double sin_abs = std::abs(site.sin_beta);
  const double log_inv_eps = c.truncation_tolerance > 0 ? std::log(1.0 / c.truncation_tolerance)
                                                        : std::numeric_limits<double>::infinity();
  bool any_lag = false;
  for (double l : site.lag_s) any_lag = any_lag || l != 0.0;

  std::array<std::vector<std::uint64_t>, kComponents> stream;
  for (int i = 0; i < kComponents; ++i)
    for (std::size_t j = 0; j < n; ++j)
      stream[static_cast<std::size_t>(i)].push_back(phase_stream(
          seed, static_cast<std::uint64_t>(c.record), static_cast<std::uint64_t>(i), j));

  const auto t0 = std::chrono::steady_clock::now();
  const int nthreads = std::max(1, threads);
  std::vector<std::unique_ptr<Workspace>> ws;
  for (int k = 0; k < nthreads; ++k) ws.push_back(std::make_unique<Workspace>(n));
  Progress progress("wind: spectral matrices", top);

  // Frequency-independent part of Eq. (8), q_ij = |d̂_ij|_C / Û_ij, over the widest envelope
  // (that of the lowest frequency): γ_ij(f) = exp(-f q_ij).
  std::array<std::vector<double>, kComponents> q;
  std::array<std::vector<std::size_t>, kComponents> q_lo, q_start;
  for (std::size_t ci = 0; ci < kComponents; ++ci) {
    const double cx = c.coherence.cx[ci] * sin_abs, cz = c.coherence.cz[ci];
    const double R =
        cx > 0 ? log_inv_eps * umax / (df * cx) : std::numeric_limits<double>::infinity();
    q_lo[ci].resize(n);
    q_start[ci].resize(n + 1, 0);
    std::size_t lo = 0;
    for (std::size_t i = 0; i < n; ++i) {
      while (site.x[i] - site.x[lo] > R) ++lo;
      q_lo[ci][i] = lo;
      q_start[ci][i + 1] = q_start[ci][i] + (i - lo);
    }
    q[ci].resize(q_start[ci][n]);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = q_lo[ci][i]; j < i; ++j) {
        const double dx = cx * (site.x[i] - site.x[j]), dz = cz * (site.z[i] - site.z[j]);
        // Eq. (5) projected distance with the decrements of Eq. (8), Û_jk = (Û_j + Û_k)/2.
        q[ci][q_start[ci][i] + (j - q_lo[ci][i])] =
            std::sqrt(dx * dx + dz * dz) / (0.5 * (site.U[i] + site.U[j]));
      }
  }
  double dx_min = std::numeric_limits<double>::infinity();
  for (std::size_t j = 1; j < n; ++j) dx_min = std::min(dx_min, site.x[j] - site.x[j - 1]);
  const std::size_t blocks = (top + kBlock - 1) / kBlock;
  parallel_for(blocks, nthreads, [&](std::size_t block, std::size_t tid) {
    Workspace& w = *ws[tid];
    {
      const std::size_t b0 = 1 + block * kBlock;
      const std::size_t b1 = std::min(top + 1, b0 + kBlock);
      for (std::size_t m = b0; m < b1; ++m) {
        const std::size_t slot_m = m - b0;
        const double f = static_cast<double>(m) * df;
        if (any_lag) {
          for (std::size_t j = 0; j < n; ++j) {
            // exp(-i 2π f Δt_j), Eq. (11) as an exact delay; the argument is reduced in cycles.
            const double cycles = static_cast<double>(m) * site.lag_s[j] / T;
            double re = 0, im = 0;
            unit_phasor(cycles - std::floor(cycles), re, im);
            w.lag[j] = {re, -im};
          }
        }
        for (int comp = 0; comp < kComponents; ++comp) {
          const auto ci = static_cast<std::size_t>(comp);
          const double cx = c.coherence.cx[ci] * sin_abs;
          // Entries with γ_jk <= exp(-f cx |Δx| / Û_max) < ε lie beyond |Δx| > R (Eq. 8).
          const double R =
              cx > 0 ? log_inv_eps * umax / (f * cx) : std::numeric_limits<double>::infinity();
          if (R < dx_min) {
            // Every off-diagonal entry is below the tolerance: Γ = I, X_j = s_j ξ_j.
            w.report[ci].truncated = w.report[ci].truncated || n > 1;
            for (std::size_t j = 0; j < n; ++j) {
              double re = 0, im = 0;
              unit_phasor(phase_fraction(stream[ci][j], m), re, im);
              w.y[j] = {re, im};
            }
          } else {
            std::size_t lo = 0;
            for (std::size_t i = 0; i < n; ++i) {
              while (site.x[i] - site.x[lo] > R) ++lo;
              w.lo[i] = lo;
            }
            w.ldlt.set_envelope(w.lo.data());
            const std::size_t stored = w.ldlt.stored();
            if (stored < n * (n + 1) / 2) w.report[ci].truncated = true;
            w.band_sum[ci] += stored - n;
            for (std::size_t i = 0; i < n; ++i) {
              double* r = w.ldlt.row(i);
              const std::size_t li = w.lo[i];
              w.report[ci].max_bandwidth = std::max(w.report[ci].max_bandwidth, i - li);
              const double* qi = q[ci].data() + q_start[ci][i] + (li - q_lo[ci][i]);
              for (std::size_t j = li; j < i; ++j)
                r[j - li] = std::exp(-f * qi[j - li]);  // Eq. (8)
              r[i - li] = 1.0;
            }
            const FactorChange change = w.ldlt.factorize(c.pivot_tolerance);
            if (change.clipped > 0) {
              w.report[ci].clipped_pivots += change.clipped;
              w.report[ci].max_change_rel = std::max(
                  w.report[ci].max_change_rel, std::sqrt(change.changed_fro2 / change.matrix_fro2));
            }
            for (std::size_t j = 0; j < n; ++j) {
              double re = 0, im = 0;
              unit_phasor(phase_fraction(stream[ci][j], m), re, im);
              w.xi[j] = {re, im};
            }
            w.ldlt.apply(w.xi.data(), w.y.data());
          }
          double* base = w.block.data() + ci * n * kBlock * 2;
          const bool nyquist = has_nyquist && m == top;
          for (std::size_t j = 0; j < n; ++j) {
            // S = diag(s) Γ diag(s), s_j = sqrt(G_jj Δf) (Eq. 6-7).
            const double s = std::sqrt(spectrum(comp, j, f) * df);
            cplx x = s * w.y[j];
            if (any_lag) x *= w.lag[j];
            // c2r computes y_n = Y_0 + 2 Re Σ Y_m e^{i2πmn/N} (+ Y_{N/2}(-1)^n): Eq. (9) needs
            // Y_m = X_m/√2, and at Nyquist Y = √2 Re X (the sampled cosine).
            double* slot = base + (j * kBlock + slot_m) * 2;
            if (nyquist) {
              slot[0] = std::numbers::sqrt2 * x.real();
              slot[1] = 0.0;
            } else {
              slot[0] = x.real() / std::numbers::sqrt2;
              slot[1] = x.imag() / std::numbers::sqrt2;
            }
          }
        }
      }
      for (std::size_t ci = 0; ci < kComponents; ++ci)
        for (std::size_t j = 0; j < n; ++j)
          std::memcpy(field.data[ci].data() + j * field.stride + 2 * b0,
                      w.block.data() + (ci * n + j) * kBlock * 2, (b1 - b0) * 2 * sizeof(double));
      progress.advance(b1 - b0);
    }
  });
  progress.finish();
  for (std::size_t ci = 0; ci < kComponents; ++ci) {
    ComponentReport& r = field.report.component[ci];
    std::size_t band = 0;
    for (const auto& w : ws) {
      r.clipped_pivots += w->report[ci].clipped_pivots;
      r.max_change_rel = std::max(r.max_change_rel, w->report[ci].max_change_rel);
      r.max_bandwidth = std::max(r.max_bandwidth, w->report[ci].max_bandwidth);
      r.truncated = r.truncated || w->report[ci].truncated;
      band += w->band_sum[ci];
    }
    r.mean_bandwidth = top > 0 ? static_cast<double>(band) / static_cast<double>(n * top) : 0.0;
    if (r.truncated)
      field.report.truncation_bound_rel =
          c.truncation_tolerance * std::sqrt(static_cast<double>(n));
  }
  const auto t1 = std::chrono::steady_clock::now();

  // DC, the imaginary part of an odd-length top bin, and the padding are zero.
  for (auto& b : field.data)
    for (std::size_t j = 0; j < n; ++j) {
      double* row = b.data() + j * field.stride;
      row[0] = row[1] = 0.0;
      std::fill(row + 2 * nbins, row + field.stride, 0.0);
    }
  // One FFTW plan (ESTIMATE: deterministic, does not touch the data) for every row; execution
  // with new arrays is thread-safe, and all rows share the plan's alignment.
  double* first_row = field.data[0].data();
  fftw_plan plan = nullptr;
  {
    const std::lock_guard lock(fftw_planner_mutex());
    plan = fftw_plan_dft_c2r_1d(static_cast<int>(N), reinterpret_cast<fftw_complex*>(first_row),
                                first_row, FFTW_ESTIMATE | FFTW_DESTROY_INPUT);
  }
  if (!plan) throw std::runtime_error("FFTW: cannot create the inverse FFT plan");
  parallel_for(kComponents * n, nthreads, [&](std::size_t r, std::size_t) {
    double* row = field.data[r / n].data() + (r % n) * field.stride;
    fftw_execute_dft_c2r(plan, reinterpret_cast<fftw_complex*>(row), row);
  });
  {
    const std::lock_guard lock(fftw_planner_mutex());
    fftw_destroy_plan(plan);
  }
  const auto t2 = std::chrono::steady_clock::now();

  if (c.lags == LagMode::truncate) {
    // The paper's variant: keep t >= max Δt_j only (the samples a wrap-around would fill).
    const double maxlag = *std::max_element(site.lag_s.begin(), site.lag_s.end());
    field.first = static_cast<std::int64_t>(std::ceil(maxlag / c.dt_s - tol::kWholeSampleSlack));
    if (field.first >= N)
      throw std::runtime_error("lags: truncate: the largest time lag is longer than the record");
  }
  field.report.seconds_spectral = std::chrono::duration<double>(t1 - t0).count();
  field.report.seconds_fft = std::chrono::duration<double>(t2 - t1).count();
  // Never published as a success (issue 10): a non-finite sample means the inputs overflowed
  // somewhere the validation bounds did not foresee.
  for (int comp = 0; comp < kComponents; ++comp)
    for (std::size_t j = 0; j < n; ++j) {
      const double* x = field.series(comp, j);
      for (std::int64_t k = 0; k < field.length(); ++k)
        if (!std::isfinite(x[k]))
          throw std::runtime_error(fmt::format(
              "wind: the generated field is not finite (component {}, point {}, sample {}): "
              "the inputs overflow a derived quantity; nothing is written",
              "uvw"[comp], j + 1, k));
    }
  return field;
}

void to_structural_axes(WindField& field) {
  if (field.structural) return;
  const SiteModel& s = field.site;
  const double sb = s.sin_beta, cb = s.cos_beta, sv = s.v_hat_sign;
  const std::size_t len = static_cast<std::size_t>(field.samples);
  for (std::size_t j = 0; j < s.x.size(); ++j) {
    double* u = field.data[0].data() + j * field.stride;
    double* v = field.data[1].data() + j * field.stride;
    const double U = s.U[j];
    for (std::size_t k = 0; k < len; ++k) {
      const double along = U + u[k], across = sv * v[k];
      u[k] = along * sb - across * cb;  // Eq. (12a)
      v[k] = along * cb + across * sb;  // Eq. (12b); w_tot = ŵ, Eq. (12c)
    }
  }
  field.structural = true;
}

}  // namespace wvbi::wind
