#include "workflows/pipeline/lock.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <stdexcept>

#include "meshio/atomic_file.hpp"
#include "meshio/diagnostics.hpp"
#include "meshio/config_reader.hpp"
#include "meshio/yaml_guard.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

const std::string& LockFile::pipeline() const {
  load();
  return pipeline_;
}

const std::map<std::string, YAML::Node>& LockFile::tasks() const {
  load();
  return tasks_;
}

const YAML::Node* LockFile::find(const std::string& task_id) const {
  load();
  auto it = tasks_.find(task_id);
  return it == tasks_.end() ? nullptr : &it->second;
}

std::string LockFile::key_of(const std::string& task_id) const {
  const YAML::Node* e = find(task_id);
  return e && (*e)["key"] ? (*e)["key"].as<std::string>() : "";
}

void LockFile::load() const {
  if (loaded_) return;
  loaded_ = true;
  std::error_code ec;
  if (file_.empty() || !fs::exists(file_, ec)) return;
  const YAML::Node root = config::load_yaml_file_within(file_.string(), config::YamlBounds::generated());
  if (!root.IsMap() || !root["tasks"] || !root["tasks"].IsMap())
    throw SourceError({file_.string(), 1, 1},
                      "not a wvbi lock file (expected 'pipeline:' and 'tasks:'); delete it to "
                      "start afresh");
  if (root["pipeline"]) pipeline_ = root["pipeline"].as<std::string>();
  for (const auto& kv : root["tasks"]) tasks_.emplace(kv.first.as<std::string>(), kv.second);
}

LockFile read_lock(const fs::path& file) { return LockFile(file); }

void write_lock(const fs::path& file, const std::string& pipeline_name,
                const std::vector<std::pair<std::string, YAML::Node>>& entries) {
  YAML::Emitter e;
  e << YAML::Comment("Written by wvbi run: what produced every output. Commit it with the "
                     "pipeline; `wvbi run --locked` reproduces it.");
  e << YAML::BeginMap;
  e << YAML::Key << "pipeline" << YAML::Value << pipeline_name;
  e << YAML::Key << "tasks" << YAML::Value << YAML::BeginMap;
  for (const auto& [id, entry] : entries) e << YAML::Key << id << YAML::Value << entry;
  e << YAML::EndMap << YAML::EndMap;
  write_file_atomically(file, std::string(e.c_str()) + "\n");
}

}  // namespace wvbi::workflows::pipeline
