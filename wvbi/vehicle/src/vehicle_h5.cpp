// vehicle.h5 writer and reader (layout: docs/formats.md, "Vehicle").
#include "wvbi/vehicle/vehicle_h5.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace wvbi::vehicle {

namespace {

const char* model_name(CoefficientModel m) { return m == CoefficientModel::Eq2 ? "eq2" : "table"; }

void require_finite(const Eigen::MatrixXd& a, const char* what, const std::string& path) {
  if (!a.allFinite())
    throw std::runtime_error(fmt::format("{}: refusing to write non-finite {}", path, what));
}

h5::RowMatrix row_major(const Eigen::MatrixXd& a) { return a; }

std::vector<std::int64_t> ints(const std::vector<WheelContact>& w, int WheelContact::*f) {
  std::vector<std::int64_t> out;
  for (const auto& c : w) out.push_back(c.*f);
  return out;
}

Eigen::VectorXd doubles(const std::vector<WheelContact>& w, double WheelContact::*f) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(w.size()));
  for (std::size_t i = 0; i < w.size(); ++i) out[static_cast<Eigen::Index>(i)] = w[i].*f;
  return out;
}

void check_shape(const std::string& path, const char* what, Eigen::Index rows, Eigen::Index cols,
                 Eigen::Index want_rows, Eigen::Index want_cols) {
  if (rows != want_rows || cols != want_cols)
    throw std::runtime_error(fmt::format("{}: {} has shape ({}, {}), expected ({}, {})", path, what,
                                         rows, cols, want_rows, want_cols));
}

}  // namespace

void write_vehicle_file(const std::string& path, const VehicleFile& v, const h5::Provenance& prov) {
  const VehicleModel& m = v.model;
  require_finite(m.M, "mass matrix", path);
  require_finite(m.C, "damping matrix", path);
  require_finite(m.K, "stiffness matrix", path);
  require_finite(m.gravity_load, "gravity load", path);
  require_finite(m.wind_load_map, "wind-load map", path);
  require_finite(v.modes.frequency_hz, "frequencies", path);
  require_finite(v.modes.shapes, "mode shapes", path);
  for (double f : m.static_wheel_load_n)
    if (!std::isfinite(f)) throw std::runtime_error(path + ": refusing to write non-finite wheel loads");

  auto lock = h5::lock();
  try {
    h5::OutputFile out(path);  // in memory until commit(): no partial file, ever
    H5::H5File& f = out.file();
    h5::write_provenance(f, prov);
    h5::write_schema(f, kVehicleSchema);
    H5::Group root = f.openGroup("/");
    h5::set_attr(root, "name", m.name);
    h5::set_attr(root, "source", v.source);

    H5::Group g = h5::ensure_group(root, "vehicle");
    h5::set_attr(g, "total_mass_kg", m.total_mass_kg);
    h5::write_strings(g, "dof_names", m.dof_names);
    h5::write_matrix(g, "M", row_major(m.M), "kg | kg*m^2 (by DOF)");
    h5::write_matrix(g, "C", row_major(m.C), "N*s/m | N*m*s/rad (by DOF)");
    h5::write_matrix(g, "K", row_major(m.K), "N/m | N*m/rad (by DOF)");
    h5::write_vector(g, "gravity_load", m.gravity_load, "N | N*m (by DOF)");
    h5::write_matrix(g, "wind_load_map", row_major(m.wind_load_map), "1 | m",
                     {{"columns", std::string("Fx,Fy,Fz,Mx,My,Mz (vehicle axes, at the aerodynamic "
                                              "reference point)")}});

    H5::Group w = h5::ensure_group(g, "wheels");
    std::vector<std::string> names;
    for (const auto& c : m.wheels) names.push_back(c.name);
    h5::write_strings(w, "name", names);
    h5::write_vector(w, "x_m", doubles(m.wheels, &WheelContact::x_m), "m");
    h5::write_vector(w, "y_m", doubles(m.wheels, &WheelContact::y_m), "m");
    h5::write_ints(w, "dof_vertical", ints(m.wheels, &WheelContact::dof_vertical));
    h5::write_ints(w, "dof_lateral", ints(m.wheels, &WheelContact::dof_lateral));
    h5::write_vector(w, "k_vertical", doubles(m.wheels, &WheelContact::k_vertical_n_per_m), "N/m");
    h5::write_vector(w, "c_vertical", doubles(m.wheels, &WheelContact::c_vertical_ns_per_m), "N*s/m");
    h5::write_vector(w, "k_lateral", doubles(m.wheels, &WheelContact::k_lateral_n_per_m), "N/m");
    h5::write_vector(w, "c_lateral", doubles(m.wheels, &WheelContact::c_lateral_ns_per_m), "N*s/m");
    h5::write_vector(w, "static_load",
                     Eigen::Map<const Eigen::VectorXd>(m.static_wheel_load_n.data(),
                                                       static_cast<Eigen::Index>(m.static_wheel_load_n.size())),
                     "N");

    const AeroSpec& a = v.aero;
    H5::Group ag = h5::ensure_group(root, "aero");
    h5::set_attrs(ag, {{"area_m2", a.area_m2},
                       {"height_m", a.height_m},
                       {"air_density_kg_m3", a.air_density_kg_per_m3},
                       {"body", a.body},
                       {"model", std::string(model_name(a.model))},
                       {"note", a.note}});
    h5::write_vector(ag, "reference_point_m", a.reference_point_m, "m");
    if (a.model == CoefficientModel::Eq2) {
      h5::write_vector(ag, "sigma", Eigen::Map<const Eigen::VectorXd>(a.sigma.data(), 6), "1");
    } else {
      const auto rows = static_cast<Eigen::Index>(a.table_psi_deg.size());
      h5::RowMatrix t(rows, 6);
      for (Eigen::Index i = 0; i < rows; ++i)
        for (int k = 0; k < 6; ++k) t(i, k) = a.table[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
      h5::write_vector(ag, "table_psi_deg",
                       Eigen::Map<const Eigen::VectorXd>(a.table_psi_deg.data(), rows), "deg");
      h5::write_matrix(ag, "table", t, "1", {{"columns", std::string("side,lift,drag,yaw,pitch,roll")}});
    }

    H5::Group mg = h5::ensure_group(root, "modes");
    h5::write_vector(mg, "frequency_hz", v.modes.frequency_hz, "Hz");
    h5::write_vector(mg, "damping_ratio", v.modes.damping_ratio, "1");
    // (modes, dofs): row k is mode k, mass-normalised.
    h5::write_matrix(mg, "shapes", row_major(v.modes.shapes.transpose()), "mass-normalised");
    h5::write_strings(mg, "dominant", v.modes.dominant);
    out.commit();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("{}: HDF5 write failed: {}", path, e.getDetailMsg()));
  }
}

