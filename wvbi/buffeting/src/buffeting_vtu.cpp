#include "wvbi/buffeting/buffeting_vtu.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace wvbi::buffeting {

std::vector<std::filesystem::path> export_response_vtu(const BuffetingResult& r,
                                                       const modal::ModalBasis& basis,
                                                       const std::filesystem::path& dir,
                                                       const modal::VtuExportOptions& options) {
  if (r.response != "dynamic" || r.t.size() == 0)
    throw std::invalid_argument(fmt::format(
        "the buffeting response is '{}': it has no time history to export", r.response));
  const Eigen::Index m = r.frequency_hz.size();
  if (m != static_cast<Eigen::Index>(basis.num_modes_stored()))
    throw std::invalid_argument(fmt::format(
        "the response was computed with {} modes, the modal basis holds {}: give the modes file "
        "the buffeting run used", m, basis.num_modes_stored()));
  // The file stores the frequencies of the modes it used: a different basis would silently give
  // a wrong shape, so it is refused.
  for (Eigen::Index i = 0; i < m; ++i) {
    const double a = r.frequency_hz(i), b = basis.frequency_hz(i);
    if (std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(b)))
      throw std::invalid_argument(fmt::format(
          "mode {} of the response is at {:.9g} Hz, of the modal basis at {:.9g} Hz: give the "
          "modes file the buffeting run used", i + 1, a, b));
  }
  modal::VtuExportOptions o = options;
  if (o.monitored) {
    if (r.monitor.node_id.empty())
      throw std::invalid_argument("the buffeting response monitors no node (monitor: {nodes: [...]})");
    o.node_ids = r.monitor.node_id;
  }
  return modal::export_modal_history_vtu(basis, r.modal.q, r.t, dir, "response", o,
                                         {{"beta_deg", 1, {r.beta_deg}, {}}});
}

}  // namespace wvbi::buffeting
