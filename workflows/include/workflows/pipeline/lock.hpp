#pragma once
// The lock file `<pipeline>.lock` beside the pipeline (YAML, like dvc.lock): for every task its
// key, parameters, input and output hashes, seed, tool version and wall time; each entry is the
// task's store manifest. `wvbi run --locked` refuses to run anything whose key differs.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wvbi::workflows::pipeline {

struct Pipeline;

// Read on first use only: a no-op run whose lock file the store's index knows to be current
// never parses it (1,000 entries of YAML cost more than the rest of the no-op).
class LockFile {
 public:
  LockFile() = default;  // no file: empty
  explicit LockFile(std::filesystem::path file) : file_(std::move(file)) {}
  const std::filesystem::path& file() const { return file_; }
  // The parsed file; an absent file is empty, a broken one throws SourceError.
  const std::string& pipeline() const;
  const std::map<std::string, YAML::Node>& tasks() const;  // task id -> entry (a manifest)

  const YAML::Node* find(const std::string& task_id) const;
  std::string key_of(const std::string& task_id) const;  // "" if absent

 private:
  void load() const;
  std::filesystem::path file_;
  mutable bool loaded_ = false;
  mutable std::string pipeline_;
  mutable std::map<std::string, YAML::Node> tasks_;
};

// The lock file `file` (nothing is read until it is used).
LockFile read_lock(const std::filesystem::path& file);
// Written to a temporary file and renamed into place. `entries` in task order.
void write_lock(const std::filesystem::path& file, const std::string& pipeline_name,
                const std::vector<std::pair<std::string, YAML::Node>>& entries);

}  // namespace wvbi::workflows::pipeline
