#pragma once
// The `vbi` stage's work (docs/vbi.md): reads the modal basis, the wind field, the deck
// coefficients, the road profiles and the vehicles, builds the scenario (deck wind in modal form
// by wvbi_buffeting, wind on each vehicle by wvbi_vehicle), runs the coupled solver and the risk
// ratios.

#include <filesystem>
#include <string>
#include <vector>

#include "wvbi/vbi/vbi_config.hpp"
#include "wvbi/vbi/vbi_h5.hpp"

namespace wvbi::vbi {

// The files behind the configuration's references (steps resolved by the caller).
struct VbiFiles {
  std::filesystem::path modes, wind, aero;   // wind, aero empty if not given
  std::vector<std::filesystem::path> lane_roads;  // one per lane, empty path: smooth road
  std::vector<std::filesystem::path> vehicles;    // one per vehicle
};

VbiOutput run_vbi(const VbiConfig& c, const VbiFiles& files);

}  // namespace wvbi::vbi