VehicleFile read_vehicle_file(const std::string& path) {
  auto lock = h5::lock();
  VehicleFile v;
  try {
    H5::H5File file = h5::open_file(path);
    h5::check_schema(file, path, kVehicleSchema);
    H5::Group f = file.openGroup("/");
    VehicleModel& m = v.model;
    m.name = h5::attr_string(f, "name");
    v.source = h5::attr_string(f, "source");
    H5::Group g = f.openGroup("vehicle");
    m.total_mass_kg = h5::attr_double(g, "total_mass_kg");
    m.dof_names = h5::read_strings(g, "dof_names");
    const auto n = static_cast<Eigen::Index>(m.dof_names.size());
    m.M = h5::read_matrix(g, "M");
    m.C = h5::read_matrix(g, "C");
    m.K = h5::read_matrix(g, "K");
    m.gravity_load = h5::read_vector(g, "gravity_load");
    m.wind_load_map = h5::read_matrix(g, "wind_load_map");
    check_shape(path, "vehicle/M", m.M.rows(), m.M.cols(), n, n);
    check_shape(path, "vehicle/C", m.C.rows(), m.C.cols(), n, n);
    check_shape(path, "vehicle/K", m.K.rows(), m.K.cols(), n, n);
    check_shape(path, "vehicle/gravity_load", m.gravity_load.size(), 1, n, 1);
    check_shape(path, "vehicle/wind_load_map", m.wind_load_map.rows(), m.wind_load_map.cols(), n, 6);

    H5::Group w = g.openGroup("wheels");
    const auto names = h5::read_strings(w, "name");
    const auto x = h5::read_vector(w, "x_m"), y = h5::read_vector(w, "y_m");
    const auto dv = h5::read_ints(w, "dof_vertical"), dl = h5::read_ints(w, "dof_lateral");
    const auto kv = h5::read_vector(w, "k_vertical"), cv = h5::read_vector(w, "c_vertical");
    const auto kl = h5::read_vector(w, "k_lateral"), cl = h5::read_vector(w, "c_lateral");
    const auto load = h5::read_vector(w, "static_load");
    const auto nw = static_cast<Eigen::Index>(names.size());
    for (const Eigen::Index size : {x.size(), y.size(), static_cast<Eigen::Index>(dv.size()),
                                    static_cast<Eigen::Index>(dl.size()), kv.size(), cv.size(),
                                    kl.size(), cl.size(), load.size()})
      if (size != nw)
        throw std::runtime_error(fmt::format("{}: vehicle/wheels: datasets of different lengths", path));
    for (Eigen::Index i = 0; i < nw; ++i) {
      const auto s = static_cast<std::size_t>(i);
      if (dv[s] < 0 || dv[s] >= n || dl[s] < -1 || dl[s] >= n)
        throw std::runtime_error(fmt::format("{}: wheel '{}': DOF index out of range", path, names[s]));
      WheelContact c;
      c.name = names[s];
      c.x_m = x[i];
      c.y_m = y[i];
      c.dof_vertical = static_cast<int>(dv[s]);
      c.dof_lateral = static_cast<int>(dl[s]);
      c.k_vertical_n_per_m = kv[i];
      c.c_vertical_ns_per_m = cv[i];
      c.k_lateral_n_per_m = kl[i];
      c.c_lateral_ns_per_m = cl[i];
      m.wheels.push_back(c);
      m.static_wheel_load_n.push_back(load[i]);
    }

    H5::Group ag = f.openGroup("aero");
    AeroSpec& a = v.aero;
    a.area_m2 = h5::attr_double(ag, "area_m2");
    a.height_m = h5::attr_double(ag, "height_m");
    a.air_density_kg_per_m3 = h5::attr_double(ag, "air_density_kg_m3");
    a.body = h5::attr_string(ag, "body");
    a.note = h5::attr_string(ag, "note");
    const std::string model = h5::attr_string(ag, "model");
    const Eigen::VectorXd ref = h5::read_vector(ag, "reference_point_m");
    check_shape(path, "aero/reference_point_m", ref.size(), 1, 3, 1);
    a.reference_point_m = ref;
    if (model == "eq2") {
      a.model = CoefficientModel::Eq2;
      const Eigen::VectorXd s = h5::read_vector(ag, "sigma");
      check_shape(path, "aero/sigma", s.size(), 1, 6, 1);
      for (int k = 0; k < 6; ++k) a.sigma[static_cast<std::size_t>(k)] = s[k];
    } else if (model == "table") {
      a.model = CoefficientModel::Table;
      const Eigen::VectorXd p = h5::read_vector(ag, "table_psi_deg");
      const h5::RowMatrix t = h5::read_matrix(ag, "table");
      check_shape(path, "aero/table", t.rows(), t.cols(), p.size(), 6);
      a.table_psi_deg.assign(p.data(), p.data() + p.size());
      for (int k = 0; k < 6; ++k)
        for (Eigen::Index i = 0; i < t.rows(); ++i) a.table[static_cast<std::size_t>(k)].push_back(t(i, k));
    } else {
      throw std::runtime_error(fmt::format("{}: aero/model '{}' is neither eq2 nor table", path, model));
    }

    H5::Group mg = f.openGroup("modes");
    v.modes.frequency_hz = h5::read_vector(mg, "frequency_hz");
    v.modes.damping_ratio = h5::read_vector(mg, "damping_ratio");
    v.modes.shapes = h5::read_matrix(mg, "shapes").transpose();
    v.modes.dominant = h5::read_strings(mg, "dominant");
    check_shape(path, "modes/shapes", v.modes.shapes.cols(), v.modes.shapes.rows(),
                v.modes.frequency_hz.size(), n);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("{}: not a readable vehicle file: {}", path, e.getDetailMsg()));
  }
  return v;
}

}  // namespace wvbi::vehicle
