#pragma once
// The beam mesh of a modal basis as VTK unstructured grids (meshio/vtu.hpp) for ParaView: the
// mode shapes (`wvbi export modes.h5 --vtu DIR`) and, for the response areas (buffeting, vbi),
// a displacement history u(t) = Σ_i φ_i q_i(t) as a .pvd time series. Layout of the files and
// what ParaView shows in docs/interop.md.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "meshio/vtu.hpp"
#include "modal/modal_basis.hpp"

namespace wvbi::modal {

struct VtuExportOptions {
  vtk::Encoding encoding = vtk::Encoding::ascii;
  // Node set to export (e.g. "DECK"): its nodes, and the elements with every node in it.
  // Empty: every node and element of the model.
  std::string node_set;
  // Or these nodes, in this order (e.g. a response's monitored nodes): exclusive with node_set.
  std::vector<std::int64_t> node_ids;
  // Histories: export the response's monitored nodes (the response areas fill node_ids).
  bool monitored = false;
  bool pvd = false;         // modes: also one file per mode and modes.pvd (a "time" per mode)
  std::size_t stride = 1;   // histories: every stride-th step
};

// The points (basis rows `rows`, in that order), beam elements as VTK_LINE (B31, B33) or
// VTK_QUADRATIC_EDGE (B32: its end, end, middle nodes), a VTK_VERTEX for every point on no
// exported element, and the point array `node_id`.
struct MeshGrid {
  vtk::Grid grid;
  std::vector<Eigen::Index> rows;  // basis node row of each point
};
// `node_ids` non-empty: those nodes instead of a set. Throws std::invalid_argument for an
// unknown node set (listing the known ones) or node.
MeshGrid mesh_grid(const ModalBasis& basis, const std::string& node_set,
                   const std::vector<std::int64_t>& node_ids = {});

// Point arrays `displacement` (UX UY UZ) and `rotation` (RX RY RZ) of the 6n-vector `u`
// (basis node order, 6 per node) at the mesh's points.
void set_motion(MeshGrid& mesh, const Eigen::Ref<const Eigen::RowVectorXd>& u,
                const std::string& prefix = "");

// DIR/modes.vtu: every mode as point arrays mode_NNN_displacement / mode_NNN_rotation, field
// data frequency_hz, omega_rad_s, mode (1-based). With options.pvd also DIR/mode_NNN.vtu
// (arrays displacement, rotation, the active vectors) and DIR/modes.pvd, whose timestep is the
// mode number. Returns the files written. Creates DIR.
std::vector<std::filesystem::path> export_modes_vtu(const ModalBasis& basis,
                                                    const std::filesystem::path& dir,
                                                    const VtuExportOptions& options);

// A response history: q is m × L (row i = modal coordinate of basis mode i, column k at time
// t[k]). Writes DIR/<stem>_NNNN.vtu for every options.stride-th step (displacement, rotation,
// field data time_s) and DIR/<stem>.pvd with the times. `field_data` is added to every file.
std::vector<std::filesystem::path> export_modal_history_vtu(
    const ModalBasis& basis, const Eigen::Ref<const Eigen::MatrixXd>& q, const Eigen::VectorXd& t,
    const std::filesystem::path& dir, const std::string& stem, const VtuExportOptions& options,
    const std::vector<vtk::Array>& field_data = {});

}  // namespace wvbi::modal
