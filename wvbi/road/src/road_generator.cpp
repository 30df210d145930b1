// Eq. (15a)-(15b) by inverse FFT (docs/road.md, "Synthesis").
#include "wvbi/road/road_generator.hpp"

#include <fftw3.h>
#include <fmt/format.h>

#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "wvbi/road/road_spectrum.hpp"
#include "meshio/library_locks.hpp"
#include "meshio/random_phases.hpp"

namespace wvbi::road {

namespace {

using Clock = std::chrono::steady_clock;

double frac(double v) {
  double f = v - std::floor(v);
  return f >= 1.0 ? 0.0 : f;  // unit_phasor needs [0, 1)
}

// One in-place backward c2c plan per length for the whole process: planning a 10^6-point
// transform costs as much as executing it, and a plan executes on any array of the same
// alignment (fftw_malloc) from any thread. Creation is under the wind's FFTW planner lock.
class PlanCache {
 public:
  ~PlanCache() {
    const std::lock_guard lock(wvbi::fftw_planner_mutex());
    for (auto& [n, p] : plans_) fftw_destroy_plan(p);
  }
  fftw_plan get(std::int64_t n) {
    const std::lock_guard lock(wvbi::fftw_planner_mutex());
    auto it = plans_.find(n);
    if (it != plans_.end()) return it->second;
    auto* buf = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) *
                                                       static_cast<std::size_t>(n)));
    if (!buf) throw std::runtime_error("road: out of memory for the FFT buffer");
    // ESTIMATE: deterministic and does not touch the data.
    fftw_plan p = fftw_plan_dft_1d(static_cast<int>(n), buf, buf, FFTW_BACKWARD, FFTW_ESTIMATE);
    fftw_free(buf);
    if (!p) throw std::runtime_error(fmt::format("FFTW: cannot plan an inverse FFT of {} points", n));
    plans_.emplace(n, p);
    return p;
  }

 private:
  std::map<std::int64_t, fftw_plan> plans_;
};

PlanCache& plan_cache() {
  static PlanCache cache;
  return cache;
}

// FFT buffers reused across calls of the process (an ensemble of records, a sweep): a fresh
// 16-MB buffer per series and call cost more than its transform, in page faults on first touch
// (glibc maps blocks this large anew each time). At most kKept buffers stay allocated between
// calls (the two lines' amplitudes and a transform buffer per thread); a buffer's contents are
// rewritten entirely by every call.
class BufferPool {
 public:
  static constexpr std::size_t kKept = 8;
  ~BufferPool() {
    for (auto& [n, p] : free_) fftw_free(p);
  }
  fftw_complex* take(std::size_t n) {
    {
      const std::lock_guard lock(mutex_);
      for (auto it = free_.begin(); it != free_.end(); ++it)
        if (it->first == n) {
          fftw_complex* p = it->second;
          free_.erase(it);
          return p;
        }
    }
    auto* p = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * n));
    if (!p) throw std::runtime_error("road: out of memory for the FFT buffer");
    return p;
  }
  void give_back(std::size_t n, fftw_complex* p) {
    const std::lock_guard lock(mutex_);
    if (free_.size() >= kKept) {  // keep the most recent sizes
      fftw_free(free_.front().second);
      free_.erase(free_.begin());
    }
    free_.emplace_back(n, p);
  }

 private:
  std::mutex mutex_;
  std::vector<std::pair<std::size_t, fftw_complex*>> free_;
};

BufferPool& buffer_pool() {
  static BufferPool pool;
  return pool;
}

struct FftwBuffer {
  explicit FftwBuffer(std::size_t n) : size(n), data(buffer_pool().take(n)) {}
  ~FftwBuffer() { buffer_pool().give_back(size, data); }
  FftwBuffer(const FftwBuffer&) = delete;
  FftwBuffer& operator=(const FftwBuffer&) = delete;
  std::size_t size;
  fftw_complex* data;
};

