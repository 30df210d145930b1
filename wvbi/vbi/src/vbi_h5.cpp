// run.h5 of the `vbi` stage and its CSV summary (docs/formats.md, "VBI run (HDF5)").
#include "wvbi/vbi/vbi_h5.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace wvbi::vbi {

namespace {

void check_finite(const Eigen::Ref<const Eigen::MatrixXd>& m, const std::string& path, const std::string& what) {
  if (!m.allFinite()) throw std::runtime_error(fmt::format("{}: refusing to write non-finite values in {}", path, what));
}

// Eigen (steps x n, column-major) as an HDF5 (steps, n) dataset.
void write_rows(H5::Group& g, const std::string& name, const Eigen::MatrixXd& m, const std::string& units,
                const std::string& path) {
  check_finite(m, path, g.getObjName() + "/" + name);
  h5::write_matrix(g, name, h5::RowMatrix(m), units);
}
void write_vec(H5::Group& g, const std::string& name, const Eigen::VectorXd& v, const std::string& units,
               const std::string& path) {
  check_finite(v, path, g.getObjName() + "/" + name);
  h5::write_vector(g, name, v, units);
}

void write_peak(H5::Group& g, const std::string& name, const RiskPeak& p) {
  h5::set_attr(g, name + "_peak", p.value);
  h5::set_attr(g, name + "_peak_t_s", p.t_s);
  h5::set_attr(g, name + "_peak_x_m", p.x_ref_m);
}
RiskPeak read_peak(const H5::Group& g, const std::string& name) {
  RiskPeak p;
  p.value = h5::attr_double(g, name + "_peak");
  p.t_s = h5::attr_double(g, name + "_peak_t_s");
  p.x_ref_m = h5::attr_double(g, name + "_peak_x_m");
  p.found = h5::attr_int(g, "on_deck_steps") > 0;
  return p;
}

}  // namespace

void write_vbi_file(const std::string& path, const VbiOutput& out, const h5::Provenance& provenance) {
  const RunResult& r = out.run;
  if (out.risk.size() != r.vehicles.size() || out.vehicles.size() != r.vehicles.size())
    throw std::invalid_argument("vbi file: vehicles, histories and risk differ in number");
  const auto lock = h5::lock();
  h5::OutputFile file(path);  // in memory until commit(): no partial file, ever
  H5::H5File& f = file.file();
  h5::Provenance p = provenance;
  p.extra["units"] = std::string("SI (m, kg, s, N, rad)");
  p.extra["dt_s"] = r.dt_s;
  p.extra["steps"] = static_cast<std::int64_t>(r.steps);
  p.extra["scheme"] = out.scheme;
  p.extra["mu_c"] = out.mu_c;
  p.extra["num_vehicles"] = static_cast<std::int64_t>(r.vehicles.size());
  p.extra["config"] = out.config_yaml;
  p.extra["max_coupled_contacts"] = static_cast<std::int64_t>(r.max_coupled_contacts);
  // No wall-clock time in the file (it goes to the log): identical runs give identical bytes.
  if (out.wind_beta_deg) p.extra["wind_beta_deg"] = *out.wind_beta_deg;
  if (out.wind_record) p.extra["wind_record"] = *out.wind_record;
  h5::write_provenance(f, p);
  h5::write_schema(f, kVbiSchema);
  H5::Group root = f.openGroup("/");
  H5::Group bridge = h5::ensure_group(root, "bridge");
  write_vec(bridge, "t_s", r.t_s, "s", path);
  write_rows(bridge, "q", r.q_b, "sqrt(kg) m (modal coordinates of mass-normalised modes)", path);
  h5::write_ints(bridge, "monitor_node_id", out.monitor_node_ids);
  write_rows(bridge, "monitor", r.monitor, "m (UX UY UZ), rad (RX RY RZ); 6 columns per monitor node", path);
  H5::Group vehicles = h5::ensure_group(root, "vehicles");
  for (std::size_t v = 0; v < r.vehicles.size(); ++v) {
    const VehicleHistory& h = r.vehicles[v];
    const RiskHistory& k = out.risk[v];
    const VehicleInfo& info = out.vehicles[v];
    H5::Group g = h5::ensure_group(vehicles, fmt::format("{}", v));
    h5::set_attr(g, "name", info.name);
    h5::set_attr(g, "lane", info.lane);
    h5::set_attr(g, "speed_mps", info.speed_mps);
    h5::set_attr(g, "entry_time_s", info.entry_time_s);
    h5::set_attr(g, "first_step", static_cast<std::int64_t>(h.first_step));
    h5::write_strings(g, "dof_names", info.dof_names);
    h5::write_strings(g, "wheel_names", info.wheel_names);
    write_vec(g, "t_s", h.t_s, "s", path);
    write_vec(g, "x_ref_m", h.x_ref_m, "m", path);
    write_rows(g, "q", h.q, "m, rad (absolute, gravity included)", path);
    write_rows(g, "Fz_n", h.Fz_n, "N (road on wheel, + up = compression)", path);
    write_rows(g, "Fy_n", h.Fy_n, "N (road on wheel, vehicle axes, + to the vehicle's left)", path);
    write_vec(g, "U_r_mps", h.U_r_mps, "m/s", path);
    write_vec(g, "psi_rad", h.psi_rad, "rad", path);
    write_vec(g, "side_force_n", h.side_force_n, "N", path);
    write_vec(g, "across_wind_local_mps", h.across_wind_local_mps, "m/s (+ towards the vehicle's left)", path);
    write_rows(g, "wind_load", h.wind_load, "N, N m: Fx Fy Fz Mx My Mz, vehicle axes", path);
    std::vector<std::int64_t> on(h.on_deck.begin(), h.on_deck.end());
    h5::write_ints(g, "on_deck", on);
    write_vec(g, "eta_o", k.eta_o, "1", path);
    write_vec(g, "eta_s", k.eta_s, "1", path);
    write_vec(g, "eta_y", k.eta_y, "1", path);
    long long on_steps = 0;
    for (auto b : h.on_deck) on_steps += b;
    h5::set_attr(g, "on_deck_steps", static_cast<std::int64_t>(on_steps));
    write_peak(g, "eta_o", k.peak_o);
    write_peak(g, "eta_s", k.peak_s);
    write_peak(g, "eta_y", k.peak_y);
    h5::set_attr(g, "lift_off", static_cast<std::int64_t>(k.lift_off));
    h5::set_attr(g, "lift_off_t_s", k.lift_off_t_s);
    h5::set_attr(g, "lift_off_wheel", k.lift_off_wheel);
    h5::set_attr(g, "accident_o", static_cast<std::int64_t>(k.accident_o));
    h5::set_attr(g, "accident_s", static_cast<std::int64_t>(k.accident_s));
    h5::set_attr(g, "accident_y", static_cast<std::int64_t>(k.accident_y));
  }
  file.commit();
}

