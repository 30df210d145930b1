#pragma once
// Line plots rendered by gnuplot (a Debian package, run as a child process) into standalone SVG
// text: the one plotting path of wvbi (`wvbi aero --plot`, `wvbi vehicle-wind`, the HTML
// report). Data travel inline in the script, so no temporary data files are left behind.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wvbi::plot {

struct Series {
  std::string title;            // legend entry ("" = none)
  std::vector<double> x, y;
  // Optional band drawn behind the line (e.g. mean ± σ): both empty, or both of x's size.
  std::vector<double> y_low, y_high;
  enum class Style { Lines, Points, LinesPoints } style = Style::Lines;
  std::string colour;           // "#rrggbb" ("" = the next colour of a fixed 8-colour palette)
  bool dashed = false;
};

struct Figure {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool logx = false, logy = false;
  std::optional<std::pair<double, double>> xrange, yrange;
  int width_px = 720, height_px = 420;
};

// The figure as SVG text. Throws std::runtime_error naming the reason if gnuplot is missing,
// fails, or a series is malformed (sizes differ, no point finite). Non-finite points are left
// out of the plot (gnuplot would stop at them), never drawn as zeros.
std::string render_svg(const Figure& figure);

// Writes render_svg(figure) to `path` (published atomically).
void write_svg(const Figure& figure, const std::string& path);

}  // namespace wvbi::plot
