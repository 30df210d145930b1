#include "meshio/input_ref.hpp"

#include "meshio/path_probe.hpp"
#include <fmt/format.h>

namespace wvbi::config {

void parse_input_ref(ConfigReader& top, const std::string& key,
                     const std::filesystem::path& base_dir, InputRef& ref, bool required) {
  if (!top.has(key)) {
    if (required) top.error(key, fmt::format("missing: give {}: {{from: FILE_OR_STEP}}", key));
    return;
  }
  parse_input_ref_node(top.raw(key), top, key, base_dir, ref);
}

void parse_input_ref_node(const YAML::Node& n, ConfigReader& top, const std::string& context,
                          const std::filesystem::path& base_dir, InputRef& ref) {
  if (!n.IsMap()) {
    top.diagnostics().error(location_of(n, top.file()),
                            fmt::format("{}: expected a mapping {{from: FILE_OR_STEP}}", context));
    return;
  }
  ConfigReader r(n, top.file(), top.diagnostics(), context);
  ref.from = r.string("from");
  r.finish();
  if (ref.from.empty()) return;
  const std::filesystem::path candidate = base_dir / ref.from;
  // .bts: a TurbSim wind file (docs/interop.md), read by the consumers of wind fields.
  const bool looks_like_file = candidate.extension() == ".h5" || candidate.extension() == ".hdf5" ||
                               candidate.extension() == ".bts";
  const PathProbe probe = probe_path(candidate);
  if (probe.is_file())
    ref.file = candidate;
  else if (probe.kind == PathKind::inaccessible)
    r.error("from", path_problem(candidate, probe));
  else if (looks_like_file)
    r.error("from", fmt::format("file '{}' does not exist", candidate.string()));
  else
    ref.from_step = true;  // a pipeline step; the engine supplies its output file
}

YAML::Node input_ref_yaml(const InputRef& ref) {
  YAML::Node m(YAML::NodeType::Map);
  m["from"] = ref.from;
  return m;
}

}  // namespace wvbi::config
