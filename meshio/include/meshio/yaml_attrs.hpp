#pragma once
// A canonical YAML configuration as HDF5 root attributes, so that h5py users see every parameter
// of a result without parsing YAML: "profile.model" -> "log", numbers as doubles, lists as their
// YAML flow text.

#include <yaml-cpp/yaml.h>

#include <string>

#include "meshio/h5io.hpp"

namespace wvbi::h5 {

void flatten_attrs(const YAML::Node& n, const std::string& prefix, Attrs& out);

}  // namespace wvbi::h5
