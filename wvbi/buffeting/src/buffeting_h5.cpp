// The buffeting response file: one writer, one reader (docs/formats.md).
#include "wvbi/buffeting/buffeting_h5.hpp"

#include <fmt/format.h>

#include <cmath>
#include <hdf5.h>

#include <stdexcept>

namespace wvbi::buffeting {

namespace {

const char* const kDof[3] = {"p", "h", "alpha"};
const char* const kDofUnits[3] = {"m", "m", "rad"};

void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& m, const std::string& what) {
  if (!m.allFinite())
    throw std::runtime_error(fmt::format(
        "buffeting: {} has non-finite values (an aeroelastically unstable modal system?); "
        "nothing written",
        what));
}

// A column-major rows × cols matrix as a (rows, cols) dataset, written in blocks of columns
// through a small row-major buffer (no copy of the whole matrix).
void write_by_blocks(H5::Group& g, const std::string& name, const Eigen::MatrixXd& m,
                     const std::string& units) {
  const hsize_t dims[2] = {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())};
  H5::DataSpace file_space(2, dims);
  H5::DSetCreatPropList plist;
  H5Pset_obj_track_times(plist.getId(), false);
  H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, file_space, plist);
  constexpr Eigen::Index kBlock = 4096;
  h5::RowMatrix buf;
  for (Eigen::Index c0 = 0; c0 < m.cols(); c0 += kBlock) {
    const Eigen::Index nb = std::min(kBlock, m.cols() - c0);
    buf = m.middleCols(c0, nb);
    const hsize_t start[2] = {0, static_cast<hsize_t>(c0)};
    const hsize_t count[2] = {dims[0], static_cast<hsize_t>(nb)};
    H5::DataSpace sel = file_space;
    sel.selectHyperslab(H5S_SELECT_SET, count, start);
    H5::DataSpace mem(2, count);
    ds.write(buf.data(), H5::PredType::NATIVE_DOUBLE, mem, sel);
  }
  if (!units.empty()) h5::set_attr(ds, "units", units);
}

void write_dofs(H5::Group& g, const std::string& name, const Eigen::VectorXd& v3) {
  // v3 holds p, h, α of each node in turn.
  for (int d = 0; d < 3; ++d) {
    H5::Group sub = h5::ensure_group(g, kDof[d]);
    Eigen::VectorXd col(v3.size() / 3);
    for (Eigen::Index i = 0; i < col.size(); ++i) col(i) = v3(3 * i + d);
    h5::write_vector(sub, name, col, kDofUnits[d]);
  }
}

Eigen::VectorXd read_dofs(const H5::Group& g, const std::string& name) {
  Eigen::VectorXd out;
  for (int d = 0; d < 3; ++d) {
    const Eigen::VectorXd col = h5::read_vector(g.openGroup(kDof[d]), name);
    if (d == 0) out.resize(3 * col.size());
    for (Eigen::Index i = 0; i < col.size(); ++i) out(3 * i + d) = col(i);
  }
  return out;
}

Eigen::MatrixXd dof_rows(const Eigen::MatrixXd& m3, int d) {
  Eigen::MatrixXd out(m3.rows() / 3, m3.cols());
  for (Eigen::Index i = 0; i < out.rows(); ++i) out.row(i) = m3.row(3 * i + d);
  return out;
}

}  // namespace

