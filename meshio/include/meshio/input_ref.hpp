#pragma once
// `KEY: {from: FILE_OR_STEP}`: a stage parameter that names another stage's output, either a
// file (relative to the configuration's folder) or a pipeline step whose output the engine
// supplies (`--input STEP=FILE` stand-alone). One parser for every stage that reads others.

#include <filesystem>
#include <string>

#include "meshio/config_reader.hpp"

namespace wvbi::config {

struct InputRef {
  std::string from;            // as written
  std::filesystem::path file;  // the resolved file; empty while `from` names a step
  bool from_step = false;
  bool given() const { return !from.empty(); }
};

// Reads `key` of `top` into `ref`: an existing file under base_dir, or else a step name. A name
// ending in .h5/.hdf5 that is not a file is an error (a typo must not silently become a step).
void parse_input_ref(ConfigReader& top, const std::string& key,
                     const std::filesystem::path& base_dir, InputRef& ref, bool required);

// The same for one `{from: ...}` node `n` (e.g. an element of a list), errors at its own line;
// `context` names it in messages (`key`, `key[2]`).
void parse_input_ref_node(const YAML::Node& n, ConfigReader& top, const std::string& context,
                          const std::filesystem::path& base_dir, InputRef& ref);

// `{from: ...}` as written, for the canonical parameters.
YAML::Node input_ref_yaml(const InputRef& ref);

}  // namespace wvbi::config
