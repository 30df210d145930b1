#include "meshio/gnuplot.hpp"

#include "meshio/atomic_file.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wvbi::plot {

namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c;
  }
  return q + "\"";
}

void check(const Series& s) {
  if (s.x.size() != s.y.size())
    throw std::runtime_error(fmt::format("plot: series '{}' has {} x values but {} y values",
                                         s.title, s.x.size(), s.y.size()));
  const bool band = !s.y_low.empty() || !s.y_high.empty();
  if (band && (s.y_low.size() != s.x.size() || s.y_high.size() != s.x.size()))
    throw std::runtime_error(fmt::format("plot: series '{}': band bounds need one value per x",
                                         s.title));
}

// One inline data block per series: x y [low high], non-finite rows dropped.
std::string data_block(const Series& s, std::size_t index, std::size_t& kept) {
  std::string d = fmt::format("$D{} << EOD\n", index);
  const bool band = !s.y_low.empty();
  kept = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    if (band && (!std::isfinite(s.y_low[i]) || !std::isfinite(s.y_high[i]))) continue;
    d += fmt::format("{:.9g} {:.9g}", s.x[i], s.y[i]);
    if (band) d += fmt::format(" {:.9g} {:.9g}", s.y_low[i], s.y_high[i]);
    d += '\n';
    ++kept;
  }
  return d + "EOD\n";
}

std::string script(const Figure& f, const std::string& out) {
  std::string g;
  g += fmt::format("set terminal svg size {},{} dynamic enhanced font 'sans,11' background rgb 'white'\n",
                   f.width_px, f.height_px);
  g += "set output " + quoted(out) + "\n";
  g += "set encoding utf8\nset grid lc rgb '#dddddd'\nset key top right noopaque\n";
  if (!f.title.empty()) g += "set title " + quoted(f.title) + " noenhanced\n";
  if (!f.xlabel.empty()) g += "set xlabel " + quoted(f.xlabel) + " noenhanced\n";
  if (!f.ylabel.empty()) g += "set ylabel " + quoted(f.ylabel) + " noenhanced\n";
  if (f.logx) g += "set logscale x\n";
  if (f.logy) g += "set logscale y\n";
  if (f.xrange) g += fmt::format("set xrange [{:.9g}:{:.9g}]\n", f.xrange->first, f.xrange->second);
  if (f.yrange) g += fmt::format("set yrange [{:.9g}:{:.9g}]\n", f.yrange->first, f.yrange->second);
  std::vector<std::string> bands, lines;
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    const Series& s = f.series[i];
    std::size_t kept = 0;
    g += data_block(s, i, kept);
    if (kept == 0)
      throw std::runtime_error(fmt::format("plot '{}': series '{}' has no finite point", f.title,
                                           s.title));
    // A band and its line share one colour: gnuplot would give each plot element its own.
    static constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                               "#9467bd", "#8c564b", "#e377c2", "#17becf"};
    const std::string colour = " lc rgb " + quoted(s.colour.empty() ? kPalette[i % 8] : s.colour);
    if (!s.y_low.empty())
      bands.push_back(fmt::format("$D{} using 1:3:4 with filledcurves fs transparent solid 0.25 "
                                  "noborder{} notitle", i, colour));
    const char* style = s.style == Series::Style::Points       ? "points pt 7 ps 0.5"
                        : s.style == Series::Style::LinesPoints ? "linespoints pt 7 ps 0.5"
                                                                : "lines";
    lines.push_back(fmt::format("$D{} using 1:2 with {} lw 1.5{}{} {}", i, style, colour,
                                s.dashed ? " dt 2" : "",
                                s.title.empty() ? "notitle" : "title " + quoted(s.title) + " noenhanced"));
  }
  if (lines.empty()) throw std::runtime_error(fmt::format("plot '{}': no series", f.title));
  g += "plot ";
  bool first = true;
  for (const auto* group : {&bands, &lines})
    for (const auto& p : *group) {
      g += (first ? "" : ", \\\n     ") + p;
      first = false;
    }
  return g + "\nunset output\n";
}

}  // namespace

std::string render_svg(const Figure& figure) {
  for (const auto& s : figure.series) check(s);
  namespace fs = std::filesystem;
  char tmpl[] = "/tmp/wvbi-plot-XXXXXX";
  const int fd = mkstemp(tmpl);
  if (fd < 0) throw std::runtime_error("plot: cannot create a temporary file in /tmp");
  close(fd);
  const std::string out = tmpl, err = out + ".err";
  const std::string text = script(figure, out);
  std::FILE* p = popen(("gnuplot >/dev/null 2>" + err).c_str(), "w");
  if (!p) {
    fs::remove(out);
    fs::remove(err);
    throw std::runtime_error("plot: cannot start gnuplot (install the Debian package gnuplot-nox)");
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), p) == text.size();
  const int status = pclose(p);
  std::ifstream is(out);
  std::stringstream svg;
  svg << is.rdbuf();
  std::ifstream es(err);
  std::stringstream messages;
  messages << es.rdbuf();
  fs::remove(out);
  fs::remove(err);
  if (!written || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const bool missing = WIFEXITED(status) && WEXITSTATUS(status) == 127;
    throw std::runtime_error(missing ? "plot: gnuplot not found (install the Debian package gnuplot-nox)"
                                     : fmt::format("plot '{}': gnuplot failed: {}", figure.title,
                                                   messages.str().substr(0, 2000)));
  }
  std::string s = svg.str();
  if (s.find("<svg") == std::string::npos)
    throw std::runtime_error(fmt::format("plot '{}': gnuplot wrote no SVG", figure.title));
  return s;
}

void write_svg(const Figure& figure, const std::string& path) {
  const std::string svg = render_svg(figure);
  AtomicFile out(path);
  out.write(svg);
  out.commit();
}

}  // namespace wvbi::plot