void write_buffeting_file(const BuffetingResult& r, const std::string& path,
                          const h5::Provenance& provenance) {
  require_finite(r.modal.q, "q");
  require_finite(r.modal.qd, "the modal velocity");
  require_finite(r.modal.qdd, "the modal acceleration");
  require_finite(r.C_ae, "C_ae");
  require_finite(r.K_ae, "K_ae");
  require_finite(r.q_static, "the static deflection");
  require_finite(r.monitor_static, "the static deflection");
  const bool dynamic = r.response == "dynamic";
  if (dynamic) {
    for (const auto* v : {&r.envelope.max, &r.envelope.min, &r.envelope.std})
      require_finite(*v, "the deck envelope");
  }
  auto lock = h5::lock();
  h5::OutputFile out(path);  // in memory until commit(): no partial file, ever
  H5::H5File& f = out.file();
  h5::write_provenance(f, provenance);
  h5::write_schema(f, kBuffetingSchema);
  h5::set_attr(f, "stage", std::string("buffeting"));
  h5::set_attr(f, "response", r.response);
  h5::set_attr(f, "config_yaml", r.config_yaml);
  h5::set_attr(f, "beta_deg", r.beta_deg);
  h5::set_attr(f, "statistics_from_s", r.statistics_from_s);
  h5::set_attr(f, "dt_s", r.modal.dt_s);
  H5::Group root = f.openGroup("/");
  h5::write_vector(root, "t", r.t, "s");

  H5::Group modal = h5::ensure_group(root, "modal");
  h5::write_vector(modal, "frequency_hz", r.frequency_hz, "Hz");
  h5::write_vector(modal, "damping_ratio", r.damping_ratio, "1");
  h5::write_vector(modal, "Q_mean", r.Q_mean, "N m kg^-1/2");
  h5::write_vector(modal, "q_static", r.q_static, "kg^1/2 m");
  h5::write_matrix(modal, "C_ae", r.C_ae, "1/s");
  h5::write_matrix(modal, "K_ae", r.K_ae, "1/s^2");
  if (dynamic) {
    write_by_blocks(modal, "q", r.modal.q, "kg^1/2 m");
    write_by_blocks(modal, "qd", r.modal.qd, "kg^1/2 m/s");
    write_by_blocks(modal, "qdd", r.modal.qdd, "kg^1/2 m/s^2");
  }

  H5::Group deck = h5::ensure_group(root, "deck");
  h5::write_ints(deck, "node_id", r.deck_node_id);
  h5::write_vector(deck, "x", r.deck_x, "m");
  h5::write_vector(deck, "tributary_length", r.deck_tributary, "m");
  h5::write_vector(deck, "U_y", r.deck_U_y, "m/s");

  H5::Group mon = h5::ensure_group(root, "monitor");
  h5::write_ints(mon, "node_id", r.monitor.node_id);
  h5::write_vector(mon, "x", r.monitor_x, "m");
  write_dofs(mon, "static", r.monitor_static);
  if (dynamic) {
    const std::pair<const char*, const Eigen::MatrixXd*> kinds[3] = {
        {"displacement", &r.monitor.displacement},
        {"velocity", &r.monitor.velocity},
        {"acceleration", &r.monitor.acceleration}};
    const char* suffix[3] = {"", "/s", "/s^2"};
    for (int k = 0; k < 3; ++k) {
      H5::Group g = h5::ensure_group(mon, kinds[k].first);
      for (int d = 0; d < 3; ++d)
        write_by_blocks(g, kDof[d], dof_rows(*kinds[k].second, d),
                        std::string(kDofUnits[d]) + suffix[k]);
    }
  }

  H5::Group env = h5::ensure_group(root, "envelope");
  h5::write_ints(env, "node_id", r.envelope_node_id);
  h5::write_vector(env, "x", r.envelope_x, "m");
  write_dofs(env, "static", r.static_deflection);
  if (dynamic) {
    write_dofs(env, "mean", r.envelope.mean);
    write_dofs(env, "std", r.envelope.std);
    write_dofs(env, "rms", r.envelope.rms);
    write_dofs(env, "max", r.envelope.max);
    write_dofs(env, "min", r.envelope.min);
    write_dofs(env, "peak", r.envelope.peak);
  }
  out.commit();
}

BuffetingResult read_buffeting_file(const std::string& path) {
  auto lock = h5::lock();
  H5::H5File f = h5::open_file(path);
  h5::check_schema(f, path, kBuffetingSchema);
  BuffetingResult r;
  r.response = h5::attr_string(f, "response");
  r.config_yaml = h5::attr_string(f, "config_yaml");
  r.beta_deg = h5::attr_double(f, "beta_deg");
  r.statistics_from_s = h5::attr_double(f, "statistics_from_s");
  r.modal.dt_s = h5::attr_double(f, "dt_s");
  const H5::Group root = f.openGroup("/");
  r.t = h5::read_vector(root, "t");
  const H5::Group modal = root.openGroup("modal");
  r.frequency_hz = h5::read_vector(modal, "frequency_hz");
  r.damping_ratio = h5::read_vector(modal, "damping_ratio");
  r.Q_mean = h5::read_vector(modal, "Q_mean");
  r.q_static = h5::read_vector(modal, "q_static");
  r.C_ae = h5::read_matrix(modal, "C_ae");
  r.K_ae = h5::read_matrix(modal, "K_ae");
  const bool dynamic = r.response == "dynamic";
  if (dynamic) {
    r.modal.q = h5::read_matrix(modal, "q");
    r.modal.qd = h5::read_matrix(modal, "qd");
    r.modal.qdd = h5::read_matrix(modal, "qdd");
  }
  const H5::Group deck = root.openGroup("deck");
  r.deck_node_id = h5::read_ints(deck, "node_id");
  r.deck_x = h5::read_vector(deck, "x");
  r.deck_tributary = h5::read_vector(deck, "tributary_length");
  r.deck_U_y = h5::read_vector(deck, "U_y");
  const H5::Group mon = root.openGroup("monitor");
  r.monitor.node_id = h5::read_ints(mon, "node_id");
  r.monitor_x = h5::read_vector(mon, "x");
  r.monitor_static = read_dofs(mon, "static");
  if (dynamic) {
    Eigen::MatrixXd* dst[3] = {&r.monitor.displacement, &r.monitor.velocity,
                               &r.monitor.acceleration};
    const char* names[3] = {"displacement", "velocity", "acceleration"};
    for (int k = 0; k < 3; ++k) {
      const H5::Group g = mon.openGroup(names[k]);
      for (int d = 0; d < 3; ++d) {
        const Eigen::MatrixXd rows = h5::read_matrix(g, kDof[d]);
        if (d == 0) dst[k]->resize(3 * rows.rows(), rows.cols());
        for (Eigen::Index i = 0; i < rows.rows(); ++i) dst[k]->row(3 * i + d) = rows.row(i);
      }
    }
  }
  const H5::Group env = root.openGroup("envelope");
  r.envelope_node_id = h5::read_ints(env, "node_id");
  r.envelope_x = h5::read_vector(env, "x");
  r.static_deflection = read_dofs(env, "static");
  if (dynamic) {
    r.envelope.mean = read_dofs(env, "mean");
    r.envelope.std = read_dofs(env, "std");
    r.envelope.rms = read_dofs(env, "rms");
    r.envelope.max = read_dofs(env, "max");
    r.envelope.min = read_dofs(env, "min");
    r.envelope.peak = read_dofs(env, "peak");
  }
  return r;
}

