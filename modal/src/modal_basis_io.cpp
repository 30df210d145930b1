// The modal-basis HDF5 file and the CSV frequency table (docs/formats.md, "Modal basis (HDF5)"
// and "Modal frequency table (CSV)"). Layout agreed with the wind stage: keep the names.
#include "meshio/atomic_file.hpp"
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "modal/modal_basis.hpp"
#include "modal/participation.hpp"

namespace wvbi::modal {

namespace {

const char* effective_mass_units(int d) { return d < 3 ? "kg" : "kg m^2"; }

// /elements/nodes as an int64 (e, 3) dataset (h5py sees the shape), -1 where a 2-node beam has
// no third node. Written without timestamps like every other dataset of the file.
void write_element_nodes(H5::Group& g, const std::vector<std::array<std::int64_t, 3>>& nodes) {
  std::vector<std::int64_t> flat;
  flat.reserve(3 * nodes.size());
  for (const auto& n : nodes) flat.insert(flat.end(), n.begin(), n.end());
  const hsize_t dims[2] = {nodes.size(), 3};
  H5::DataSpace space(2, dims);
  H5::DSetCreatPropList props;
  H5Pset_obj_track_times(props.getId(), false);
  H5::DataSet ds = g.createDataSet("nodes", H5::PredType::NATIVE_INT64, space, props);
  if (!flat.empty()) ds.write(flat.data(), H5::PredType::NATIVE_INT64);
  h5::set_attr(ds, "missing", std::string("-1 (2-node beam: no third node)"));
}

void check_elements(const ModalBasis& b, const std::string& where) {
  const std::size_t e = b.element_ids.size();
  if (b.element_types.size() != e || b.element_sets.size() != e || b.element_nodes.size() != e)
    throw std::invalid_argument(fmt::format("{}: element arrays differ in length (ids {}, types {}, sets {}, nodes {})",
                                            where, e, b.element_types.size(), b.element_sets.size(),
                                            b.element_nodes.size()));
}

}  // namespace

void write_modal_basis(const ModalBasis& b, const std::string& path, const h5::Provenance& provenance) {
  const auto m = static_cast<Eigen::Index>(b.num_modes_stored());
  const auto n = static_cast<Eigen::Index>(b.num_nodes());
  if (b.shapes.rows() != m || b.shapes.cols() != 6 * n)
    throw std::invalid_argument(fmt::format("modal basis: shapes are {}x{}, expected {}x{}",
                                            b.shapes.rows(), b.shapes.cols(), m, 6 * n));
  check_elements(b, "modal basis");
  const auto lock = h5::lock();
  h5::OutputFile out(path);  // in memory until commit(): no partial file, ever
  H5::H5File& f = out.file();
  h5::Provenance p = provenance;
  p.extra["units"] = std::string("SI (m, kg, s, rad)");
  p.extra["model"] = b.model_path;
  p.extra["num_modes_stored"] = static_cast<std::int64_t>(m);
  p.extra["num_nodes"] = static_cast<std::int64_t>(n);
  if (b.fmax_hz) p.extra["fmax_hz"] = *b.fmax_hz;
  if (b.num_modes) p.extra["modes"] = static_cast<std::int64_t>(*b.num_modes);
  if (b.shift_hz) p.extra["shift_hz"] = *b.shift_hz;
  if (b.sturm_count >= 0) {
    p.extra["sturm_count"] = static_cast<std::int64_t>(b.sturm_count);
    p.extra["found_below_fmax"] = static_cast<std::int64_t>(b.found_below_fmax);
  }
  p.extra["sturm_upper_hz"] = b.sturm_upper_hz;
  p.extra["sturm_window_count"] = static_cast<std::int64_t>(b.sturm_window_count);
  h5::write_provenance(f, p);
  h5::write_schema(f, kModalBasisSchema);

  H5::Group root = f.openGroup("/");
  H5::Group nodes = h5::ensure_group(root, "nodes");
  h5::write_ints(nodes, "id", b.node_ids);
  h5::write_matrix(nodes, "xyz", h5::RowMatrix(b.coords), "m");
  H5::Group sets = h5::ensure_group(root, "sets");
  for (const auto& [name, ids] : b.node_sets) h5::write_ints(sets, name, ids);
  if (!b.element_ids.empty()) {
    H5::Group elements = h5::ensure_group(root, "elements");
    h5::write_ints(elements, "id", b.element_ids);
    h5::write_strings(elements, "type", b.element_types);
    h5::write_strings(elements, "elset", b.element_sets);
    write_element_nodes(elements, b.element_nodes);
  }

  H5::Group modes = h5::ensure_group(root, "modes");
  h5::write_vector(modes, "frequency_hz", b.frequency_hz, "Hz");
  h5::write_vector(modes, "omega_rad_s", b.omega_rad_s, "rad/s");
  h5::write_vector(modes, "modal_mass", b.modal_mass, "1 (mass-normalised: phi^T M phi)");
  h5::write_tensor3(modes, "shapes", b.shapes.data(),
                    {static_cast<std::size_t>(m), static_cast<std::size_t>(n), 6},
                    "m/sqrt(kg) for UX UY UZ, rad/sqrt(kg) for RX RY RZ",
                    {{"dofs", std::string("UX UY UZ RX RY RZ")}, {"axes", std::string("global")}});
  if (b.participation.rows() == m && m > 0) {
    H5::Group part = h5::ensure_group(modes, "participation");
    H5::Group eff = h5::ensure_group(modes, "effective_mass");
    H5::Group cum = h5::ensure_group(modes, "cumulative_ratio");
    for (int d = 0; d < 6; ++d) {
      const std::string dir = kDirectionNames[static_cast<std::size_t>(d)];
      h5::write_vector(part, dir, b.participation.col(d), d < 3 ? "sqrt(kg)" : "sqrt(kg) m");
      h5::write_vector(eff, dir, b.effective_mass.col(d), effective_mass_units(d),
                       {{"total", b.total_mass[d]}});
      h5::write_vector(cum, dir, b.cumulative_ratio.col(d), "1");
    }
    h5::write_vector(modes, "reference_point", b.reference_point, "m");
  }
  if (b.dominant.size() == static_cast<std::size_t>(m)) {
    h5::write_strings(modes, "dominant", b.dominant);
    H5::DataSet ds = modes.openDataSet("dominant");
    h5::set_attr(ds, "node_set", b.dominant_set.empty() ? std::string("(all nodes)") : b.dominant_set);
  }
  out.commit();
}

namespace {
// /nodes and /sets of an open, schema-checked file.
ModalNodes read_nodes(const H5::Group& root, const std::string& path) {
  for (const char* required : {"nodes/id", "nodes/xyz"})
    if (!h5::exists(root, required))
      throw std::runtime_error(fmt::format("{}: not a wvbi modal basis (no /{})", path, required));
  ModalNodes out;
  const H5::Group nodes = root.openGroup("nodes");
  out.ids = h5::read_ints(nodes, "id");
  const h5::RowMatrix xyz = h5::read_matrix(nodes, "xyz");
  if (xyz.rows() != static_cast<Eigen::Index>(out.ids.size()) || xyz.cols() != 3)
    throw std::runtime_error(fmt::format("{}: /nodes/xyz is {}x{}, expected {}x3", path,
                                         xyz.rows(), xyz.cols(), out.ids.size()));
  out.coords = xyz;
  if (h5::exists(root, "sets")) {
    const H5::Group sets = root.openGroup("sets");
    for (hsize_t i = 0; i < sets.getNumObjs(); ++i) {
      const std::string name = sets.getObjnameByIdx(i);
      out.sets[name] = h5::read_ints(sets, name);
    }
  }
  return out;
}
}  // namespace

ModalNodes read_modal_nodes(const std::string& path) {
  const auto lock = h5::lock();
  const H5::H5File f = h5::open_file(path);
  h5::check_schema(f, path, kModalBasisSchema);
  return read_nodes(f.openGroup("/"), path);
}

ModalBasis read_modal_basis(const std::string& path) {
  const auto lock = h5::lock();
  const H5::H5File f = h5::open_file(path);
  h5::check_schema(f, path, kModalBasisSchema);
  const H5::Group root = f.openGroup("/");
  for (const char* required : {"modes/frequency_hz", "modes/shapes"})
    if (!h5::exists(root, required))
      throw std::runtime_error(fmt::format("{}: not a wvbi modal basis (no /{})", path, required));
  ModalBasis b;
  {
    ModalNodes nodes = read_nodes(root, path);
    b.node_ids = std::move(nodes.ids);
    b.coords = nodes.coords;
    b.node_sets = std::move(nodes.sets);
  }
  if (h5::exists(root, "elements")) {
    const H5::Group elements = root.openGroup("elements");
    b.element_ids = h5::read_ints(elements, "id");
    b.element_types = h5::read_strings(elements, "type");
    b.element_sets = h5::read_strings(elements, "elset");
    const std::vector<std::int64_t> flat = h5::read_ints(elements, "nodes");
    if (flat.size() != 3 * b.element_ids.size())
      throw std::runtime_error(fmt::format("{}: /elements/nodes has {} entries, expected {} x 3", path, flat.size(),
                                           b.element_ids.size()));
    b.element_nodes.resize(b.element_ids.size());
    for (std::size_t e = 0; e < b.element_ids.size(); ++e)
      for (std::size_t k = 0; k < 3; ++k) b.element_nodes[e][k] = flat[3 * e + k];
    check_elements(b, path);
  }
  const H5::Group modes = root.openGroup("modes");
  b.frequency_hz = h5::read_vector(modes, "frequency_hz");
  b.omega_rad_s = h5::read_vector(modes, "omega_rad_s");
  b.modal_mass = h5::read_vector(modes, "modal_mass");
  std::array<std::size_t, 3> dims{};
  const std::vector<double> shapes = h5::read_tensor3(modes, "shapes", dims);
  if (dims[0] != static_cast<std::size_t>(b.frequency_hz.size()) || dims[1] != b.node_ids.size() || dims[2] != 6)
    throw std::runtime_error(fmt::format("{}: /modes/shapes is {}x{}x{}, expected {}x{}x6", path, dims[0],
                                         dims[1], dims[2], b.frequency_hz.size(), b.node_ids.size()));
  b.shapes = Eigen::Map<const h5::RowMatrix>(shapes.data(), static_cast<Eigen::Index>(dims[0]),
                                             static_cast<Eigen::Index>(6 * dims[1]));
  const auto m = b.frequency_hz.size();
  if (h5::exists(modes, "participation")) {
    b.participation.resize(m, 6);
    b.effective_mass.resize(m, 6);
    b.cumulative_ratio.resize(m, 6);
    const H5::Group part = modes.openGroup("participation"), eff = modes.openGroup("effective_mass"),
                    cum = modes.openGroup("cumulative_ratio");
    for (int d = 0; d < 6; ++d) {
      const std::string dir = kDirectionNames[static_cast<std::size_t>(d)];
      b.participation.col(d) = h5::read_vector(part, dir);
      b.effective_mass.col(d) = h5::read_vector(eff, dir);
      b.cumulative_ratio.col(d) = h5::read_vector(cum, dir);
      b.total_mass[d] = h5::attr_double(eff.openDataSet(dir), "total");
    }
    b.reference_point = h5::read_vector(modes, "reference_point");
  }
  if (h5::exists(modes, "dominant")) {
    b.dominant = h5::read_strings(modes, "dominant");
    const std::string set = h5::attr_string(modes.openDataSet("dominant"), "node_set");
    b.dominant_set = set == "(all nodes)" ? "" : set;
  }
  if (h5::has_attr(root, "model")) b.model_path = h5::attr_string(root, "model");
  if (h5::has_attr(root, "fmax_hz")) b.fmax_hz = h5::attr_double(root, "fmax_hz");
  if (h5::has_attr(root, "shift_hz")) b.shift_hz = h5::attr_double(root, "shift_hz");
  if (h5::has_attr(root, "modes")) b.num_modes = static_cast<int>(h5::attr_int(root, "modes"));
  if (h5::has_attr(root, "sturm_upper_hz")) {
    b.sturm_upper_hz = h5::attr_double(root, "sturm_upper_hz");
    b.sturm_window_count = h5::attr_int(root, "sturm_window_count");
  }
  if (h5::has_attr(root, "sturm_count")) {
    b.sturm_count = h5::attr_int(root, "sturm_count");
    b.found_below_fmax = h5::attr_int(root, "found_below_fmax");
  }
  return b;
}

std::string format_modal_csv(const ModalBasis& b) {
  const auto m = static_cast<Eigen::Index>(b.num_modes_stored());
  const bool has_p = b.effective_mass.rows() == m && m > 0;
  const bool has_dom = b.dominant.size() == static_cast<std::size_t>(m);
  std::string out = "mode,frequency_hz,period_s,omega_rad_s,dominant,modal_mass";
  if (has_p) {
    for (int d = 0; d < 6; ++d)
      out += fmt::format(",eff_mass_{}_{}", kDirectionNames[static_cast<std::size_t>(d)],
                         d < 3 ? "kg" : "kgm2");
    for (int d = 0; d < 6; ++d) out += fmt::format(",cum_ratio_{}", kDirectionNames[static_cast<std::size_t>(d)]);
  }
  out += "\n";
  for (Eigen::Index k = 0; k < m; ++k) {
    const double f = b.frequency_hz[k];
    out += fmt::format("{},{:.17g},{},{:.17g},{},{:.17g}", k + 1, f,
                       f > 0 ? fmt::format("{:.17g}", 1.0 / f) : std::string("inf"), b.omega_rad_s[k],
                       has_dom ? b.dominant[static_cast<std::size_t>(k)] : std::string(""), b.modal_mass[k]);
    if (has_p) {
      for (int d = 0; d < 6; ++d) out += fmt::format(",{:.17g}", b.effective_mass(k, d));
      for (int d = 0; d < 6; ++d) out += fmt::format(",{:.17g}", b.cumulative_ratio(k, d));
    }
    out += "\n";
  }
  return out;
}

void write_modal_csv(const ModalBasis& b, const std::string& path) {
  write_file_atomically(path, format_modal_csv(b));
}

}  // namespace wvbi::modal
