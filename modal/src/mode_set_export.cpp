#include "modal/mode_set_export.hpp"

namespace wvbi::modal {

meshio::ModeSet to_mode_set(const ModalBasis& b, const std::string& source) {
  meshio::ModeSet s;
  s.node_ids = b.node_ids;
  s.frequency_hz = b.frequency_hz;
  s.has_dof.fill(true);
  s.source = source;
  const auto n = static_cast<Eigen::Index>(b.num_nodes());
  s.shapes.reserve(b.num_modes_stored());
  for (Eigen::Index i = 0; i < b.shapes.rows(); ++i) {
    // Row i of the (m, n, 6) C-order shapes is node-major: 6 consecutive DOFs per node.
    Eigen::MatrixXd phi(n, 6);
    for (Eigen::Index r = 0; r < n; ++r)
      for (Eigen::Index d = 0; d < 6; ++d) phi(r, d) = b.shapes(i, 6 * r + d);
    s.shapes.push_back(std::move(phi));
  }
  return s;
}

}  // namespace wvbi::modal