VbiOutput read_vbi_file(const std::string& path) {
  const auto lock = h5::lock();
  const H5::H5File f = h5::open_file(path);
  const H5::Group root = f.openGroup("/");
  h5::check_schema(f, path, kVbiSchema);
  VbiOutput out;
  RunResult& r = out.run;
  r.dt_s = h5::attr_double(root, "dt_s");
  r.steps = static_cast<int>(h5::attr_int(root, "steps"));
  out.scheme = h5::attr_string(root, "scheme");
  out.mu_c = h5::attr_double(root, "mu_c");
  out.config_yaml = h5::attr_string(root, "config");
  r.max_coupled_contacts = static_cast<int>(h5::attr_int(root, "max_coupled_contacts"));
  if (h5::has_attr(root, "wind_beta_deg")) out.wind_beta_deg = h5::attr_double(root, "wind_beta_deg");
  if (h5::has_attr(root, "wind_record")) out.wind_record = h5::attr_int(root, "wind_record");
  const H5::Group bridge = root.openGroup("bridge");
  r.t_s = h5::read_vector(bridge, "t_s");
  r.q_b = h5::read_matrix(bridge, "q");
  out.monitor_node_ids = h5::read_ints(bridge, "monitor_node_id");
  r.monitor = h5::read_matrix(bridge, "monitor");
  const auto nv = h5::attr_int(root, "num_vehicles");
  const H5::Group vehicles = root.openGroup("vehicles");
  for (std::int64_t v = 0; v < nv; ++v) {
    const H5::Group g = vehicles.openGroup(fmt::format("{}", v));
    VehicleInfo info;
    info.name = h5::attr_string(g, "name");
    info.lane = h5::attr_string(g, "lane");
    info.speed_mps = h5::attr_double(g, "speed_mps");
    info.entry_time_s = h5::attr_double(g, "entry_time_s");
    info.dof_names = h5::read_strings(g, "dof_names");
    info.wheel_names = h5::read_strings(g, "wheel_names");
    VehicleHistory h;
    h.first_step = static_cast<int>(h5::attr_int(g, "first_step"));
    h.t_s = h5::read_vector(g, "t_s");
    h.steps = static_cast<int>(h.t_s.size());
    h.x_ref_m = h5::read_vector(g, "x_ref_m");
    h.q = h5::read_matrix(g, "q");
    h.Fz_n = h5::read_matrix(g, "Fz_n");
    h.Fy_n = h5::read_matrix(g, "Fy_n");
    h.U_r_mps = h5::read_vector(g, "U_r_mps");
    h.psi_rad = h5::read_vector(g, "psi_rad");
    h.side_force_n = h5::read_vector(g, "side_force_n");
    h.across_wind_local_mps = h5::read_vector(g, "across_wind_local_mps");
    h.wind_load = h5::read_matrix(g, "wind_load");
    for (auto b : h5::read_ints(g, "on_deck")) h.on_deck.push_back(static_cast<unsigned char>(b));
    RiskHistory k;
    k.eta_o = h5::read_vector(g, "eta_o");
    k.eta_s = h5::read_vector(g, "eta_s");
    k.eta_y = h5::read_vector(g, "eta_y");
    k.peak_o = read_peak(g, "eta_o");
    k.peak_s = read_peak(g, "eta_s");
    k.peak_y = read_peak(g, "eta_y");
    k.lift_off = h5::attr_int(g, "lift_off") != 0;
    k.lift_off_t_s = h5::attr_double(g, "lift_off_t_s");
    k.lift_off_wheel = h5::attr_string(g, "lift_off_wheel");
    k.accident_o = h5::attr_int(g, "accident_o") != 0;
    k.accident_s = h5::attr_int(g, "accident_s") != 0;
    k.accident_y = h5::attr_int(g, "accident_y") != 0;
    r.vehicles.push_back(std::move(h));
    out.risk.push_back(std::move(k));
    out.vehicles.push_back(std::move(info));
  }
  return out;
}

