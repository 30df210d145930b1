#pragma once
// What a pipeline's lock file records, as tests compare it.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>
#include <utility>

namespace wvbi::test {

// task id -> {key, output SHA-256} from a lock file.
inline std::map<std::string, std::pair<std::string, std::string>> lock_outputs(
    const std::filesystem::path& lock) {
  std::map<std::string, std::pair<std::string, std::string>> out;
  const YAML::Node n = YAML::LoadFile(lock.string());
  for (const auto& kv : n["tasks"])
    out[kv.first.as<std::string>()] = {kv.second["key"].as<std::string>(),
                                       kv.second["output"]["sha256"].as<std::string>()};
  return out;
}

}  // namespace wvbi::test
