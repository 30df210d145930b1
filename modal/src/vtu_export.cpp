#include "modal/vtu_export.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <unordered_map>

namespace wvbi::modal {

namespace {

std::vector<std::int64_t> set_members(const ModalBasis& b, const std::string& name) {
  const auto it = b.node_sets.find(name);
  if (it == b.node_sets.end()) {
    std::string known;
    for (const auto& [n, ids] : b.node_sets) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument(fmt::format("node set '{}' is not in the modal basis (sets: {})",
                                            name, known.empty() ? "none" : known));
  }
  return it->second;
}

}  // namespace

MeshGrid mesh_grid(const ModalBasis& b, const std::string& node_set,
                   const std::vector<std::int64_t>& node_ids) {
  if (!node_set.empty() && !node_ids.empty())
    throw std::invalid_argument("give a node set or a list of nodes, not both");
  MeshGrid m;
  std::unordered_map<std::int64_t, Eigen::Index> row_of;
  for (std::size_t i = 0; i < b.node_ids.size(); ++i)
    row_of[b.node_ids[i]] = static_cast<Eigen::Index>(i);
  if (node_set.empty() && node_ids.empty()) {
    for (std::size_t i = 0; i < b.node_ids.size(); ++i) m.rows.push_back(static_cast<Eigen::Index>(i));
  } else {
    const std::string what = node_set.empty() ? "the node list" : "node set '" + node_set + "'";
    std::unordered_map<std::int64_t, char> seen;
    for (std::int64_t id : node_set.empty() ? node_ids : set_members(b, node_set)) {
      const auto it = row_of.find(id);
      if (it == row_of.end())
        throw std::invalid_argument(
            fmt::format("{} names node {}, which the modal basis has not", what, id));
      if (seen[id]++) continue;  // a node listed twice is one point
      m.rows.push_back(it->second);
    }
  }
  std::unordered_map<std::int64_t, std::int64_t> point_of;  // node id -> point index
  vtk::IntArray ids{"node_id", {}};
  for (std::size_t p = 0; p < m.rows.size(); ++p) {
    const Eigen::Index r = m.rows[p];
    for (int d = 0; d < 3; ++d) m.grid.points.push_back(b.coords(r, d));
    ids.values.push_back(b.node_ids[static_cast<std::size_t>(r)]);
    point_of[b.node_ids[static_cast<std::size_t>(r)]] = static_cast<std::int64_t>(p);
  }
  std::vector<char> on_cell(m.rows.size(), 0);
  for (const auto& en : b.element_nodes) {
    const bool three = en[2] >= 0;
    const int count = three ? 3 : 2;
    std::int64_t p[3] = {-1, -1, -1};
    bool inside = true;
    for (int k = 0; k < count && inside; ++k) {
      const auto it = point_of.find(en[static_cast<std::size_t>(k)]);
      inside = it != point_of.end();
      if (inside) p[k] = it->second;
    }
    if (!inside) continue;
    // The basis stores a B32 as end, middle, end; VTK's quadratic edge wants end, end, middle.
    if (three)
      m.grid.add_cell(vtk::kQuadraticEdge, {p[0], p[2], p[1]});
    else
      m.grid.add_cell(vtk::kLine, {p[0], p[1]});
    for (int k = 0; k < count; ++k) on_cell[static_cast<std::size_t>(p[k])] = 1;
  }
  // Points on no exported element (lumped masses, springs, a monitor set) stay visible.
  for (std::size_t p = 0; p < on_cell.size(); ++p)
    if (!on_cell[p]) m.grid.add_cell(vtk::kVertex, {static_cast<std::int64_t>(p)});
  m.grid.point_ids.push_back(std::move(ids));
  return m;
}

void set_motion(MeshGrid& mesh, const Eigen::Ref<const Eigen::RowVectorXd>& u,
                const std::string& prefix) {
  vtk::Array disp{prefix + "displacement", 3, {}, {"UX", "UY", "UZ"}};
  vtk::Array rot{prefix + "rotation", 3, {}, {"RX", "RY", "RZ"}};
  disp.values.reserve(3 * mesh.rows.size());
  rot.values.reserve(3 * mesh.rows.size());
  for (const Eigen::Index r : mesh.rows) {
    for (int d = 0; d < 3; ++d) disp.values.push_back(u(6 * r + d));
    for (int d = 3; d < 6; ++d) rot.values.push_back(u(6 * r + d));
  }
  mesh.grid.point_data.push_back(std::move(disp));
  mesh.grid.point_data.push_back(std::move(rot));
}

std::vector<std::filesystem::path> export_modes_vtu(const ModalBasis& b,
                                                    const std::filesystem::path& dir,
                                                    const VtuExportOptions& o) {
  const std::size_t m = b.num_modes_stored();
  if (m == 0) throw std::invalid_argument("the modal basis holds no mode to export");
  std::filesystem::create_directories(dir);
  const MeshGrid base = mesh_grid(b, o.node_set, o.node_ids);
  std::vector<std::filesystem::path> written;

  vtk::Array freq{"frequency_hz", 1, {b.frequency_hz.data(), b.frequency_hz.data() + m}, {}};
  vtk::Array omega{"omega_rad_s", 1, {b.omega_rad_s.data(), b.omega_rad_s.data() + m}, {}};
  vtk::Array number{"mode", 1, {}, {}};
  for (std::size_t i = 0; i < m; ++i) number.values.push_back(static_cast<double>(i + 1));

  MeshGrid all = base;
  all.grid.field_data = {freq, omega, number};
  for (std::size_t i = 0; i < m; ++i)
    set_motion(all, b.shapes.row(static_cast<Eigen::Index>(i)),
               vtk::numbered_name("mode", i + 1, m, "_"));
  all.grid.active_vectors = all.grid.point_data.front().name;  // mode 1
  written.push_back(dir / "modes.vtu");
  vtk::write_vtu(written.back(), all.grid, o.encoding);
  if (!o.pvd) return written;

  std::vector<vtk::PvdEntry> entries;
  for (std::size_t i = 0; i < m; ++i) {
    MeshGrid one = base;
    const auto k = static_cast<Eigen::Index>(i);
    one.grid.field_data = {{"frequency_hz", 1, {b.frequency_hz(k)}, {}},
                           {"omega_rad_s", 1, {b.omega_rad_s(k)}, {}},
                           {"mode", 1, {static_cast<double>(i + 1)}, {}}};
    set_motion(one, b.shapes.row(k));
    one.grid.active_vectors = "displacement";
    const std::string name = vtk::numbered_name("mode", i + 1, m, ".vtu");
    vtk::write_vtu(dir / name, one.grid, o.encoding);
    written.push_back(dir / name);
    entries.push_back({static_cast<double>(i + 1), name});
  }
  written.push_back(dir / "modes.pvd");
  vtk::write_pvd(written.back(), entries);
  return written;
}

std::vector<std::filesystem::path> export_modal_history_vtu(
    const ModalBasis& b, const Eigen::Ref<const Eigen::MatrixXd>& q, const Eigen::VectorXd& t,
    const std::filesystem::path& dir, const std::string& stem, const VtuExportOptions& o,
    const std::vector<vtk::Array>& field_data) {
  const auto m = static_cast<Eigen::Index>(b.num_modes_stored());
  if (q.rows() != m)
    throw std::invalid_argument(fmt::format(
        "the response has {} modal coordinates but the modal basis {} modes", q.rows(), m));
  if (q.cols() != t.size())
    throw std::invalid_argument(
        fmt::format("the response has {} steps but {} times", q.cols(), t.size()));
  if (t.size() == 0) throw std::invalid_argument("the response holds no time step to export");
  if (o.stride == 0) throw std::invalid_argument("the step stride must be at least 1");
  std::filesystem::create_directories(dir);
  const MeshGrid base = mesh_grid(b, o.node_set, o.node_ids);
  const auto stride = static_cast<Eigen::Index>(o.stride);
  const std::size_t files = static_cast<std::size_t>((t.size() - 1) / stride + 1);
  std::vector<std::filesystem::path> written;
  std::vector<vtk::PvdEntry> entries;
  Eigen::RowVectorXd u(b.shapes.cols());
  std::size_t n = 0;
  for (Eigen::Index k = 0; k < t.size(); k += stride, ++n) {
    u.noalias() = q.col(k).transpose() * b.shapes;  // u = Σ_i q_i φ_i (all 6 DOFs per node)
    MeshGrid step = base;
    step.grid.field_data = field_data;
    step.grid.field_data.push_back({"time_s", 1, {t(k)}, {}});
    set_motion(step, u);
    step.grid.active_vectors = "displacement";
    const std::string name = vtk::numbered_name(stem, n, files, ".vtu");
    vtk::write_vtu(dir / name, step.grid, o.encoding);
    written.push_back(dir / name);
    entries.push_back({t(k), name});
  }
  written.push_back(dir / (stem + ".pvd"));
  vtk::write_pvd(written.back(), entries);
  return written;
}

}  // namespace wvbi::modal
