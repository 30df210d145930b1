#pragma once
// `wvbi aero --plot`: the tables and their fitted curves as SVG (gnuplot, meshio/gnuplot.hpp).

#include <string>
#include <vector>

#include "wvbi/aero/aero_model.hpp"

namespace wvbi::aero {

// Writes PREFIX_CD.svg, PREFIX_CL.svg, PREFIX_CM.svg: for every section its table points (with
// ± spread bars as a band where the source gave one), its fitted curve, and α_s marked; and
// PREFIX_slopes.svg with the fitted slopes dC/dα per radian. Returns the paths written.
std::vector<std::string> write_aero_plots(const AeroModel& model, const std::string& prefix);
// The names write_aero_plots(model, prefix) writes.
std::vector<std::string> aero_plot_paths(const std::string& prefix);

}  // namespace wvbi::aero
