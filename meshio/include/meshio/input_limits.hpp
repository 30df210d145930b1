#pragma once
// Limits on what wvbi reads from users (issue 10, "hostile input"), and the one function that
// reads an input file whole. Each limit is far above any real input and far below what would
// hang or exhaust the machine; an input beyond one is refused with `file:line:col: error:` and
// the limit, never half-read.
#include <cstddef>
#include <string>

#include "meshio/diagnostics.hpp"

namespace wvbi::limits {

// A YAML configuration or pipeline file (the long bridge's pipelines are a few kB).
inline constexpr std::size_t config_file_bytes = 16u << 20;
// A model deck and each of its *INCLUDE files (the 1287-m reference bridge is 236 kB; a 10⁶-node
// deck is ~60 MB).
inline constexpr std::size_t deck_file_bytes = 1u << 30;
// A mode-shape or coefficient-table file (CSV, .frd, OpenFOAM histories).
inline constexpr std::size_t data_file_bytes = 1u << 30;
// YAML nesting (mappings and sequences inside each other); wvbi's deepest key is 3 levels.
inline constexpr std::size_t yaml_depth = 64;
// YAML nodes after alias expansion (a "billion laughs" alias bomb expands to 10⁹).
inline constexpr std::size_t yaml_nodes = 1'000'000;
// A mapping key (and so every name: steps, matrix variables) and a pipeline name.
inline constexpr std::size_t yaml_key_chars = 256;
// One YAML scalar (a path, a number, a name); inline tables are sequences, not one scalar.
inline constexpr std::size_t yaml_scalar_chars = 1u << 20;
// How much of a user's text an error message quotes.
inline constexpr std::size_t quoted_chars = 60;

// `text` cut to quoted_chars with "... (N characters)" when longer: for error messages.
std::string quote(const std::string& text);

// Whole numbers in configurations are limited to ±2^53: exactly representable as doubles (YAML
// numbers are read as doubles), so no conversion to a 64-bit integer can overflow or round.
inline constexpr double max_whole_number = 9007199254740992.0;

// A plain name: 1 to yaml_key_chars characters, each an ASCII letter, a digit or one of `extra`;
// if `identifier`, the first is a letter or '_'. A loop, not std::regex (libstdc++'s regex
// recurses once per character: a 40,000-character name overflowed the stack).
bool is_plain_name(const std::string& s, const char* extra, bool identifier);

}  // namespace wvbi::limits

namespace wvbi::meshio {

// Reads `path` whole. Only regular files (a FIFO, device, socket or directory is refused without
// blocking: the file is opened O_NONBLOCK and checked with fstat); at most `max_bytes` (checked
// before reading and again while reading, so a file that grows or lies about its size, such as
// /proc files, is still bounded). `what` names the file in errors ("configuration file",
// "model deck"). Throws SourceError at {path, 0, 0} naming the reason (strerror).
std::string read_input_file(const std::string& path, std::size_t max_bytes, const char* what);

// For readers that stream a file themselves: why `path` may not be read (not a regular file,
// larger than max_bytes, missing), or "" when it may. stat(2) only: never blocks on a FIFO.
std::string input_file_problem(const std::string& path, std::size_t max_bytes, const char* what);

}  // namespace wvbi::meshio
