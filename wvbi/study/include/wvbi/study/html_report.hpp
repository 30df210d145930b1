#pragma once
// One self-contained HTML page: inline SVG figures, tables, text; no network, no JavaScript.
// The `report` stage fills it from a study's results; this file only knows HTML.

#include <string>
#include <vector>

namespace wvbi::study {

struct HtmlTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each row has header.size() cells
};

struct HtmlFigure {
  std::string id;       // element id, letters/digits/-
  std::string caption;  // plain text
  std::string svg;      // a whole SVG document (as gnuplot writes it)
};

struct HtmlSection {
  std::string title;
  std::vector<std::string> paragraphs;  // plain text (escaped)
  std::vector<HtmlFigure> figures;
  std::vector<HtmlTable> tables;
};

struct HtmlReport {
  std::string title;
  std::string subtitle;
  std::vector<HtmlSection> sections;
};

// The page. Throws std::invalid_argument for a table row of the wrong width, a figure whose
// text holds no <svg element or that carries a <script, or an id that is not [A-Za-z0-9-]+.
std::string render_html(const HtmlReport& report);

}  // namespace wvbi::study
