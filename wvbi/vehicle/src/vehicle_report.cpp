// Text and CSV summaries of a vehicle: DOFs, modes on the suspension, static wheel loads.
#include "wvbi/vehicle/vehicle_report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "text_file.hpp"

namespace wvbi::vehicle {

namespace {

// Mode shape k scaled so that its largest |component| is 1.
Eigen::VectorXd unit_shape(const VehicleModes& m, Eigen::Index k) {
  const Eigen::VectorXd phi = m.shapes.col(k);
  const double s = phi.cwiseAbs().maxCoeff();
  return s > 0 ? Eigen::VectorXd(phi / s) : phi;
}

}  // namespace

void print_vehicle_report(std::FILE* out, const VehicleFile& v) {
  const VehicleModel& m = v.model;
  const auto n = m.num_dofs();
  std::string s;
  s += fmt::format("vehicle '{}': {} DOFs, total mass {:.1f} kg\n", m.name, n, m.total_mass_kg);
  if (!v.source.empty()) s += fmt::format("source: {}\n", v.source);
  s += "\nDOFs (vehicle axes: x forward, y left, z up; rotations right-handed)\n";
  for (int i = 0; i < n; ++i)
    s += fmt::format("  {:>3}  {:<26} M_ii = {:.6g}\n", i, m.dof_names[static_cast<std::size_t>(i)], m.M(i, i));

  s += "\nNatural frequencies on the suspension (tyres on a rigid road)\n";
  s += fmt::format("  {:>4} {:>12} {:>10} {:>9}  {}\n", "mode", "frequency_hz", "period_s", "zeta", "dominant DOF");
  for (Eigen::Index k = 0; k < v.modes.frequency_hz.size(); ++k) {
    const double f = v.modes.frequency_hz[k];
    s += fmt::format("  {:>4} {:>12.4f} {:>10.4f} {:>9.4f}  {}\n", k + 1, f, f > 0 ? 1 / f : INFINITY,
                     v.modes.damping_ratio[k], v.modes.dominant[static_cast<std::size_t>(k)]);
  }
  s += "  (zeta = phi^T C phi / (2 omega): the modal damping ratio, exact for classical damping)\n";

  s += "\nMode shapes (each column scaled to max |phi| = 1; components below 0.005 shown as .)\n";
  s += fmt::format("  {:<26}", "DOF \\ mode");
  for (Eigen::Index k = 0; k < v.modes.frequency_hz.size(); ++k) s += fmt::format("{:>7}", k + 1);
  s += "\n";
  std::vector<Eigen::VectorXd> shapes;
  for (Eigen::Index k = 0; k < v.modes.frequency_hz.size(); ++k) shapes.push_back(unit_shape(v.modes, k));
  for (int i = 0; i < n; ++i) {
    s += fmt::format("  {:<26}", m.dof_names[static_cast<std::size_t>(i)]);
    for (const auto& phi : shapes)
      s += std::abs(phi[i]) < 0.005 ? fmt::format("{:>7}", ".") : fmt::format("{:>7.2f}", phi[i]);
    s += "\n";
  }

  s += "\nStatic wheel loads on a rigid road (N, > 0 in compression)\n";
  double total = 0;
  for (std::size_t w = 0; w < m.wheels.size(); ++w) {
    const auto& c = m.wheels[w];
    s += fmt::format("  {:<14} x = {:>7.3f} m  y = {:>7.3f} m  {:>12.1f} N\n", c.name, c.x_m, c.y_m,
                     m.static_wheel_load_n[w]);
    total += m.static_wheel_load_n[w];
  }
  s += fmt::format("  {:<14} {:>37.1f} N (weight {:.1f} N)\n", "sum", total, m.total_mass_kg * 9.81);

  const AeroSpec& a = v.aero;
  s += fmt::format("\nAerodynamics: A_v = {} m2, h_v = {} m, rho = {} kg/m3, reference point [{}, {}, {}] m, ",
                   a.area_m2, a.height_m, a.air_density_kg_per_m3, a.reference_point_m.x(),
                   a.reference_point_m.y(), a.reference_point_m.z());
  if (a.model == CoefficientModel::Eq2)
    s += fmt::format("Eq. (2) with sigma = [{}]\n", fmt::join(a.sigma, ", "));
  else
    s += fmt::format("table of {} angles\n", a.table_psi_deg.size());
  if (!a.note.empty()) s += fmt::format("  note: {}\n", a.note);
  std::fputs(s.c_str(), out);
}

std::pair<std::string, std::string> write_vehicle_csv(const VehicleFile& v, const std::string& prefix) {
  const VehicleModel& m = v.model;
  std::string modes = "mode,frequency_hz,damping_ratio,dominant";
  for (const auto& d : m.dof_names) modes += "," + d;
  modes += "\n";
  for (Eigen::Index k = 0; k < v.modes.frequency_hz.size(); ++k) {
    modes += fmt::format("{},{:.17g},{:.17g},{}", k + 1, v.modes.frequency_hz[k], v.modes.damping_ratio[k],
                         v.modes.dominant[static_cast<std::size_t>(k)]);
    const Eigen::VectorXd phi = unit_shape(v.modes, k);
    for (Eigen::Index i = 0; i < phi.size(); ++i) modes += fmt::format(",{:.17g}", phi[i]);
    modes += "\n";
  }
  std::string wheels =
      "wheel,x_m,y_m,dof_vertical,dof_lateral,k_vertical_n_per_m,c_vertical_ns_per_m,k_lateral_n_per_m,"
      "c_lateral_ns_per_m,static_load_n\n";
  for (std::size_t w = 0; w < m.wheels.size(); ++w) {
    const auto& c = m.wheels[w];
    wheels += fmt::format("{},{:.17g},{:.17g},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", c.name, c.x_m,
                          c.y_m, c.dof_vertical, c.dof_lateral, c.k_vertical_n_per_m, c.c_vertical_ns_per_m,
                          c.k_lateral_n_per_m, c.c_lateral_ns_per_m, m.static_wheel_load_n[w]);
  }
  const std::vector<std::string> names = vehicle_csv_paths(prefix);
  const std::string& pm = names[0];
  const std::string& pw = names[1];
  detail::write_text_atomically(pm, modes);
  detail::write_text_atomically(pw, wheels);
  return {pm, pw};
}

std::vector<std::string> vehicle_csv_paths(const std::string& prefix) {
  return {prefix + "_modes.csv", prefix + "_wheels.csv"};
}

}  // namespace wvbi::vehicle
