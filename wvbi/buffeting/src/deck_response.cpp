// Physical deck response from the modal coordinates (see deck_response.hpp).
#include "wvbi/buffeting/deck_response.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>

#include "modal/modal_basis.hpp"

namespace wvbi::buffeting {

Eigen::MatrixXd deck_dof_shapes(const modal::ModalBasis& basis,
                                const std::vector<std::int64_t>& node_ids) {
  std::map<std::int64_t, Eigen::Index> index_of;
  for (std::size_t i = 0; i < basis.node_ids.size(); ++i)
    index_of[basis.node_ids[i]] = static_cast<Eigen::Index>(i);
  const auto m = static_cast<Eigen::Index>(basis.num_modes_stored());
  Eigen::MatrixXd S(3 * static_cast<Eigen::Index>(node_ids.size()), m);
  for (std::size_t k = 0; k < node_ids.size(); ++k) {
    const auto it = index_of.find(node_ids[k]);
    if (it == index_of.end())
      throw std::invalid_argument(
          fmt::format("node {} is not a node of the modal basis", node_ids[k]));
    const Eigen::Index c = 6 * it->second, r = 3 * static_cast<Eigen::Index>(k);
    S.row(r) = basis.shapes.col(c + 1).transpose();       // p = UY
    S.row(r + 1) = basis.shapes.col(c + 2).transpose();   // h = UZ
    S.row(r + 2) = -basis.shapes.col(c + 3).transpose();  // α = −RX
  }
  return S;
}

MonitorHistories monitor_histories(const Eigen::MatrixXd& shapes3, const ModalResponse& r,
                                   const std::vector<std::int64_t>& node_ids) {
  MonitorHistories h;
  h.node_id = node_ids;
  h.displacement.noalias() = shapes3 * r.q;
  h.velocity.noalias() = shapes3 * r.qd;
  h.acceleration.noalias() = shapes3 * r.qdd;
  return h;
}

Envelope deck_envelope(const Eigen::MatrixXd& shapes3, const Eigen::MatrixXd& q,
                       Eigen::Index first, int threads, RowExtremesStats* stats) {
  const Eigen::Index nt = q.cols(), m = q.rows();
  if (first < 0 || first >= nt)
    throw std::invalid_argument(fmt::format(
        "statistics window starts at sample {} but the record has {} samples", first, nt));
  const Eigen::Index count = nt - first;
  const Eigen::VectorXd qmean = q.middleCols(first, count).rowwise().mean();
  Envelope e;
  // The centred modal covariance, block by block in time order (no buffer of the record's size).
  // The block length is that of the earlier combined loop (its sums, hence the std, unchanged).
  const Eigen::Index kBlock =
      std::clamp<Eigen::Index>(262144 / std::max<Eigen::Index>(shapes3.rows(), 1), 64, 2048);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(m, m), centred(m, kBlock);
  for (Eigen::Index k0 = first; k0 < nt; k0 += kBlock) {
    const Eigen::Index nb = std::min(kBlock, nt - k0);
    centred.leftCols(nb) = q.middleCols(k0, nb).colwise() - qmean;
    cov.noalias() += centred.leftCols(nb) * centred.leftCols(nb).transpose();
  }
  cov /= static_cast<double>(count);
  // The physical extremes: the only part that needs the physical histories.
  row_extremes(shapes3, q, first, threads, e.max, e.min, stats);
  e.mean = shapes3 * qmean;
  e.std = ((shapes3 * cov).cwiseProduct(shapes3)).rowwise().sum().cwiseMax(0.0).cwiseSqrt();
  e.rms = (e.mean.array().square() + e.std.array().square()).sqrt().matrix();
  e.peak = e.max.cwiseAbs().cwiseMax(e.min.cwiseAbs());
  return e;
}

}  // namespace wvbi::buffeting
