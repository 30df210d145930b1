#include "wvbi/study/html_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "meshio/markup_escape.hpp"

namespace wvbi::study {

namespace {

// Every element id inside the SVG, and every reference to one (href="#id", url(#id)), gets the
// figure's id as a prefix: gnuplot names its canvas, plots and point symbols the same in every
// SVG, and ids must be unique in one HTML page (a reference would otherwise find another
// figure's element).
std::string prefix_ids(const std::string& svg, const std::string& prefix) {
  std::string out;
  out.reserve(svg.size() + svg.size() / 20);
  std::size_t i = 0;
  auto starts = [&](const char* token) { return svg.compare(i, std::char_traits<char>::length(token), token) == 0; };
  while (i < svg.size()) {
    if (starts(" id=\"") || starts(" id='")) {
      out.append(svg, i, 5);
      out += prefix + "-";
      i += 5;
    } else if (starts("href=\"#") || starts("href='#")) {
      out.append(svg, i, 7);
      out += prefix + "-";
      i += 7;
    } else if (starts("url(#")) {
      out.append(svg, i, 5);
      out += prefix + "-";
      i += 5;
    } else {
      out += svg[i++];
    }
  }
  return out;
}

// The <svg ...>...</svg> element of a standalone SVG document (its XML prolog and DOCTYPE are
// not allowed inside HTML), with its ids made unique in the page.
std::string inline_svg(const HtmlFigure& f) {
  const auto start = f.svg.find("<svg");
  const auto end = f.svg.rfind("</svg>");
  if (start == std::string::npos || end == std::string::npos || end < start)
    throw std::invalid_argument("report: figure '" + f.id + "' holds no <svg> element");
  std::string s = f.svg.substr(start, end + 6 - start);
  std::string lower = s;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("<script") != std::string::npos)
    throw std::invalid_argument("report: figure '" + f.id + "' carries a script");
  return prefix_ids(s, f.id);
}

void check_id(const std::string& id) {
  if (id.empty() || !std::all_of(id.begin(), id.end(), [](unsigned char c) {
        return std::isalnum(c) || c == '-';
      }))
    throw std::invalid_argument("report: figure id '" + id + "' is not [A-Za-z0-9-]+");
}

std::string table_html(const HtmlTable& t) {
  std::string h = "<table>\n";
  if (!t.caption.empty()) h += "<caption>" + escape_markup(t.caption) + "</caption>\n";
  h += "<thead><tr>";
  for (const auto& c : t.header) h += "<th>" + escape_markup(c) + "</th>";
  h += "</tr></thead>\n<tbody>\n";
  for (const auto& row : t.rows) {
    if (row.size() != t.header.size())
      throw std::invalid_argument(fmt::format("report: table '{}' has a row of {} cells for {} columns",
                                              t.caption, row.size(), t.header.size()));
    h += "<tr>";
    for (const auto& c : row) h += "<td>" + escape_markup(c) + "</td>";
    h += "</tr>\n";
  }
  return h + "</tbody></table>\n";
}

constexpr const char* kStyle = R"(
body { font-family: sans-serif; max-width: 1100px; margin: 2em auto; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; } h2 { border-bottom: 1px solid #ccc; margin-top: 2em; }
.subtitle { color: #555; margin-top: 0; }
figure { margin: 1.5em 0; } figure svg { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { font-size: 0.9em; color: #444; margin-top: 0.3em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
caption { text-align: left; font-weight: bold; margin-bottom: 0.3em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f3f3f3; } td { font-family: monospace; }
nav ul { columns: 2; }
)";

}  // namespace

std::string render_html(const HtmlReport& r) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<title>" + escape_markup(r.title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  h += "<h1>" + escape_markup(r.title) + "</h1>\n";
  if (!r.subtitle.empty()) h += "<p class=\"subtitle\">" + escape_markup(r.subtitle) + "</p>\n";
  h += "<nav><ul>\n";
  for (std::size_t i = 0; i < r.sections.size(); ++i)
    h += fmt::format("<li><a href=\"#s{}\">{}</a></li>\n", i + 1, escape_markup(r.sections[i].title));
  h += "</ul></nav>\n";
  for (std::size_t i = 0; i < r.sections.size(); ++i) {
    const auto& s = r.sections[i];
    h += fmt::format("<section id=\"s{}\">\n<h2>{}</h2>\n", i + 1, escape_markup(s.title));
    for (const auto& p : s.paragraphs) h += "<p>" + escape_markup(p) + "</p>\n";
    for (const auto& f : s.figures) {
      check_id(f.id);
      h += "<figure id=\"" + f.id + "\">\n" + inline_svg(f) + "\n<figcaption>" +
           escape_markup(f.caption) + "</figcaption>\n</figure>\n";
    }
    for (const auto& t : s.tables) h += table_html(t);
    h += "</section>\n";
  }
  return h + "</body>\n</html>\n";
}

}  // namespace wvbi::study
