#pragma once
// Typed, validating access to one YAML mapping of a config or pipeline file. Every problem is
// recorded as `file:line:col: error: ...` in a Diagnostics (all errors, not just the first);
// finish() reports keys that were never read, with a "did you mean" suggestion.
//
// Units live in key names (`_hz`, `_m`, `_s`, `_mps`, `_deg`, `_kmh`) so a file says what it means.

#include <yaml-cpp/yaml.h>

#include <limits>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "meshio/diagnostics.hpp"

namespace wvbi::config {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
};

inline Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }

class ConfigReader {
 public:
  // `node` must be a mapping (otherwise an error is recorded and every accessor returns empty).
  // `context` names the block in messages, e.g. "step 'wind'".
  ConfigReader(YAML::Node node, std::string file, Diagnostics& diag, std::string context = "");

  bool has(const std::string& key) const;
  SourceLocation where(const std::string& key = "") const;  // of the key, or of the mapping
  const std::string& file() const { return file_; }
  Diagnostics& diagnostics() { return diag_; }
  YAML::Node raw(const std::string& key);  // marks the key as used

  // Required values record "missing key" when absent; optional ones return the fallback.
  double number(const std::string& key, Range r = {});
  double number(const std::string& key, double fallback, Range r = {});
  std::optional<double> optional_number(const std::string& key, Range r = {});
  long long integer(const std::string& key, Range r = {});
  long long integer(const std::string& key, long long fallback, Range r = {});
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  // One of `choices` (case-sensitive); a wrong value gets "expected one of ..., did you mean".
  std::string choice(const std::string& key, const std::vector<std::string>& choices);
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback);
  // The same for an enum: `names` lists each spelling with its value (the one table both the
  // parser and the canonical form use). Required: nothing if missing or unknown (error
  // recorded). With a fallback: the fallback when absent, or (error recorded) when unknown.
  template <class E>
    requires std::is_enum_v<E>
  std::optional<E> choice(const std::string& key, const std::vector<std::pair<std::string, E>>& names);
  template <class E>
    requires std::is_enum_v<E>
  E choice(const std::string& key, const std::vector<std::pair<std::string, E>>& names, E fallback);
  std::vector<double> numbers(const std::string& key, Range r = {});  // a YAML sequence
  std::vector<long long> integers(const std::string& key, Range r = {});  // of whole numbers, e.g. node ids
  // A nested mapping; absent -> a reader over an empty mapping (has() false everywhere).
  ConfigReader child(const std::string& key);

  // Records an error for every key of the mapping that no accessor asked for.
  void finish();

  void error(const std::string& key, const std::string& message);

 private:
  std::optional<YAML::Node> get(const std::string& key, bool required);
  std::optional<double> to_number(const std::string& key, const YAML::Node& n, Range r);
  std::optional<long long> to_whole(const std::string& key, const YAML::Node& n, Range r);

  YAML::Node node_;
  std::string file_;
  Diagnostics& diag_;
  std::string context_;
  std::set<std::string> used_;
  bool valid_ = true;
};

// YAML marks carry a line and a column but no file name. A mapping assembled from several files
// (a pipeline step's own keys plus defaults from an included fragment) records here which
// subtrees were written in another file. While a Scope is alive, location_of() on that thread
// names the recorded file instead of the one it is given, so every reader and stage reports
// `fragment.yaml:LINE:COL` for text that is in the fragment without knowing about fragments.
class NodeOrigins {
 public:
  // `subtree` and every node under it (map keys included) were written in `file`.
  void add(const YAML::Node& subtree, std::string file);
  const std::string* file_of(const YAML::Node& n) const;  // nullptr: not recorded here
  bool empty() const { return roots_.empty(); }

  // Scopes nest; the innermost that knows a node wins. Not shared between threads.
  class Scope {
   public:
    explicit Scope(const NodeOrigins& origins);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
  };

 private:
  std::vector<std::pair<YAML::Node, std::string>> roots_;
};

// Location of a YAML node in `file` (yaml-cpp marks are 0-based; ours are 1-based), or in the
// file a NodeOrigins in scope records for it.
SourceLocation location_of(const YAML::Node& n, const std::string& file);

// Loads a YAML file; a syntax error becomes a SourceError with the file:line:col of the problem.
YAML::Node load_yaml_file(const std::string& path);

// The spelling of `value` in `names` (for canonical forms and messages).
template <class E>
const std::string& name_of(const std::vector<std::pair<std::string, E>>& names, E value) {
  for (const auto& [n, v] : names)
    if (v == value) return n;
  static const std::string unknown = "?";
  return unknown;
}

template <class E>
  requires std::is_enum_v<E>
std::optional<E> ConfigReader::choice(const std::string& key,
                                      const std::vector<std::pair<std::string, E>>& names) {
  std::vector<std::string> spellings;
  for (const auto& [n, v] : names) spellings.push_back(n);
  const std::string s = choice(key, spellings);
  for (const auto& [n, v] : names)
    if (n == s) return v;
  return std::nullopt;
}

template <class E>
  requires std::is_enum_v<E>
E ConfigReader::choice(const std::string& key, const std::vector<std::pair<std::string, E>>& names,
                       E fallback) {
  if (!has(key)) {
    (void)raw(key);  // marks it as read
    return fallback;
  }
  return choice(key, names).value_or(fallback);
}

}  // namespace wvbi::config