std::string format_envelope_csv(const BuffetingResult& r) {
  std::string out = "node_id,x_m";
  const char* names[3] = {"p_m", "h_m", "alpha_rad"};
  const bool dynamic = r.response == "dynamic";
  for (const char* n : names) {
    out += fmt::format(",{}_static", n);
    if (dynamic)
      out += fmt::format(",{0}_mean,{0}_std,{0}_rms,{0}_max,{0}_min,{0}_peak", n);
  }
  out += '\n';
  for (std::size_t i = 0; i < r.envelope_node_id.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    out += fmt::format("{},{:.17g}", r.envelope_node_id[i], r.envelope_x(k));
    for (Eigen::Index d = 0; d < 3; ++d) {
      const Eigen::Index row = 3 * k + d;
      out += fmt::format(",{:.17g}", r.static_deflection(row));
      if (dynamic)
        out += fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}",
                           r.envelope.mean(row), r.envelope.std(row), r.envelope.rms(row),
                           r.envelope.max(row), r.envelope.min(row), r.envelope.peak(row));
    }
    out += '\n';
  }
  return out;
}

std::string format_monitor_summary(const BuffetingResult& r) {
  if (r.response != "dynamic") {
    std::string s = "Quasi-static deflection (mean forces only), p, h in m, alpha in rad:\n";
    for (std::size_t i = 0; i < r.monitor.node_id.size(); ++i)
      s += fmt::format("  node {}: p = {:.6g}, h = {:.6g}, alpha = {:.6g}\n", r.monitor.node_id[i],
                       r.monitor_static(3 * static_cast<Eigen::Index>(i)),
                       r.monitor_static(3 * static_cast<Eigen::Index>(i) + 1),
                       r.monitor_static(3 * static_cast<Eigen::Index>(i) + 2));
    return s;
  }
  std::string s = fmt::format(
      "Response at the monitor nodes from t = {} s (p, h in m; alpha in rad):\n", r.statistics_from_s);
  s += fmt::format("{:>8} {:>10} {:>5} {:>13} {:>13} {:>13} {:>13} {:>13}\n", "node", "x_m", "dof",
                   "static", "mean", "std", "rms", "peak");
  const char* dof[3] = {"p", "h", "alpha"};
  const Eigen::Index nt = r.t.size();
  const auto first = static_cast<Eigen::Index>(std::llround(r.statistics_from_s / r.modal.dt_s));
  for (std::size_t i = 0; i < r.monitor.node_id.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      const auto row = r.monitor.displacement.row(3 * static_cast<Eigen::Index>(i) + d)
                           .segment(first, nt - first);
      const double mean = row.mean();
      const double std = std::sqrt((row.array() - mean).square().mean());
      const double rms = std::sqrt(row.array().square().mean());
      const double peak = row.cwiseAbs().maxCoeff();
      const double stat = r.monitor_static(3 * static_cast<Eigen::Index>(i) + d);
      s += fmt::format("{:>8} {:>10.3f} {:>5} {:>13.6g} {:>13.6g} {:>13.6g} {:>13.6g} {:>13.6g}\n",
                       r.monitor.node_id[i], r.monitor_x(static_cast<Eigen::Index>(i)), dof[d],
                       stat, mean, std, rms, peak);
    }
  return s;
}

}  // namespace wvbi::buffeting