// Runs body(i) for i in [0, count) on up to `threads` threads (the items are independent, so
// the result does not depend on the split); the first exception is rethrown.
template <class F>
void parallel_items(int threads, int count, F&& body) {
  const int t = std::max(1, std::min(threads, count));
  if (t == 1) {
    for (int i = 0; i < count; ++i) body(i);
    return;
  }
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(count));
  std::vector<std::thread> pool;
  for (int k = 0; k < t; ++k)
    pool.emplace_back([&, k] {
      for (int i = k; i < count; i += t) {
        try {
          body(i);
        } catch (...) {
          errors[static_cast<std::size_t>(i)] = std::current_exception();
        }
      }
    });
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

RoadPhases road_phases(std::uint64_t seed, std::int64_t record, double n_min_cpm, double dn_cpm,
                       std::int64_t count) {
  const std::uint64_t rec = static_cast<std::uint64_t>(record);
  const std::uint64_t s_theta = wvbi::phase_stream(seed, rec, kRoadStreamTag, 0);
  const std::uint64_t s_phi = wvbi::phase_stream(seed, rec, kRoadStreamTag, 1);
  const std::int64_t first = std::llround(n_min_cpm / dn_cpm);
  RoadPhases p;
  p.theta.resize(static_cast<std::size_t>(count));
  p.phi.resize(static_cast<std::size_t>(count));
  for (std::int64_t m = 0; m < count; ++m) {
    const auto idx = static_cast<std::uint64_t>(first + m);
    p.theta[static_cast<std::size_t>(m)] = wvbi::phase_fraction(s_theta, idx);
    p.phi[static_cast<std::size_t>(m)] = wvbi::phase_fraction(s_phi, idx);
  }
  return p;
}

LineOneWeights line_one_weights(LineCorrelation c, double rho) {
  switch (c) {
    case LineCorrelation::isotropic:
      // E[r0 r1] per frequency = ρ G_d dn: the cross-PSD is G_d,x = ρ G_d (Eq. 16).
      return {rho, std::sqrt(std::max(0.0, 1.0 - rho * rho))};
    case LineCorrelation::paper_eq15b:
      // Eq. (15b) as printed: sqrt(2 G_d,x dn) and sqrt(2 (G_d - G_d,x) dn).
      return {std::sqrt(rho), std::sqrt(std::max(0.0, 1.0 - rho))};
    case LineCorrelation::independent: return {0.0, 1.0};
  }
  return {0.0, 1.0};
}

namespace {

// ρ depends only on the frequency grid, the line spacing, w and the correlation model, not on
// the seed or the record: an ensemble of records computes it once (like the FFTW plan), and the
// writer's target spectrum (road_h5.cpp) reuses it. The last few grids are kept.
struct CoherenceTable {
  std::vector<double> exact;  // ρ(n_m) at every synthesised frequency (0: independent lines)
  double n_cut = 0;           // at and above it the generator's weights take ρ = 0
};

std::shared_ptr<const CoherenceTable> make_coherence_table(const RoadConfig& c, int threads) {
  auto t = std::make_shared<CoherenceTable>();
  const std::int64_t Nn = c.bins();
  t->exact.assign(static_cast<std::size_t>(Nn), 0.0);
  if (c.correlation == LineCorrelation::independent) return t;
  const double d = 2.0 * c.half_spacing_m;
  const IsotropicCoherence coherence(d, c.waviness);
  // ρ decreases monotonically to 0 like x^(w/2-1/2) e^-x. Beyond the x where the weight of the
  // θ term (ρ, or sqrt(ρ) for paper-eq15b) drops below 1e-18 it no longer changes a double
  // amplitude, so the generator leaves it out there.
  const double floor_weight = 1e-18;
  auto negligible = [&](double x) {
    const double rho_x = coherence(x / (2.0 * std::numbers::pi * d));
    const double weight = c.correlation == LineCorrelation::paper_eq15b ? std::sqrt(rho_x) : rho_x;
    return weight < floor_weight;
  };
  double lo = 1.0, hi = 800.0;
  if (!negligible(hi)) hi = std::numeric_limits<double>::infinity();
  else
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (negligible(mid) ? hi : lo) = mid;
    }
  t->n_cut = hi / (2.0 * std::numbers::pi * d);
  const std::int64_t chunk = 4096, chunks = (Nn + chunk - 1) / chunk;
  parallel_items(threads, static_cast<int>(chunks), [&](int b) {
    const std::int64_t m1 = std::min(Nn, (b + 1) * chunk);
    for (std::int64_t m = b * chunk; m < m1; ++m)
      t->exact[static_cast<std::size_t>(m)] =
          coherence(c.n_min_cpm + static_cast<double>(m) * c.dn_cpm);
  });
  return t;
}

