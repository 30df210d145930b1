#pragma once
// The content-addressed store (default `.wvbi/` beside the pipeline file):
//   objects/<k0k1>/<key>/output<ext>   a task's output, named by the task's key
//   objects/<k0k1>/<key>/manifest.yaml what made it: parameters, inputs, hashes (= lock entry)
//   index       stat cache of verified entries and hashed input files (store_index.cpp)
//   tmp/        staging directories of running tasks (never visible as outputs)
//   locks/      one claim file per task being run (flock), so two runs never run one task twice
//   logs/       one log per task (<key>.log) and a <key>.failed marker for failed tasks
// An entry appears by one rename(2) of a complete staging directory, so a killed run (even
// kill -9) never leaves a partial entry: a key is either absent or complete.
//
// Nothing in the store is trusted unchecked: check() compares every entry with its manifest
// (output present, recorded size, SHA-256) and, like Git's index, remembers (size, mtime_ns,
// inode) of the output and manifest it verified, so that a no-op run costs two stat(2) calls per
// task; anything whose stat changed is hashed again. Entries written by other processes (MPI
// ranks, Slurm jobs) are hashed once on first sight.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace wvbi::workflows::pipeline {

// What stat(2) says about a file; equal stamps mean "not touched since it was verified".
struct FileStamp {
  std::uint64_t size = 0;
  std::int64_t mtime_ns = 0;
  std::uint64_t inode = 0;
  std::uint64_t device = 0;
  bool operator==(const FileStamp&) const = default;
};
bool stamp_of(const std::filesystem::path& file, FileStamp& out);  // false if it cannot be stat'ed

struct EntryCheck {
  enum class State { Absent, Good, Damaged } state = State::Absent;
  std::string problem;  // for Damaged: what is wrong, e.g. "output.h5 is 0 bytes, not 1234"
  bool good() const { return state == State::Good; }
};

class Store {
 public:
  explicit Store(std::filesystem::path root);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;
  const std::filesystem::path& root() const { return root_; }

  std::filesystem::path entry_dir(const std::string& key) const;
  // Absent (no entry directory), Good (manifest, output of the recorded size and SHA-256) or
  // Damaged (with what is wrong). Thread-safe; uses and updates the stat cache.
  EntryCheck check(const std::string& key) const;
  bool has(const std::string& key) const { return check(key).good(); }
  // Like check() but always re-hashes (wvbi verify).
  EntryCheck check_fully(const std::string& key) const;
  YAML::Node read_manifest(const std::string& key) const;  // throws if absent or unreadable
  // The entry's output file after checking its SHA-256 against the manifest; throws
  // std::runtime_error naming the entry if it is missing or corrupted.
  std::filesystem::path verified_output(const std::string& key) const;

  // SHA-256 of an input file (a model, a deck), hashed again only when its stat changed.
  std::string input_file_hash(const std::filesystem::path& file) const;

  // Whether the lock file `lock` is, unchanged since wvbi wrote it, the one whose task id/key
  // list digests to `digest` (then a no-op run need not parse it); and recording that.
  bool lock_is_current(const std::filesystem::path& lock, const std::string& digest) const;
  void remember_lock(const std::filesystem::path& lock, const std::string& digest) const;

  // A fresh private directory to build an entry in.
  std::filesystem::path make_staging(const std::string& key) const;
  // Publishes `staging` as the entry `key` with one rename. If a good entry already exists it
  // is kept (another run produced the same bytes) unless `replace`; a damaged or incomplete one
  // is moved out of the way first. Returns true if `staging` became the entry.
  bool publish(const std::filesystem::path& staging, const std::string& key, bool replace) const;

  std::vector<std::string> keys() const;  // every entry directory (complete or not)
  void remove(const std::string& key) const;

  std::filesystem::path log_file(const std::string& key) const;
  std::filesystem::path failed_marker(const std::string& key) const;

  // Writes the stat cache back (merged with what other processes wrote meanwhile) if it
  // changed. Errors are reported as warnings: the cache only saves time.
  void save_index() const;

 private:
  struct Index;
  EntryCheck check_impl(const std::string& key, bool force_hash) const;
  std::filesystem::path root_;
  std::unique_ptr<Index> index_;  // loaded on first use
  mutable std::mutex mutex_;
};

// Held while a task runs, so that concurrent runs of one store (two `wvbi run`, MPI ranks,
// Slurm jobs) never run the same task at once: the second waits, then finds it in the store.
// flock(2) on locks/<key>; released (and the file removed) by the destructor or by a crash.
class TaskClaim {
 public:
  TaskClaim(const Store& store, const std::string& key);
  ~TaskClaim();
  TaskClaim(const TaskClaim&) = delete;
  TaskClaim& operator=(const TaskClaim&) = delete;
  bool waited() const { return waited_; }  // another process held it first

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool waited_ = false;
};

// Held (shared) by every run of a store for its whole duration; `wvbi gc` takes it exclusive
// (without waiting) to know whether any run is live.
class StoreRunLock {
 public:
  enum class Mode { Shared, ExclusiveIfFree };
  StoreRunLock(const Store& store, Mode mode);
  ~StoreRunLock();
  StoreRunLock(const StoreRunLock&) = delete;
  StoreRunLock& operator=(const StoreRunLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_ = -1;
  bool held_ = false;
};

}  // namespace wvbi::workflows::pipeline
