#include "wvbi/vbi/vbi_vtu.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace wvbi::vbi {

std::vector<std::filesystem::path> export_run_vtu(const VbiOutput& out,
                                                  const modal::ModalBasis& basis,
                                                  const std::filesystem::path& dir,
                                                  const modal::VtuExportOptions& options) {
  const RunResult& run = out.run;
  if (run.q_b.cols() != static_cast<Eigen::Index>(basis.num_modes_stored()))
    throw std::invalid_argument(fmt::format(
        "the vbi run has {} bridge modal coordinates, the modal basis {} modes: give the modes "
        "file the run used", run.q_b.cols(), basis.num_modes_stored()));
  // The file holds q as steps x m; the exporter wants m x steps.
  const Eigen::MatrixXd q = run.q_b.transpose();
  modal::VtuExportOptions o = options;
  if (o.monitored) {
    if (out.monitor_node_ids.empty())
      throw std::invalid_argument("the vbi run monitors no bridge node (monitor_nodes: [...])");
    o.node_ids = out.monitor_node_ids;
  }
  return modal::export_modal_history_vtu(basis, q, run.t_s, dir, "bridge", o,
                                         {{"dt_s", 1, {run.dt_s}, {}}});
}

}  // namespace wvbi::vbi