std::shared_ptr<const CoherenceTable> cached_coherence(const RoadConfig& c, int threads) {
  using Key = std::tuple<double, double, std::int64_t, double, double, int>;
  static std::mutex m;
  static std::vector<std::pair<Key, std::shared_ptr<const CoherenceTable>>> cache;
  const Key key{c.n_min_cpm, c.dn_cpm, c.bins(), c.half_spacing_m, c.waviness,
                static_cast<int>(c.correlation)};
  {
    const std::lock_guard lock(m);
    for (const auto& [k, v] : cache)
      if (k == key) return v;
  }
  auto v = make_coherence_table(c, std::max(1, threads));
  const std::lock_guard lock(m);
  if (cache.size() >= 4) cache.erase(cache.begin());
  cache.emplace_back(key, v);
  return v;
}

// ρ_m as the generator's weights use it.
double weight_coherence(const CoherenceTable& t, double n, std::size_t m) {
  return n < t.n_cut ? t.exact[m] : 0.0;
}

}  // namespace

std::vector<double> line_coherence(const RoadConfig& c, int threads) {
  const auto t = cached_coherence(c, threads);
  std::vector<double> rho(t->exact.size(), 0.0);
  for (std::size_t m = 0; m < rho.size(); ++m)
    rho[m] = weight_coherence(*t, c.n_min_cpm + static_cast<double>(m) * c.dn_cpm, m);
  return rho;
}

std::shared_ptr<const std::vector<double>> target_coherence(const RoadConfig& c, int threads) {
  auto t = cached_coherence(c, threads);
  return {t, &t->exact};
}

namespace {

// The spectrum occupies the first Nn of the N bins. With P dividing N and Nn <= L = N/P, the
// N-point inverse DFT splits into P inverse DFTs of L points (decimation in frequency):
//   y_{r+Pq} = sum_{m<L} (a_m w_N^{mr}) w_L^{mq},   w_N = e^{i2π/N},  r < P,  q < L,
// the same sums to round-off, with 1/P of the memory (the paper's road: 5 transforms of 200,000
// points, 3.2 MB each, instead of one of 10^6 points, 16 MB, per series: a one-shot run's page
// faults were most of its time) and transforms that fit in the cache. The largest such P.
std::int64_t split_factor(std::int64_t N, std::int64_t Nn) {
  for (std::int64_t P = N / Nn; P > 1; --P)
    if (N % P == 0) return P;
  return 1;
}

// The twists w_N^{mr} for m < L, r < P as products of two exact tables (m = hi B + lo), each
// entry from the exact fraction ((m r) mod N) / N: ~1 ulp, no recurrence.
class Twists {
 public:
  static constexpr std::int64_t kB = 1024;
  Twists(std::int64_t N, std::int64_t P, std::int64_t L)
      : hi_count_((L + kB - 1) / kB), lo_(static_cast<std::size_t>(P * kB)),
        hi_(static_cast<std::size_t>(P * hi_count_)) {
    const double inv = 1.0 / static_cast<double>(N);
    for (std::int64_t r = 0; r < P; ++r) {
      for (std::int64_t t = 0; t < kB; ++t)
        phasor(static_cast<double>((r * t) % N) * inv, lo_[static_cast<std::size_t>(r * kB + t)]);
      for (std::int64_t h = 0; h < hi_count_; ++h)
        phasor(static_cast<double>((r * kB * h) % N) * inv,
               hi_[static_cast<std::size_t>(r * hi_count_ + h)]);
    }
  }
  // out[m] = in[m] w_N^{mr} for m < count (complex numbers as (re, im) pairs).
  void apply(std::int64_t r, const fftw_complex* in, fftw_complex* out, std::int64_t count) const {
    const std::complex<double>* lo = lo_.data() + r * kB;
    for (std::int64_t h = 0; h * kB < count; ++h) {
      const std::complex<double> hv = hi_[static_cast<std::size_t>(r * hi_count_ + h)];
      const std::int64_t m0 = h * kB, m1 = std::min(count, m0 + kB);
      for (std::int64_t m = m0; m < m1; ++m) {
        const std::complex<double> l = lo[m - m0];
        // Written out: std::complex's operator* checks for NaN/inf on every product.
        const double tr = hv.real() * l.real() - hv.imag() * l.imag();
        const double ti = hv.real() * l.imag() + hv.imag() * l.real();
        const double ar = in[m][0], ai = in[m][1];
        out[m][0] = ar * tr - ai * ti;
        out[m][1] = ar * ti + ai * tr;
      }
    }
  }