std::string format_vbi_summary_csv(const VbiOutput& out) {
  std::string s =
      "vehicle,name,lane,speed_kmh,entry_time_s,eta_o_peak,eta_o_t_s,eta_o_x_m,eta_s_peak,eta_s_t_s,eta_s_x_m,"
      "eta_y_peak,eta_y_t_s,eta_y_x_m,lift_off,lift_off_t_s,lift_off_wheel,accident_o,accident_s,accident_y\n";
  for (std::size_t v = 0; v < out.vehicles.size(); ++v) {
    const VehicleInfo& i = out.vehicles[v];
    const RiskHistory& k = out.risk[v];
    s += fmt::format("{},{},{},{:.17g},{:.17g}", v, i.name, i.lane, i.speed_mps * 3.6, i.entry_time_s);
    for (const RiskPeak* p : {&k.peak_o, &k.peak_s, &k.peak_y})
      s += fmt::format(",{:.17g},{:.17g},{:.17g}", p->value, p->t_s, p->x_ref_m);
    s += fmt::format(",{},{},{},{},{},{}\n", k.lift_off ? 1 : 0, k.lift_off ? fmt::format("{:.17g}", k.lift_off_t_s) : "",
                     k.lift_off_wheel, k.accident_o ? 1 : 0, k.accident_s ? 1 : 0, k.accident_y ? 1 : 0);
  }
  return s;
}

std::string format_vbi_peak_table(const VbiOutput& r) {
  std::string out = fmt::format("Peak accident-risk ratios (Eq. 28, mu_c = {}) while on the deck:\n", r.mu_c);
  out += fmt::format("  {:>3} {:<16} {:<10} {:>9}  {:>22}  {:>22}  {:>22}  {}\n", "#", "vehicle", "lane",
                     "km/h", "eta_o (t s, x m)", "eta_s (t s, x m)", "eta_y (t s, x m)", "flags");
  auto cell = [](const RiskPeak& p) {
    return p.found ? fmt::format("{:.4f} ({:.2f}, {:.1f})", p.value, p.t_s, p.x_ref_m)
                   : std::string("never on deck");
  };
  for (std::size_t v = 0; v < r.vehicles.size(); ++v) {
    const auto& k = r.risk[v];
    std::string flags;
    if (k.lift_off) flags += fmt::format("lift-off {} at {:.2f} s ", k.lift_off_wheel, k.lift_off_t_s);
    if (k.accident_o) flags += "OVERTURNING ";
    if (k.accident_s) flags += "SIDE-SLIP ";
    if (k.accident_y) flags += "YAWING ";
    out += fmt::format("  {:>3} {:<16} {:<10} {:>9.2f}  {:>22}  {:>22}  {:>22}  {}\n", v, r.vehicles[v].name,
                       r.vehicles[v].lane, r.vehicles[v].speed_mps * 3.6, cell(k.peak_o), cell(k.peak_s),
                       cell(k.peak_y), flags);
  }
  return out;
}

}  // namespace wvbi::vbi
