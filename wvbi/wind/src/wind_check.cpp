#include "wvbi/wind/wind_check.hpp"

#include <fftw3.h>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "meshio/atomic_file.hpp"
#include "meshio/library_locks.hpp"

namespace wvbi::wind {

using cplx = std::complex<double>;

std::vector<Band> log_bands(std::size_t len, double dt, int per_decade) {
  std::vector<Band> bands;
  const std::size_t top = len / 2;  // highest bin (Nyquist for even len)
  const double df = 1.0 / (static_cast<double>(len) * dt);
  const double step = std::pow(10.0, 1.0 / std::max(1, per_decade));
  std::size_t lo = 1;
  while (lo <= top) {
    std::size_t hi = static_cast<std::size_t>(std::ceil(static_cast<double>(lo) * step));
    hi = std::min(std::max(hi, lo + 1), top + 1);
    Band b;
    b.lo = lo;
    b.hi = hi;
    b.f_lo = (static_cast<double>(lo) - 0.5) * df;
    b.f_hi = (static_cast<double>(hi) - 0.5) * df;
    b.f_center = std::sqrt(static_cast<double>(lo) * static_cast<double>(hi - 1)) * df;
    bands.push_back(b);
    lo = hi;
  }
  return bands;
}

Dft::Dft(std::size_t len) : len_(len) {
  in_ = fftw_alloc_real(len);
  out_ = fftw_alloc_complex(len / 2 + 1);
  const std::lock_guard lock(fftw_planner_mutex());
  plan_ = fftw_plan_dft_r2c_1d(static_cast<int>(len), in_, static_cast<fftw_complex*>(out_),
                               FFTW_ESTIMATE);
  if (!plan_) throw std::runtime_error("FFTW: cannot plan the r2c transform");
}

Dft::~Dft() {
  const std::lock_guard lock(fftw_planner_mutex());
  fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  fftw_free(in_);
  fftw_free(out_);
}

void Dft::transform(const double* x, std::vector<cplx>& out) {
  std::copy(x, x + len_, in_);
  fftw_execute(static_cast<fftw_plan>(plan_));
  const auto* o = static_cast<const fftw_complex*>(out_);
  out.resize(bins());
  for (std::size_t m = 0; m < bins(); ++m) out[m] = {o[m][0], o[m][1]};
}

void BandSums::add(const std::vector<Band>& bands, const std::vector<cplx>& a,
                   const std::vector<cplx>& b, double df, double lag_diff) {
  for (std::size_t k = 0; k < bands.size(); ++k) {
    for (std::size_t m = bands[k].lo; m < bands[k].hi; ++m) {
      saa[k] += std::norm(a[m]);
      sbb[k] += std::norm(b[m]);
      const double arg = 2.0 * std::numbers::pi * static_cast<double>(m) * df * lag_diff;
      sab[k] += a[m] * std::conj(b[m]) * cplx(std::cos(arg), std::sin(arg));
      ++count[k];
    }
  }
}

double BandSums::coherence(std::size_t k) const {
  const double d = std::sqrt(saa[k] * sbb[k]);
  return d > 0 ? std::abs(sab[k]) / d : 0.0;
}

double target_coherence(const WindConfig& c, const SiteModel& site, int comp, std::size_t a,
                        std::size_t b, double f) {
  const auto ci = static_cast<std::size_t>(comp);
  const double dx = c.coherence.cx[ci] * std::abs(site.sin_beta) * (site.x[a] - site.x[b]);
  const double dz = c.coherence.cz[ci] * (site.z[a] - site.z[b]);
  return std::exp(-f * std::sqrt(dx * dx + dz * dz) / (0.5 * (site.U[a] + site.U[b])));  // Eq. (8)
}

std::array<h5::RowMatrix, kComponents> gp_components(const WindFile& w) {
  std::array<h5::RowMatrix, kComponents> gp;
  const double sb = w.sin_beta, cb = w.cos_beta, sv = w.v_hat_sign;
  gp[0] = (w.u_tot * sb + w.v_tot * cb).colwise() - w.U;  // along-flow: Û + û
  gp[1] = sv * (w.v_tot * sb - w.u_tot * cb);             // across-flow
  gp[2] = w.w_tot;
  return gp;
}

WindCheckReport check_wind(const WindFile& w,
                           const std::vector<std::pair<std::size_t, std::size_t>>& pairs,
                           int per_decade, const std::vector<std::size_t>& nodes_in) {
  WindCheckReport rep;
  WindPoints pts;
  pts.x.assign(w.x.data(), w.x.data() + w.x.size());
  pts.z.assign(w.z.data(), w.z.data() + w.z.size());
  pts.id = w.node_id;
  const SiteModel site = build_site_model(w.config, pts);
  const SpectrumModel spectrum(w.config.spectrum, site);
  const std::size_t n = pts.x.size();
  for (auto [a, b] : pairs)
    if (a >= n || b >= n)
      throw std::runtime_error(
          fmt::format("node pair {}-{} out of range (1..{})", a + 1, b + 1, n));
  const auto gp = gp_components(w);
  const std::size_t len = static_cast<std::size_t>(w.u_tot.cols());
  const double dt = w.config.dt_s;
  const double df = 1.0 / (static_cast<double>(len) * dt);
  const double gen_df = 1.0 / w.config.duration_s;  // the synthesis grid
  const std::size_t gen_top = static_cast<std::size_t>(w.config.samples / 2);
  const auto bands = log_bands(len, dt, per_decade);
  const double scale = periodogram_scale(len, dt);
  Dft dft(len);
  std::vector<cplx> X, Y;

  std::vector<std::size_t> nodes = nodes_in;
  if (nodes.empty())
    for (std::size_t j = 0; j < n; ++j) nodes.push_back(j);
  for (std::size_t j : nodes) {
    for (int c = 0; c < kComponents; ++c) {
      dft.transform(gp[static_cast<std::size_t>(c)].row(static_cast<Eigen::Index>(j)).data(), X);
      for (const Band& b : bands) {
        PsdRow r;
        r.node = j;
        r.comp = c;
        r.band = b;
        for (std::size_t m = b.lo; m < b.hi; ++m) {
          r.measured += scale * std::norm(X[m]);
          r.target += spectrum(c, j, static_cast<double>(m) * df);
        }
        r.measured /= static_cast<double>(b.hi - b.lo);
        r.target /= static_cast<double>(b.hi - b.lo);
        rep.psd.push_back(r);
      }
    }
  }
  for (auto [a, b] : pairs) {
    for (int c = 0; c < kComponents; ++c) {
      const auto& g = gp[static_cast<std::size_t>(c)];
      dft.transform(g.row(static_cast<Eigen::Index>(a)).data(), X);
      dft.transform(g.row(static_cast<Eigen::Index>(b)).data(), Y);
      BandSums sums(bands.size());
      sums.add(bands, X, Y, df,
               w.lag_s[static_cast<Eigen::Index>(a)] - w.lag_s[static_cast<Eigen::Index>(b)]);
      for (std::size_t k = 0; k < bands.size(); ++k) {
        CoherenceRow r;
        r.a = a;
        r.b = b;
        r.comp = c;
        r.band = bands[k];
        r.measured = sums.coherence(k);
        for (std::size_t m = bands[k].lo; m < bands[k].hi; ++m)
          r.target += target_coherence(w.config, site, c, a, b, static_cast<double>(m) * df);
        r.target /= static_cast<double>(bands[k].hi - bands[k].lo);
        rep.coherence.push_back(r);
      }
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    NodeStats s;
    const auto row = static_cast<Eigen::Index>(j);
    s.node = j;
    s.x = pts.x[j];
    s.z = pts.z[j];
    s.U = w.U[row];
    s.mean_u_tot = w.u_tot.row(row).mean();
    s.mean_v_tot = w.v_tot.row(row).mean();
    s.target_u_tot = s.U * w.sin_beta;  // Eq. (25a)
    s.target_v_tot = s.U * w.cos_beta;  // Eq. (25b)
    for (int c = 0; c < kComponents; ++c) {
      const auto& g = gp[static_cast<std::size_t>(c)];
      const double mean = g.row(row).mean();
      s.std_gp[static_cast<std::size_t>(c)] =
          std::sqrt((g.row(row).array() - mean).square().sum() / static_cast<double>(len));
      s.target_std[static_cast<std::size_t>(c)] = site.sigma[static_cast<std::size_t>(c)][j];
      double var = 0;
      for (std::size_t m = 1; m <= gen_top; ++m)
        var += spectrum(c, j, static_cast<double>(m) * gen_df) * gen_df;
      s.target_std_band[static_cast<std::size_t>(c)] = std::sqrt(var);
    }
    rep.stats.push_back(s);
  }
  return rep;
}

void write_check_csv(const WindCheckReport& r, const std::string& prefix) {
  // Each file is built in memory and published through meshio's AtomicFile (checked writes,
  // fsync, rename): a full disk leaves the previous file, never a truncated one.
  struct Csv : std::ostringstream {
    std::string target;
    explicit Csv(std::string t) : target(std::move(t)) { precision(10); }
    void publish() { write_file_atomically(target, str()); }
  };
  auto open = [&](const std::string& name) { return Csv(prefix + name); };
  const char* comp = "uvw";
  {
    auto f = open("_psd.csv");
    f << "node,component,f_lo_hz,f_hi_hz,f_center_hz,bins,measured_psd,target_psd,ratio\n";
    for (const auto& p : r.psd)
      f << p.node + 1 << ',' << comp[p.comp] << "_hat," << p.band.f_lo << ',' << p.band.f_hi << ','
        << p.band.f_center << ',' << p.band.hi - p.band.lo << ',' << p.measured << ',' << p.target
        << ',' << (p.target > 0 ? p.measured / p.target : 0.0) << '\n';
    f.publish();
  }
  {
    auto f = open("_coherence.csv");
    f << "node_a,node_b,component,f_lo_hz,f_hi_hz,f_center_hz,bins,measured,target_eq8\n";
    for (const auto& c : r.coherence)
      f << c.a + 1 << ',' << c.b + 1 << ',' << comp[c.comp] << "_hat," << c.band.f_lo << ','
        << c.band.f_hi << ',' << c.band.f_center << ',' << c.band.hi - c.band.lo << ','
        << c.measured << ',' << c.target << '\n';
    f.publish();
  }
  {
    auto f = open("_stats.csv");
    f << "node,x_m,z_m,U_mps,mean_u_tot,target_u_tot_eq25,mean_v_tot,target_v_tot_eq25,"
         "std_u_hat,target_std_u,band_std_u,std_v_hat,target_std_v,band_std_v,std_w_hat,"
         "target_std_w,band_std_w\n";
    for (const auto& s : r.stats) {
      f << s.node + 1 << ',' << s.x << ',' << s.z << ',' << s.U << ',' << s.mean_u_tot << ','
        << s.target_u_tot << ',' << s.mean_v_tot << ',' << s.target_v_tot;
      for (int c = 0; c < kComponents; ++c)
        f << ',' << s.std_gp[static_cast<std::size_t>(c)] << ','
          << s.target_std[static_cast<std::size_t>(c)] << ','
          << s.target_std_band[static_cast<std::size_t>(c)];
      f << '\n';
    }
    f.publish();
  }
}

}  // namespace wvbi::wind
