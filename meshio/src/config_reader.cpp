#include "meshio/config_reader.hpp"

#include "meshio/input_limits.hpp"
#include "meshio/yaml_guard.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace wvbi::config {

namespace {

// The NodeOrigins in scope on this thread, innermost last. Thread-local because the pipeline
// engine and tests may load several pipelines at once on different threads.
thread_local std::vector<const NodeOrigins*> origins_in_scope;

bool contains(const YAML::Node& tree, const YAML::Node& n) {
  if (tree.is(n)) return true;
  if (tree.IsMap()) {
    for (const auto& kv : tree)
      if (contains(kv.first, n) || contains(kv.second, n)) return true;
  } else if (tree.IsSequence()) {
    for (const auto& item : tree)
      if (contains(item, n)) return true;
  }
  return false;
}

}  // namespace

void NodeOrigins::add(const YAML::Node& subtree, std::string file) {
  if (subtree.IsDefined()) roots_.emplace_back(subtree, std::move(file));
}

const std::string* NodeOrigins::file_of(const YAML::Node& n) const {
  for (const auto& [root, file] : roots_)
    if (contains(root, n)) return &file;
  return nullptr;
}

NodeOrigins::Scope::Scope(const NodeOrigins& origins) { origins_in_scope.push_back(&origins); }

NodeOrigins::Scope::~Scope() { origins_in_scope.pop_back(); }

SourceLocation location_of(const YAML::Node& n, const std::string& file) {
  const YAML::Mark m = n.Mark();
  if (m.is_null()) return {file, 0, 0};
  std::string where = file;
  if (n.IsDefined())
    for (auto it = origins_in_scope.rbegin(); it != origins_in_scope.rend(); ++it)
      if (const std::string* f = (*it)->file_of(n)) {
        where = *f;
        break;
      }
  return {where, static_cast<std::size_t>(m.line + 1), static_cast<std::size_t>(m.column + 1)};
}

YAML::Node load_yaml_file(const std::string& path) { return load_yaml_file_within(path, {}); }

ConfigReader::ConfigReader(YAML::Node node, std::string file, Diagnostics& diag,
                           std::string context)
    : node_(std::move(node)), file_(std::move(file)), diag_(diag), context_(std::move(context)) {
  if (node_.IsNull() || !node_.IsDefined()) {
    node_ = YAML::Node(YAML::NodeType::Map);
  } else if (!node_.IsMap()) {
    diag_.error(location_of(node_, file_),
                fmt::format("{}expected a mapping of 'key: value' entries",
                            context_.empty() ? "" : context_ + ": "));
    valid_ = false;
  }
}

bool ConfigReader::has(const std::string& key) const { return valid_ && node_[key].IsDefined(); }

SourceLocation ConfigReader::where(const std::string& key) const {
  if (!key.empty() && has(key)) return location_of(node_[key], file_);
  return location_of(node_, file_);
}

void ConfigReader::error(const std::string& key, const std::string& message) {
  const std::string prefix = context_.empty() ? "" : context_ + ": ";
  diag_.error(where(key), fmt::format("{}'{}': {}", prefix, key, message));
}

std::optional<YAML::Node> ConfigReader::get(const std::string& key, bool required) {
  used_.insert(key);
  if (!valid_) return std::nullopt;
  YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) {
    if (required) {
      const std::string prefix = context_.empty() ? "" : context_ + ": ";
      diag_.error(location_of(node_, file_), fmt::format("{}missing required key '{}'", prefix, key));
    }
    return std::nullopt;
  }
  return n;
}

YAML::Node ConfigReader::raw(const std::string& key) {
  return get(key, false).value_or(YAML::Node());
}

static std::string describe(const Range& r) {
  const bool lo = std::isfinite(r.min), hi = std::isfinite(r.max);
  if (lo && hi)
    return fmt::format("in {}{}, {}{}", r.min_exclusive ? "(" : "[", r.min, r.max,
                       r.max_exclusive ? ")" : "]");
  if (lo) return fmt::format("{} {}", r.min_exclusive ? ">" : ">=", r.min);
  if (hi) return fmt::format("{} {}", r.max_exclusive ? "<" : "<=", r.max);
  return "finite";
}

std::optional<double> ConfigReader::to_number(const std::string& key, const YAML::Node& n,
                                              Range r) {
  if (!n.IsScalar()) {
    error(key, "expected a number");
    return std::nullopt;
  }
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    error(key, fmt::format("expected a number, got '{}'", limits::quote(n.Scalar())));
    return std::nullopt;
  }
  const bool below = r.min_exclusive ? v <= r.min : v < r.min;
  const bool above = r.max_exclusive ? v >= r.max : v > r.max;
  if (!std::isfinite(v) || below || above) {
    error(key, fmt::format("value {} out of range: expected {}", limits::quote(n.Scalar()),
                           describe(r)));
    return std::nullopt;
  }
  return v;
}

