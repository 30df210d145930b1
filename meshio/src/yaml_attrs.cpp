#include "meshio/yaml_attrs.hpp"

namespace wvbi::h5 {

namespace {

std::string flow_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

}  // namespace

void flatten_attrs(const YAML::Node& n, const std::string& prefix, Attrs& out) {
  for (const auto& kv : n) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    const YAML::Node& v = kv.second;
    if (v.IsMap()) {
      flatten_attrs(v, key, out);
    } else if (v.IsSequence()) {
      out[key] = flow_text(v);
    } else {
      try {
        if (v.Scalar() == "true" || v.Scalar() == "false") throw YAML::Exception({}, "");
        out[key] = v.as<double>();
      } catch (const YAML::Exception&) {
        out[key] = v.Scalar();
      }
    }
  }
}

}  // namespace wvbi::h5
