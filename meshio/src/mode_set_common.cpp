#include "mode_set_common.hpp"

#include "meshio/input_limits.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace wvbi::meshio::modes {

std::string load_text(const std::string& path) {
  return read_input_file(path, limits::data_file_bytes, "mode file");
}

ModeSet assemble(std::vector<RawMode>& modes, std::array<bool, 6> has_dof,
                 const std::string& source) {
  if (modes.empty()) throw SourceError(SourceLocation{source, 0, 0}, "no mode shapes found");
  ModeSet set;
  set.source = source;
  set.has_dof = has_dof;
  set.node_ids = modes.front().ids;
  const std::size_t n = set.node_ids.size();
  // Row of each id, through a sorted copy (ids need not be sorted or dense).
  std::vector<std::pair<std::int64_t, std::size_t>> rows(n);
  for (std::size_t i = 0; i < n; ++i) rows[i] = {set.node_ids[i], i};
  std::sort(rows.begin(), rows.end());
  for (std::size_t i = 1; i < n; ++i)
    if (rows[i].first == rows[i - 1].first)
      throw SourceError(modes.front().where, "mode 1 gives node " + std::to_string(rows[i].first) +
                                                 " twice");
  set.frequency_hz.resize(static_cast<Eigen::Index>(modes.size()));
  set.shapes.reserve(modes.size());
  std::vector<char> seen(n);
  for (std::size_t m = 0; m < modes.size(); ++m) {
    const RawMode& mode = modes[m];
    const std::string label = "mode " + std::to_string(m + 1);
    if (mode.ids.size() != n)
      throw SourceError(mode.where, label + " gives " + std::to_string(mode.ids.size()) +
                                        " nodes, mode 1 gave " + std::to_string(n));
    Eigen::MatrixXd shape(static_cast<Eigen::Index>(n), 6);
    std::fill(seen.begin(), seen.end(), 0);
    for (std::size_t k = 0; k < n; ++k) {
      const std::int64_t id = mode.ids[k];
      const auto it = std::lower_bound(rows.begin(), rows.end(), std::pair<std::int64_t, std::size_t>{id, 0});
      if (it == rows.end() || it->first != id)
        throw SourceError(mode.where, label + " gives node " + std::to_string(id) +
                                          ", which mode 1 does not");
      if (seen[it->second]++)
        throw SourceError(mode.where, label + " gives node " + std::to_string(id) + " twice");
      for (int d = 0; d < 6; ++d)
        shape(static_cast<Eigen::Index>(it->second), d) = mode.values[k][static_cast<std::size_t>(d)];
    }
    set.frequency_hz[static_cast<Eigen::Index>(m)] = mode.frequency_hz;
    set.shapes.push_back(std::move(shape));
  }
  return set;
}

}  // namespace wvbi::meshio::modes