 private:
  static void phasor(double u, std::complex<double>& z) {
    double re = 0, im = 0;
    wvbi::unit_phasor(u, re, im);
    z = {re, im};
  }
  std::int64_t hi_count_;
  std::vector<std::complex<double>> lo_, hi_;
};

}  // namespace

RoadProfile generate_road(const RoadConfig& c, std::uint64_t seed, int threads,
                          RoadReport* report) {
  const std::int64_t N = c.fft_length(), Nn = c.bins(), M = c.samples();
  if (Nn < 1 || Nn > N || M < 2 || M > N)
    throw std::runtime_error(fmt::format(
        "road: inconsistent sizes: {} frequencies, {} samples, FFT length {}", Nn, M, N));
  threads = std::max(1, threads);
  RoadProfile out;
  out.x0_m = c.x_first_m();
  out.dx_m = c.dx_m;
  out.deck_x_start_m = c.deck_x_start_m;
  out.deck_x_end_m = c.deck_x_end_m;
  out.y_m = {c.centre_y_m - c.half_spacing_m, c.centre_y_m + c.half_spacing_m};
  const double x_a = out.x0_m;
  const std::uint64_t rec = static_cast<std::uint64_t>(c.record);
  const std::uint64_t s_theta = wvbi::phase_stream(seed, rec, kRoadStreamTag, 0);
  const std::uint64_t s_phi = wvbi::phase_stream(seed, rec, kRoadStreamTag, 1);
  const std::int64_t first = std::llround(c.n_min_cpm / c.dn_cpm);
  const std::int64_t P = split_factor(N, Nn), L = N / P;
  const fftw_plan plan = plan_cache().get(L);

  const auto t0 = Clock::now();
  const std::shared_ptr<const CoherenceTable> rho_table = cached_coherence(c, threads);
  // Complex amplitudes of each line at x_a: A_m e^{i(θ_m + 2π n_m x_a)} (Eq. 15 with the phases
  // referred to x = 0 of the SP, so that the profile at a given x does not depend on where it
  // starts), m < Nn.
  std::array<FftwBuffer, kLines> amp{FftwBuffer(static_cast<std::size_t>(Nn)),
                                     FftwBuffer(static_cast<std::size_t>(Nn))};
  for (int j = 0; j < kLines; ++j) {
    out.r[static_cast<std::size_t>(j)].resize(static_cast<std::size_t>(M));
    if (c.slope) out.slope[static_cast<std::size_t>(j)].resize(static_cast<std::size_t>(M));
  }
  const std::int64_t chunk = 8192, chunks = (Nn + chunk - 1) / chunk;
  parallel_items(threads, static_cast<int>(chunks), [&](int b) {
    const std::int64_t m1 = std::min(Nn, (b + 1) * chunk);
    for (std::int64_t m = b * chunk; m < m1; ++m) {
      const double n = c.n_min_cpm + static_cast<double>(m) * c.dn_cpm;
      const double gd = displacement_psd(n, c.gd_n0_m3, c.n0_cpm, c.waviness);  // Eq. (27)
      const double a = std::sqrt(2.0 * gd * c.dn_cpm);                          // Eq. (15a)
      const double shift = frac(n * x_a);
      const auto idx = static_cast<std::uint64_t>(first + m);
      double tr = 0, ti = 0, pr = 0, pi = 0;
      wvbi::unit_phasor(frac(wvbi::phase_fraction(s_theta, idx) + shift), tr, ti);
      wvbi::unit_phasor(frac(wvbi::phase_fraction(s_phi, idx) + shift), pr, pi);
      // Eq. (15b): the θ_m term shared with line 0 and an independent φ_m term.
      const LineOneWeights w = line_one_weights(
          c.correlation, weight_coherence(*rho_table, n, static_cast<std::size_t>(m)));
      amp[0].data[m][0] = a * tr;
      amp[0].data[m][1] = a * ti;
      amp[1].data[m][0] = a * (w.theta * tr + w.phi * pr);
      amp[1].data[m][1] = a * (w.theta * ti + w.phi * pi);
    }
  });
  const auto t1 = Clock::now();
  // Series: r of line 0, r of line 1, then (with slope) dr/dx of line 0 and line 1; each in P
  // residues r (the outputs k = r + P q), all independent: the same bytes for any thread count.
  const int series = c.slope ? 2 * kLines : kLines;
  const Twists twists(N, P, L);
  // r(x_a + k dx) = Re[e^{i2π n1 k dx} y_k], since e^{i2π m dn k dx} = e^{i2π mk/N}.
  const double n1dx = c.n_min_cpm * c.dx_m;
  const int items = series * static_cast<int>(P);
  std::vector<char> finite(static_cast<std::size_t>(items), 1);
  parallel_items(threads, items, [&](int item) {
    const int s = item / static_cast<int>(P);
    const std::int64_t r = item % P;
    const fftw_complex* a = amp[static_cast<std::size_t>(s % kLines)].data;
    const bool derivative = s >= kLines;
    FftwBuffer buf(static_cast<std::size_t>(L));
    if (derivative) {
      for (std::int64_t m = 0; m < Nn; ++m) {
        // d/dx Re[a e^{i2π n x}] = Re[i 2π n a e^{i2π n x}].
        const double k = 2.0 * std::numbers::pi * (c.n_min_cpm + static_cast<double>(m) * c.dn_cpm);
        const double re = a[m][0], im = a[m][1];
        buf.data[m][0] = -k * im;
        buf.data[m][1] = k * re;
      }
      if (r != 0) twists.apply(r, buf.data, buf.data, Nn);
    } else if (r != 0) {
      twists.apply(r, a, buf.data, Nn);
    } else {
      std::memcpy(buf.data, a, static_cast<std::size_t>(Nn) * sizeof(fftw_complex));
    }
    std::memset(buf.data + Nn, 0, static_cast<std::size_t>(L - Nn) * sizeof(fftw_complex));
    fftw_execute_dft(plan, buf.data, buf.data);
    double* dst = s < kLines ? out.r[static_cast<std::size_t>(s)].data()
                             : out.slope[static_cast<std::size_t>(s - kLines)].data();
    bool ok = true;
    for (std::int64_t q = 0, k = r; k < M; ++q, k += P) {
      double cr = 0, ci = 0;
      wvbi::unit_phasor(frac(n1dx * static_cast<double>(k)), cr, ci);
      dst[k] = cr * buf.data[q][0] - ci * buf.data[q][1];
      ok = ok && std::isfinite(dst[k]);
    }
    finite[static_cast<std::size_t>(item)] = ok;
  });
  const auto t2 = Clock::now();
  for (int item = 0; item < items; ++item)
    if (!finite[static_cast<std::size_t>(item)]) {
      const int s = item / static_cast<int>(P);
      throw std::runtime_error(fmt::format("road: the synthesised {} of line {} is not finite",
                                           s < kLines ? "profile" : "slope", s % kLines));
    }
  const auto t3 = Clock::now();
  if (report) {
    report->seconds_coefficients = std::chrono::duration<double>(t1 - t0).count();
    report->seconds_fft = std::chrono::duration<double>(t2 - t1).count();
    report->seconds_output = std::chrono::duration<double>(t3 - t2).count();
    report->fft_length = N;
    report->fft_split = P;
    report->bins = Nn;
  }
  return out;
}

}  // namespace wvbi::road
