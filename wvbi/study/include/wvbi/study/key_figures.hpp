#pragma once
// The key figures `wvbi regress` compares for each kind of study output (docs/study.md
// "Key figures"): read with each format's own reader, named "<task id>/<figure>", with per-figure
// tolerances chosen for what the figure is (counts exact, deterministic floating-point results
// tight, sums over long records a little looser for summation order across builds).

#include <string>
#include <vector>

#include "wvbi/study/regression.hpp"

namespace wvbi::study {

// Kinds with key figures: modal, wind, road, vbi, aggregate. `prefix` is the task id.
bool has_key_figures(const std::string& kind);
// Throws std::runtime_error naming the file for an unreadable output or an unknown kind.
std::vector<KeyFigure> key_figures(const std::string& kind, const std::string& output,
                                   const std::string& prefix);

// One table of key figures: `figure,value,unit,rel_tol,abs_tol` (17 significant digits).
std::string format_key_figures_csv(const std::vector<KeyFigure>& figures);

}  // namespace wvbi::study
