#include "wvbi/wind/wind_h5.hpp"

#include <fmt/format.h>

#include <cstring>
#include <stdexcept>

#include "meshio/yaml_attrs.hpp"
#include "wvbi/wind/site_model.hpp"

namespace wvbi::wind {

namespace {

const char* kComponentNames[] = {"u", "v", "w"};

// node x time dataset from rows of `stride` doubles starting at column `first`; untimed so that
// identical inputs give identical bytes (as h5io does).
void write_rows(H5::Group& g, const std::string& name, const double* data, std::size_t rows,
                std::size_t stride, std::size_t first, std::size_t len, const std::string& units,
                const std::string& description) {
  try {
    hsize_t dims[2] = {rows, len};
    H5::DataSpace file_space(2, dims);
    H5::DSetCreatPropList plist;
    H5Pset_obj_track_times(plist.getId(), false);
    H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, file_space, plist);
    if (stride == len && first == 0) {
      // Contiguous rows: one direct write, no gather through HDF5's conversion buffer.
      if (rows * len > 0) ds.write(data, H5::PredType::NATIVE_DOUBLE);
    } else {
      hsize_t mdims[2] = {rows, stride};
      H5::DataSpace mem(2, mdims);
      hsize_t start[2] = {0, first}, count[2] = {rows, len};
      mem.selectHyperslab(H5S_SELECT_SET, count, start);
      if (rows * len > 0) ds.write(data, H5::PredType::NATIVE_DOUBLE, mem, file_space);
    }
    h5::set_attr(ds, "units", units);
    h5::set_attr(ds, "description", description);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("HDF5: dataset '{}': {}", name, e.getDetailMsg()));
  }
}

}  // namespace

void write_wind_file(const std::string& path, WindField& field, const WindConfig& c,
                     std::uint64_t seed, h5::Provenance prov) {
  const SiteModel& s = field.site;
  const std::size_t n = s.x.size();
  const std::size_t len = static_cast<std::size_t>(field.length());
  const std::size_t first = static_cast<std::size_t>(field.first);

  const YAML::Node canon = canonical_yaml(c);
  h5::flatten_attrs(canon, "", prov.extra);
  prov.extra["seed"] = static_cast<std::int64_t>(seed);
  prov.extra["config_yaml"] = std::string(YAML::Dump(canon));
  prov.extra["stage"] = std::string("wind");
  prov.extra["samples_fft"] = static_cast<std::int64_t>(field.samples);
  prov.extra["t_offset_s"] = static_cast<double>(field.first) * field.dt_s;
  prov.extra["reference_node"] = static_cast<std::int64_t>(s.reference);
  const GenerationReport& r = field.report;
  prov.extra["factorisation.truncation_bound_rel"] = r.truncation_bound_rel;
  for (int i = 0; i < kComponents; ++i) {
    const auto& cr = r.component[static_cast<std::size_t>(i)];
    const std::string p = std::string("factorisation.") + kComponentNames[i] + ".";
    prov.extra[p + "clipped_pivots"] = static_cast<std::int64_t>(cr.clipped_pivots);
    prov.extra[p + "max_change_rel"] = cr.max_change_rel;
    prov.extra[p + "mean_bandwidth"] = cr.mean_bandwidth;
    prov.extra[p + "max_bandwidth"] = static_cast<std::int64_t>(cr.max_bandwidth);
  }

  auto lock = h5::lock();  // meshio/h5io.hpp: serial HDF5 is not thread-safe
  h5::OutputFile out(path);  // in memory until commit(): no partial file, ever
  H5::H5File& f = out.file();
  h5::write_provenance(f, prov);
  h5::write_schema(f, kWindFieldSchema);
  H5::Group root = f.openGroup("/");
  Eigen::VectorXd t(static_cast<Eigen::Index>(len));
  for (std::size_t k = 0; k < len; ++k)
    t[static_cast<Eigen::Index>(k)] = static_cast<double>(k) * field.dt_s;
  auto vec = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  h5::write_vector(root, "t", t, "s",
                   {{"description", std::string("time t* at the SP nodes (from t_offset_s)")}});
  h5::write_vector(root, "x", vec(s.x), "m",
                   {{"description", std::string("SP x, along the deck")}});
  h5::write_vector(root, "z", vec(s.z), "m", {{"description", std::string("height above ground")}});
  h5::write_vector(root, "U", vec(s.U), "m/s",
                   {{"description", std::string("mean along-flow speed")}});
  h5::write_vector(root, "lag_s", vec(s.lag_s), "s",
                   {{"description", std::string("time lag, Eq. (10)")}});
  h5::write_ints(
      root, "node_id", s.id,
      {{"description", std::string("modal node id, or index in the explicit point list")}});
  h5::RowMatrix sigma(static_cast<Eigen::Index>(n), kComponents),
      length(static_cast<Eigen::Index>(n), kComponents);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < kComponents; ++i) {
      sigma(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) = s.sigma[i][j];
      length(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) = s.length[i][j];
    }
  h5::write_matrix(root, "sigma", sigma, "m/s",
                   {{"description", std::string("target std of u_hat, v_hat, w_hat")}});
  h5::write_matrix(root, "length_scale", length, "m",
                   {{"description", std::string("L of u_hat, v_hat, w_hat")}});

  if (c.write_gp) {
    H5::Group gp = h5::ensure_group(root, "gp");
    const char* names[] = {"u_hat", "v_hat", "w_hat"};
    for (std::size_t i = 0; i < kComponents; ++i)
      write_rows(gp, names[i], field.data[i].data(), n, field.stride, first, len, "m/s",
                 "GP turbulence at the SP node after the time lag, Eq. (11)");
  }
  to_structural_axes(field);
  const char* totals[] = {"u_tot", "v_tot", "w_tot"};
  const char* what[] = {"total across-deck velocity (SP y), Eq. (12a)",
                        "total along-deck velocity (SP x), Eq. (12b)",
                        "vertical velocity (SP z), Eq. (12c)"};
  for (std::size_t i = 0; i < kComponents; ++i) {
    // Close the gaps between rows (FFT padding, truncated samples) in place, then write once.
    double* d = field.data[i].data();
    for (std::size_t j = 0; j < n; ++j)
      std::memmove(d + j * len, d + j * field.stride + first, len * sizeof(double));
    write_rows(root, totals[i], d, n, len, 0, len, "m/s", what[i]);
    field.data[i].reset();  // release as soon as written
  }
  out.commit();
}

