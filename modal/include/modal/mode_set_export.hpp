#pragma once
// The modal basis as a format-neutral meshio::ModeSet, so that it can be written in the formats
// the importers read (the CSV layout `mode,frequency_hz,node,ux,...,rz`: `wvbi export modes.h5
// --csv FILE`, read back by meshio::read_csv_modes).

#include "meshio/mode_set.hpp"
#include "modal/modal_basis.hpp"

namespace wvbi::modal {

// Every mode, every node (model order), all six DOFs (has_dof all true). `source` names the file.
meshio::ModeSet to_mode_set(const ModalBasis& basis, const std::string& source = "");

}  // namespace wvbi::modal
