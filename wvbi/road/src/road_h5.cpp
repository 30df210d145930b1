// road.h5 and the profile CSV (docs/formats.md, "Road profiles (HDF5)").
#include "wvbi/road/road_h5.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "meshio/atomic_file.hpp"
#include "wvbi/road/road_generator.hpp"
#include "wvbi/road/road_spectrum.hpp"
#include "meshio/yaml_attrs.hpp"  // flatten_attrs: the configuration as root attributes

namespace wvbi::road {

namespace {

void check_finite(const std::vector<double>& v, const char* what, int line) {
  for (double x : v)
    if (!std::isfinite(x))
      throw std::runtime_error(
          fmt::format("road: refusing to write a non-finite {} of line {}", what, line));
}

h5::RowMatrix two_rows(const std::array<std::vector<double>, kLines>& rows) {
  const auto m = static_cast<Eigen::Index>(rows[0].size());
  h5::RowMatrix out(kLines, m);
  for (int j = 0; j < kLines; ++j)
    out.row(j) = Eigen::Map<const Eigen::RowVectorXd>(rows[static_cast<std::size_t>(j)].data(), m);
  return out;
}

}  // namespace

void write_road_file(const std::string& path, const RoadProfile& p, const RoadConfig& c,
                     std::uint64_t seed, h5::Provenance prov) {
  for (int j = 0; j < kLines; ++j) {
    check_finite(p.r[static_cast<std::size_t>(j)], "elevation", j);
    if (p.has_slope()) check_finite(p.slope[static_cast<std::size_t>(j)], "slope", j);
  }
  const YAML::Node canon = canonical_yaml(c);
  h5::flatten_attrs(canon, "", prov.extra);
  prov.extra["stage"] = std::string("road");
  prov.extra["config_yaml"] = std::string(YAML::Dump(canon));
  prov.extra["seed"] = static_cast<std::int64_t>(seed);
  prov.extra["gd_n0_m3_resolved"] = c.gd_n0_m3;
  prov.extra["x0_m"] = p.x0_m;
  prov.extra["dx_m"] = p.dx_m;
  prov.extra["deck_x_start_m"] = p.deck_x_start_m;
  prov.extra["deck_x_end_m"] = p.deck_x_end_m;
  prov.extra["fft_length"] = c.fft_length();
  prov.extra["bins"] = c.bins();

  const std::int64_t M = p.samples();
  Eigen::VectorXd x(M);
  for (std::int64_t k = 0; k < M; ++k) x[k] = p.x0_m + static_cast<double>(k) * p.dx_m;
  // The target spectra of the synthesised frequencies, for checks with h5py.
  const std::int64_t Nn = c.bins();
  Eigen::VectorXd n(Nn), gd(Nn), rho(Nn);
  // ρ as generate_road computed it for this grid (cached in the process; ~200,000 K_ν values).
  const auto target_rho = target_coherence(c, 1);
  for (std::int64_t m = 0; m < Nn; ++m) {
    n[m] = c.n_min_cpm + static_cast<double>(m) * c.dn_cpm;
    gd[m] = displacement_psd(n[m], c.gd_n0_m3, c.n0_cpm, c.waviness);
    rho[m] = (*target_rho)[static_cast<std::size_t>(m)];
  }

  {
    const auto lock = h5::lock();
    {
      h5::OutputFile out(path);  // in memory until commit(): no partial file, ever
      H5::H5File& f = out.file();
      h5::write_provenance(f, prov);
      h5::write_schema(f, kRoadSchema);
      H5::Group root = f.openGroup("/");
      h5::write_vector(root, "x", x, "m",
                       {{"description", std::string("SP x of the samples, along the deck")}});
      const Eigen::Vector2d y(p.y_m[0], p.y_m[1]);
      h5::write_vector(root, "y", y, "m",
                       {{"description", std::string("SP y of wheel line 0 (Eq. 15a) and line 1 "
                                                    "(Eq. 15b)")}});
      h5::write_matrix(root, "r", two_rows(p.r), "m",
                       {{"description", std::string("road elevation of each line, SP z (+ up)")}});
      if (p.has_slope())
        h5::write_matrix(root, "slope", two_rows(p.slope), "m/m",
                         {{"description", std::string("dr/dx of each line (spectral)")}});
      H5::Group s = h5::ensure_group(root, "spectrum");
      h5::write_vector(s, "n", n, "cycles/m",
                       {{"description", std::string("discrete frequencies n_m of Eq. (15)")}});
      h5::write_vector(s, "G_d", gd, "m^3",
                       {{"description", std::string("target one-sided PSD, Eq. (27)")}});
      h5::write_vector(s, "coherence", rho, "",
                       {{"description", std::string("G_d,x/G_d of Eq. (16) used for line 1 "
                                                    "(0: independent lines)")}});
      out.commit();
    }
  }
}

RoadFile read_road_file(const std::string& path) {
  RoadFile out;
  const auto lock = h5::lock();
  H5::H5File f = h5::open_file(path);
  H5::Group root = f.openGroup("/");
  h5::check_schema(f, path, kRoadSchema);
  if (!h5::exists(root, "r"))
    throw std::runtime_error(fmt::format("{}: a road file without its 'r' dataset", path));
  Diagnostics diag;
  out.config = parse_road_config(YAML::Load(h5::attr_string(root, "config_yaml")),
                                 path + ":config_yaml", diag);
  diag.throw_if_errors();
  out.seed = static_cast<std::uint64_t>(h5::attr_int(root, "seed"));
  RoadProfile& p = out.profile;
  p.x0_m = h5::attr_double(root, "x0_m");
  p.dx_m = h5::attr_double(root, "dx_m");
  p.deck_x_start_m = h5::attr_double(root, "deck_x_start_m");
  p.deck_x_end_m = h5::attr_double(root, "deck_x_end_m");
  const Eigen::VectorXd y = h5::read_vector(root, "y");
  const h5::RowMatrix r = h5::read_matrix(root, "r");
  const Eigen::VectorXd x = h5::read_vector(root, "x");
  if (y.size() != kLines || r.rows() != kLines || r.cols() != x.size() || r.cols() < 2)
    throw std::runtime_error(fmt::format(
        "'{}': inconsistent road file: y has {} values, r is {} x {}, x has {} (expected 2, "
        "2 x M, M >= 2)",
        path, y.size(), r.rows(), r.cols(), x.size()));
  h5::RowMatrix s;
  if (h5::exists(root, "slope")) {
    s = h5::read_matrix(root, "slope");
    if (s.rows() != r.rows() || s.cols() != r.cols())
      throw std::runtime_error(fmt::format("'{}': slope is {} x {} but r is {} x {}", path,
                                           s.rows(), s.cols(), r.rows(), r.cols()));
  }
  for (int j = 0; j < kLines; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    p.y_m[jj] = y[j];
    p.r[jj].assign(r.row(j).data(), r.row(j).data() + r.cols());
    if (s.size() > 0) p.slope[jj].assign(s.row(j).data(), s.row(j).data() + s.cols());
  }
  return out;
}

void write_road_csv(const std::string& path, const RoadProfile& p) {
  std::string text = fmt::format(
      "# road profiles: line 0 at y = {:.17g} m, line 1 at y = {:.17g} m; deck from x = {:.17g} "
      "to {:.17g} m\n",
      p.y_m[0], p.y_m[1], p.deck_x_start_m, p.deck_x_end_m);
  text += p.has_slope() ? "x_m,r0_m,r1_m,slope0,slope1\n" : "x_m,r0_m,r1_m\n";
  const std::int64_t M = p.samples();
  for (std::int64_t k = 0; k < M; ++k) {
    const auto i = static_cast<std::size_t>(k);
    text += fmt::format("{:.10g},{:.9e},{:.9e}", p.x0_m + static_cast<double>(k) * p.dx_m,
                        p.r[0][i], p.r[1][i]);
    if (p.has_slope()) text += fmt::format(",{:.9e},{:.9e}", p.slope[0][i], p.slope[1][i]);
    text += '\n';
  }
  write_file_atomically(path, text);  // meshio/atomic_file.hpp: checked, fsync'ed, renamed
}

std::string format_road_summary(const RoadFile& f) {
  const RoadConfig& c = f.config;
  double target = 0;  // sum G_d(n_m) dn: the mean square of each line over an ensemble
  for (std::int64_t m = 0; m < c.bins(); ++m)
    target += displacement_psd(c.n_min_cpm + static_cast<double>(m) * c.dn_cpm, c.gd_n0_m3,
                               c.n0_cpm, c.waviness) *
              c.dn_cpm;
  std::string out;
  for (int j = 0; j < kLines; ++j) {
    double ms = 0;
    for (double r : f.profile.r[static_cast<std::size_t>(j)]) ms += r * r;
    ms /= static_cast<double>(f.profile.samples());
    out += fmt::format("line {} (y = {:g} m): rms {:.4g} m (ensemble target sqrt(sum G_d dn) = {:.4g} m)\n",
                       j, f.profile.y_m[static_cast<std::size_t>(j)], std::sqrt(ms), std::sqrt(target));
  }
  return out;
}

}  // namespace wvbi::road
