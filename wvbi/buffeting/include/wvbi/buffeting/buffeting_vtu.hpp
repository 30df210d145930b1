#pragma once
// A buffeting response as a ParaView time series (docs/interop.md): the bridge displacement
// u(t) = Σ_i φ_i q_i(t) at every node of the modal basis (or of one node set, e.g. the deck),
// from the modal coordinates the response file stores and the mode shapes of the basis it was
// computed with.

#include <filesystem>
#include <vector>

#include "modal/modal_basis.hpp"
#include "modal/vtu_export.hpp"
#include "wvbi/buffeting/buffeting_h5.hpp"

namespace wvbi::buffeting {

// Writes DIR/response_NNNN.vtu and DIR/response.pvd. Throws std::invalid_argument if the
// response has no time history (quasi-static) or if its modes are not those of `basis` (same
// count and frequencies to 1e-9 relative).
std::vector<std::filesystem::path> export_response_vtu(const BuffetingResult& r,
                                                       const modal::ModalBasis& basis,
                                                       const std::filesystem::path& dir,
                                                       const modal::VtuExportOptions& options);

}  // namespace wvbi::buffeting
