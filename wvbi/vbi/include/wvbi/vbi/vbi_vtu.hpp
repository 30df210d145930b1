#pragma once
// A vbi run as ParaView time series (docs/interop.md): the bridge displacement
// u(t) = Σ_i φ_i q_i(t) at every node of the modal basis (or of one node set), with each vehicle's
// reference-point x and risk ratios at that step as field data.

#include <filesystem>
#include <vector>

#include "modal/modal_basis.hpp"
#include "modal/vtu_export.hpp"
#include "wvbi/vbi/vbi_h5.hpp"

namespace wvbi::vbi {

// Writes DIR/bridge_NNNN.vtu + DIR/bridge.pvd. Throws std::invalid_argument if the run's modal
// coordinates do not match the basis (the vbi file stores no frequencies: the count is checked).
std::vector<std::filesystem::path> export_run_vtu(const VbiOutput& run,
                                                  const modal::ModalBasis& basis,
                                                  const std::filesystem::path& dir,
                                                  const modal::VtuExportOptions& options);

}  // namespace wvbi::vbi