WindFile read_wind_file(const std::string& path) {
  WindFile w;
  auto lock = h5::lock();  // meshio/h5io.hpp: serial HDF5 is not thread-safe
  H5::H5File f = h5::open_file(path);
  h5::check_schema(f, path, kWindFieldSchema);
  H5::Group root = f.openGroup("/");
  if (!h5::has_attr(root, "config_yaml") || !h5::exists(root, "u_tot"))
    throw std::runtime_error(
        fmt::format("'{}' is not a wind-field file (no config_yaml / u_tot)", path));
  w.t = h5::read_vector(root, "t");
  w.x = h5::read_vector(root, "x");
  w.z = h5::read_vector(root, "z");
  w.U = h5::read_vector(root, "U");
  w.lag_s = h5::read_vector(root, "lag_s");
  w.node_id = h5::read_ints(root, "node_id");
  w.u_tot = h5::read_matrix(root, "u_tot");
  w.v_tot = h5::read_matrix(root, "v_tot");
  w.w_tot = h5::read_matrix(root, "w_tot");
  if (h5::exists(root, "gp")) {
    const H5::Group gp = root.openGroup("gp");
    const char* names[] = {"u_hat", "v_hat", "w_hat"};
    for (std::size_t i = 0; i < 3; ++i) w.gp_hat[i] = h5::read_matrix(gp, names[i]);
  }
  w.seed = static_cast<std::uint64_t>(h5::attr_int(root, "seed"));
  YAML::Node canon = YAML::Load(h5::attr_string(root, "config_yaml"));
  // The points are those stored (the modal file need not exist any more).
  YAML::Node pts(YAML::NodeType::Sequence);
  for (Eigen::Index j = 0; j < w.x.size(); ++j) {
    YAML::Node p(YAML::NodeType::Sequence);
    p.push_back(w.x[j]);
    p.push_back(w.z[j]);
    pts.push_back(p);
  }
  canon["points"] = pts;
  Diagnostics diag;
  w.config = parse_wind_config(canon, path + ":config_yaml", ".", diag);
  diag.throw_if_errors();
  sincos_deg(w.config.beta_deg, w.sin_beta, w.cos_beta);
  w.v_hat_sign = w.config.beta_deg > 180.0 ? -1.0 : 1.0;
  return w;
}

}  // namespace wvbi::wind
