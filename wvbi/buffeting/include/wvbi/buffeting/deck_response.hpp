#pragma once
// The bridge's response to the deck wind in physical deck DOFs (p = UY, h = UZ, α = −RX): time
// histories at monitor nodes and statistics along the whole deck (paper Fig. 13 and 14).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "wvbi/buffeting/modal_integration.hpp"
#include "wvbi/buffeting/row_extremes.hpp"

namespace wvbi::modal {
struct ModalBasis;
}

namespace wvbi::buffeting {

// Rows 3i, 3i+1, 3i+2 = p, h, α of node i: (3 n) × m.
Eigen::MatrixXd deck_dof_shapes(const modal::ModalBasis& basis,
                                const std::vector<std::int64_t>& node_ids);

struct MonitorHistories {
  std::vector<std::int64_t> node_id;
  // (3 k) × nt, rows p, h, α per node: displacement (m, m, rad), velocity, acceleration.
  Eigen::MatrixXd displacement, velocity, acceleration;
};
MonitorHistories monitor_histories(const Eigen::MatrixXd& shapes3, const ModalResponse& r,
                                   const std::vector<std::int64_t>& node_ids);

// Statistics of each deck DOF over the samples [first, nt): rows as deck_dof_shapes.
struct Envelope {
  Eigen::VectorXd max, min, peak, mean, std, rms;  // peak = max |r|; rms² = mean² + std²
};
// Mean and standard deviation from the modal mean and covariance (exact, one m × m product);
// max and min by row_extremes (exact; float32-screened, on up to `threads` threads, the same
// bits for any thread count).
Envelope deck_envelope(const Eigen::MatrixXd& shapes3, const Eigen::MatrixXd& q,
                       Eigen::Index first, int threads = 1, RowExtremesStats* stats = nullptr);

}  // namespace wvbi::buffeting
