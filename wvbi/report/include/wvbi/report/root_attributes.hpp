#pragma once
// The root attributes of any HDF5 file wvbi writes — provenance (tool, tool_version,
// git_revision, kind, task_key), schema and the parameters of the stage that wrote it
// (docs/formats.md) — for the report's parameter and provenance tables. Only the root
// attributes are read; each format's datasets stay with its own reader.

#include <map>
#include <string>

namespace wvbi::report {

// name -> value as text (numbers with 17 significant digits, shortest round trip); attributes
// that are not scalars are shown as "(array of N)". Throws std::runtime_error naming the file.
std::map<std::string, std::string> read_root_attributes(const std::string& path);

}  // namespace wvbi::report
