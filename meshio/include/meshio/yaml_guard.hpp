#pragma once
// Loading YAML that a user (or an attacker) wrote, within bounds (issue 10, "hostile YAML").
// yaml-cpp itself accepts duplicate keys (the first silently wins), recurses once per nesting
// level, shares aliased nodes so that a "billion laughs" bomb loads instantly and explodes only
// when walked, and reports NUL bytes and tab indentation with messages that do not say what is
// wrong. Every YAML file and string wvbi reads from a user goes through load_yaml_text(), which
//   1. scans the text without recursion: NUL bytes, tabs in indentation, nesting deeper than
//      limits::yaml_depth, keys longer than limits::yaml_key_chars;
//   2. parses it with yaml-cpp;
//   3. walks the node graph iteratively, following aliases, and stops past limits::yaml_nodes
//      expanded nodes (alias bombs, alias cycles); in the same walk it reports duplicate keys,
//      over-long keys and scalars.
// Each problem is a SourceError at `file:line:col` that says what is wrong and the limit.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

#include "meshio/input_limits.hpp"

namespace wvbi::config {

// The bounds of one load. The defaults are for files users write; files wvbi writes itself and
// reads back (the lock file of a 100,000-task sweep) get larger ones.
struct YamlBounds {
  std::size_t file_bytes = limits::config_file_bytes;
  std::size_t nodes = limits::yaml_nodes;
  static YamlBounds generated() { return {limits::data_file_bytes, 200'000'000}; }
};

// Parses `text` (read from `file`, named in errors) within `bounds`.
YAML::Node load_yaml_text(const std::string& text, const std::string& file,
                          const YamlBounds& bounds = {});
// Reads `path` (meshio::read_input_file: regular files only, at most bounds.file_bytes) and
// parses it within `bounds`. config::load_yaml_file(path) is this with the default bounds.
YAML::Node load_yaml_file_within(const std::string& path, const YamlBounds& bounds);

}  // namespace wvbi::config
