#pragma once
// In-memory form of the store's stat cache (store_index.cpp has the file format).
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <unordered_map>

#include "workflows/pipeline/store.hpp"

namespace wvbi::workflows::pipeline {

struct StoreIndex {
  struct Entry {
    FileStamp output, manifest;
    std::string output_name;
  };
  struct Input {
    FileStamp stamp;
    std::string sha256;
  };
  bool loaded = false;
  std::int64_t index_mtime_ns = 0;  // entries not older than this are racy: hash them again
  std::unordered_map<std::string, Entry> entries;  // key ->
  std::unordered_map<std::string, Input> inputs;   // absolute path ->
  // Lock files known to list exactly the tasks whose (id, key) list digests to `sha256`.
  std::unordered_map<std::string, Input> locks;    // absolute path ->
  std::set<std::string> changed_entries, changed_inputs, changed_locks, removed;

  bool racy(const FileStamp& s, bool from_disk) const {
    return from_disk && s.mtime_ns >= index_mtime_ns;
  }
  void load(const std::filesystem::path& file);
  // Read-merge-write under a lock file, so concurrent processes lose no one's records.
  void save(const std::filesystem::path& file);
  static bool read_into(const std::filesystem::path& file,
                        std::unordered_map<std::string, Entry>& entries,
                        std::unordered_map<std::string, Input>& inputs,
                        std::unordered_map<std::string, Input>& locks, std::int64_t& mtime_ns);
};

}  // namespace wvbi::workflows::pipeline