double ConfigReader::number(const std::string& key, Range r) {
  const auto n = get(key, true);
  if (!n) return std::nan("");
  return to_number(key, *n, r).value_or(std::nan(""));
}

double ConfigReader::number(const std::string& key, double fallback, Range r) {
  const auto n = get(key, false);
  if (!n) return fallback;
  return to_number(key, *n, r).value_or(fallback);
}

std::optional<double> ConfigReader::optional_number(const std::string& key, Range r) {
  const auto n = get(key, false);
  if (!n) return std::nullopt;
  return to_number(key, *n, r);
}

std::optional<long long> ConfigReader::to_whole(const std::string& key, const YAML::Node& n, Range r) {
  const auto v = to_number(key, n, r);
  if (!v) return std::nullopt;
  if (std::floor(*v) != *v) {
    error(key, fmt::format("expected a whole number, got {}", *v));
    return std::nullopt;
  }
  // Beyond 2^53 a double no longer holds every whole number, and past 2^63 the conversion
  // to long long is undefined (it wrapped around).
  if (std::fabs(*v) > limits::max_whole_number) {
    error(key, fmt::format("whole number {} is beyond ±2^53 = ±{:.0f}", limits::quote(n.Scalar()),
                           limits::max_whole_number));
    return std::nullopt;
  }
  return static_cast<long long>(*v);
}

long long ConfigReader::integer(const std::string& key, Range r) {
  const auto n = get(key, true);
  if (!n) return 0;
  return to_whole(key, *n, r).value_or(0);
}

long long ConfigReader::integer(const std::string& key, long long fallback, Range r) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return integer(key, r);
}

bool ConfigReader::boolean(const std::string& key, bool fallback) {
  const auto n = get(key, false);
  if (!n) return fallback;
  try {
    return n->as<bool>();
  } catch (const YAML::Exception&) {
    error(key, fmt::format("expected true or false, got '{}'",
                           n->IsScalar() ? limits::quote(n->Scalar()) : "?"));
    return fallback;
  }
}

std::string ConfigReader::string(const std::string& key) {
  const auto n = get(key, true);
  if (!n) return "";
  if (!n->IsScalar()) {
    error(key, "expected a string");
    return "";
  }
  return n->Scalar();
}

std::string ConfigReader::string(const std::string& key, const std::string& fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return string(key);
}

static std::string join_quoted(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "'" : ", '") + x + "'";
  return s;
}

std::string ConfigReader::choice(const std::string& key, const std::vector<std::string>& choices) {
  const std::string v = string(key);
  if (v.empty() && !has(key)) return "";
  for (const auto& c : choices)
    if (c == v) return v;
  const std::string near = closest_match(v, choices);
  error(key, fmt::format("unknown value '{}': expected one of {}{}", limits::quote(v),
                         join_quoted(choices),
                         near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
  return "";
}

std::string ConfigReader::choice(const std::string& key, const std::vector<std::string>& choices,
                                 const std::string& fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return choice(key, choices);
}

std::vector<double> ConfigReader::numbers(const std::string& key, Range r) {
  const auto n = get(key, true);
  std::vector<double> out;
  if (!n) return out;
  if (!n->IsSequence()) {
    error(key, "expected a list of numbers, e.g. [1, 2, 3]");
    return out;
  }
  for (const auto& item : *n) {
    if (auto v = to_number(key, item, r)) out.push_back(*v);
  }
  return out;
}

std::vector<long long> ConfigReader::integers(const std::string& key, Range r) {
  const auto n = get(key, true);
  std::vector<long long> out;
  if (!n) return out;
  if (!n->IsSequence()) {
    error(key, "expected a list of whole numbers, e.g. [1, 2, 3]");
    return out;
  }
  for (const auto& item : *n)
    if (auto v = to_whole(key, item, r)) out.push_back(*v);
  return out;
}

ConfigReader ConfigReader::child(const std::string& key) {
  const auto n = get(key, false);
  const std::string ctx = context_.empty() ? key : context_ + "." + key;
  return ConfigReader(n ? *n : YAML::Node(YAML::NodeType::Map), file_, diag_, ctx);
}

void ConfigReader::finish() {
  if (!valid_) return;
  std::vector<std::string> known(used_.begin(), used_.end());
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (used_.count(k)) continue;
    const std::string near = closest_match(k, known);
    const std::string prefix = context_.empty() ? "" : context_ + ": ";
    diag_.error(location_of(kv.first, file_),
                fmt::format("{}unknown key '{}'{}", prefix, k,
                            near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near)));
  }
}

}  // namespace wvbi::config
