// Mode shapes as CSV (docs/formats.md, "Mode shapes as CSV"):
//   mode,frequency_hz,node,ux,uy,uz,rx,ry,rz      (or without rx,ry,rz: translations only)
//   1,0.8123,1,0,0,0,0,0,0
// one row per (mode, node); rows of a mode together; every mode lists the same nodes; the
// frequency repeats on each row of its mode. Blank lines and lines starting with '#' are skipped.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string_view>

#include "inp_lexer.hpp"  // parse_double, parse_int, upper
#include "meshio/atomic_file.hpp"
#include "meshio/mode_set.hpp"
#include "mode_set_common.hpp"

namespace wvbi::meshio {

namespace {

const char* const full_header[] = {"mode", "frequency_hz", "node", "ux", "uy",
                                   "uz",   "rx",           "ry",   "rz"};

struct Cell {
  std::string_view text;
  std::size_t column;
};

void split_csv(std::string_view line, std::vector<Cell>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t a = start, b = end;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t')) --b;
    out.push_back({line.substr(a, b - a), a + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

}  // namespace

ModeSet parse_csv_modes(const std::string& text, const std::string& path) {
  std::vector<Cell> cells;
  std::vector<modes::RawMode> modes;
  std::size_t columns = 0;
  std::int64_t mode_number = 0;
  std::size_t pos = 0, line_no = 0;
  auto fail = [&](std::size_t col, const std::string& msg) -> void {
    throw SourceError(SourceLocation{path, line_no, col}, msg);
  };
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line(text.data() + pos, (nl == std::string::npos ? text.size() : nl) - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    std::size_t first = 0;
    while (first < line.size() && (line[first] == ' ' || line[first] == '\t')) ++first;
    if (first == line.size() || line[first] == '#') continue;
    split_csv(line, cells);
    if (columns == 0) {  // the header
      if (cells.size() != 9 && cells.size() != 6)
        fail(1, "expected the header 'mode,frequency_hz,node,ux,uy,uz,rx,ry,rz' (or without "
                "rx,ry,rz), got " + std::to_string(cells.size()) + " columns");
      for (std::size_t c = 0; c < cells.size(); ++c) {
        std::string name(cells[c].text);
        for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        if (name != full_header[c])
          fail(cells[c].column, "expected column '" + std::string(full_header[c]) + "', got '" +
                                    std::string(cells[c].text) + "'");
      }
      columns = cells.size();
      continue;
    }
    if (cells.size() != columns)
      fail(cells.size() > columns ? cells[columns].column : line.size() + 1,
           "expected " + std::to_string(columns) + " values, got " + std::to_string(cells.size()));
    std::int64_t m = 0, node = 0;
    if (!inp::parse_int(cells[0].text, m) || m <= 0)
      fail(cells[0].column, "expected the mode number (a positive integer), got '" +
                                std::string(cells[0].text) + "'");
    double f = 0;
    if (!inp::parse_double(cells[1].text, f) || !(f >= 0))
      fail(cells[1].column, "expected frequency_hz (a number >= 0), got '" +
                                std::string(cells[1].text) + "'");
    if (!inp::parse_int(cells[2].text, node))
      fail(cells[2].column, "expected the node id (an integer), got '" +
                                std::string(cells[2].text) + "'");
    if (m != mode_number) {
      if (m < mode_number)
        fail(cells[0].column, "mode " + std::to_string(m) + " after mode " +
                                  std::to_string(mode_number) + ": the rows of a mode must be "
                                  "together, modes in increasing order");
      mode_number = m;
      modes::RawMode raw;
      raw.frequency_hz = f;
      raw.where = {path, line_no, cells[0].column};
      modes.push_back(std::move(raw));
    } else if (f != modes.back().frequency_hz) {
      fail(cells[1].column, "frequency_hz differs within mode " + std::to_string(m) + " (" +
                                std::string(cells[1].text) + ")");
    }
    std::array<double, 6> v{};
    for (std::size_t c = 3; c < columns; ++c)
      if (!inp::parse_double(cells[c].text, v[c - 3]))
        fail(cells[c].column, "expected " + std::string(full_header[c]) + " (a number), got '" +
                                  std::string(cells[c].text) + "'");
    modes.back().ids.push_back(node);
    modes.back().values.push_back(v);
  }
  if (columns == 0) throw SourceError(SourceLocation{path, 0, 0}, "empty file: no CSV header");
  std::array<bool, 6> has{true, true, true, columns == 9, columns == 9, columns == 9};
  return modes::assemble(modes, has, path);
}

ModeSet read_csv_modes(const std::string& path) {
  return parse_csv_modes(modes::load_text(path), path);
}

std::string format_csv_modes(const ModeSet& modes) {
  const bool rotations = modes.has_dof[3] || modes.has_dof[4] || modes.has_dof[5];
  const std::size_t columns = rotations ? 9 : 6;
  std::string out;
  for (std::size_t c = 0; c < columns; ++c) out += (c ? "," : "") + std::string(full_header[c]);
  out += '\n';
  char buf[64];
  for (std::size_t m = 0; m < modes.num_modes(); ++m) {
    const Eigen::MatrixXd& s = modes.shapes[m];
    std::string freq;
    std::snprintf(buf, sizeof buf, "%.17g", modes.frequency_hz[static_cast<Eigen::Index>(m)]);
    freq = buf;
    for (std::size_t n = 0; n < modes.num_nodes(); ++n) {
      out += std::to_string(m + 1) + ',' + freq + ',' + std::to_string(modes.node_ids[n]);
      for (std::size_t d = 0; d + 3 < columns; ++d) {
        std::snprintf(buf, sizeof buf, ",%.17g", s(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(d)));
        out += buf;
      }
      out += '\n';
    }
  }
  return out;
}

void write_csv_modes(const ModeSet& modes, const std::string& path) {
  const std::string text = format_csv_modes(modes);
  write_file_atomically(path, text);
}

}  // namespace wvbi::meshio
