#include "workflows/pipeline/store.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "meshio/atomic_file.hpp"
#include "store_index.hpp"
#include "workflows/pipeline/canonical.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

struct Store::Index : StoreIndex {};

Store::Store(fs::path root) : root_(std::move(root)), index_(std::make_unique<Index>()) {}
Store::~Store() = default;

fs::path Store::entry_dir(const std::string& key) const {
  return root_ / "objects" / key.substr(0, 2) / key;
}

YAML::Node Store::read_manifest(const std::string& key) const {
  const fs::path m = entry_dir(key) / "manifest.yaml";
  try {
    return YAML::LoadFile(m.string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(fmt::format("store entry {} has an unreadable manifest ({}): "
                                         "`wvbi run` replaces it",
                                         m.string(), e.what()));
  }
}

namespace {

// The output file a manifest names, its recorded size and hash; "" problem if well formed.
struct ManifestOutput {
  std::string file, sha256;
  std::uint64_t bytes = 0;
  std::string problem;
};

ManifestOutput output_of(const YAML::Node& m) {
  ManifestOutput o;
  try {
    const YAML::Node out = m["output"];
    if (!out || !out.IsMap() || !out["file"] || !out["sha256"] || !out["bytes"]) {
      o.problem = "its manifest records no output (file, sha256, bytes)";
      return o;
    }
    o.file = out["file"].as<std::string>();
    o.sha256 = out["sha256"].as<std::string>();
    o.bytes = out["bytes"].as<std::uint64_t>();
  } catch (const YAML::Exception& e) {
    o.problem = fmt::format("its manifest's output record is malformed ({})", e.what());
    return o;
  }
  if (o.file.empty() || o.file.find('/') != std::string::npos || o.file == "." || o.file == ".." ||
      o.file == "manifest.yaml")
    o.problem = fmt::format("its manifest names an invalid output file '{}'", o.file);
  return o;
}

}  // namespace

EntryCheck Store::check(const std::string& key) const { return check_impl(key, false); }
EntryCheck Store::check_fully(const std::string& key) const { return check_impl(key, true); }

EntryCheck Store::check_impl(const std::string& key, bool force_hash) const {
  using State = EntryCheck::State;
  const fs::path dir = entry_dir(key);
  const fs::path manifest = dir / "manifest.yaml";
  auto forget = [&] {
    std::lock_guard lock(mutex_);
    if (index_->entries.erase(key)) index_->removed.insert(key);
  };
  FileStamp man;
  if (!stamp_of(manifest, man)) {
    std::error_code ec;
    forget();
    if (!fs::exists(dir, ec)) return {State::Absent, ""};
    return {State::Damaged, "its manifest.yaml is missing"};
  }
  if (!force_hash) {
    std::lock_guard lock(mutex_);
    if (!index_->loaded) index_->load(root_ / "index");
    auto it = index_->entries.find(key);
    if (it != index_->entries.end() && it->second.manifest == man) {
      FileStamp out;
      const bool fresh = index_->changed_entries.count(key) > 0;
      if (stamp_of(dir / it->second.output_name, out) && out == it->second.output &&
          !index_->racy(out, !fresh) && !index_->racy(man, !fresh))
        return {State::Good, ""};
    }
  }
  // Not verified before, or its stat changed: check it against its manifest by hash.
  YAML::Node m;
  try {
    m = YAML::LoadFile(manifest.string());
  } catch (const std::exception& e) {
    forget();
    return {State::Damaged, fmt::format("its manifest.yaml is unreadable ({})", e.what())};
  }
  const ManifestOutput rec = output_of(m);
  if (!rec.problem.empty()) {
    forget();
    return {State::Damaged, rec.problem};
  }
  FileStamp out;
  if (!stamp_of(dir / rec.file, out)) {
    forget();
    return {State::Damaged, fmt::format("its {} is missing", rec.file)};
  }
  if (out.size != rec.bytes) {
    forget();
    return {State::Damaged, fmt::format("its {} is {} bytes, the manifest records {} (truncated "
                                        "or altered)",
                                        rec.file, out.size, rec.bytes)};
  }
  std::string actual;
  try {
    actual = sha256_file(dir / rec.file);
  } catch (const std::exception& e) {
    forget();
    return {State::Damaged, e.what()};
  }
  if (actual != rec.sha256) {
    forget();
    return {State::Damaged,
            fmt::format("the SHA-256 of its {} is {}, the manifest records {} (altered)", rec.file,
                        actual.substr(0, 12), rec.sha256.substr(0, 12))};
  }
  // Record the stamps seen before hashing: a change during the hash makes them differ next time.
  std::lock_guard lock(mutex_);
  if (!index_->loaded) index_->load(root_ / "index");
  index_->entries[key] = {out, man, rec.file};
  index_->changed_entries.insert(key);
  index_->removed.erase(key);
  return {State::Good, ""};
}

fs::path Store::verified_output(const std::string& key) const {
  const EntryCheck c = check_fully(key);
  if (!c.good())
    throw std::runtime_error(fmt::format(
        "store entry {} is {}: {}; `wvbi run` computes it again",
        entry_dir(key).string(), c.state == EntryCheck::State::Absent ? "absent" : "damaged",
        c.state == EntryCheck::State::Absent ? "it is not in the store" : c.problem));
  return entry_dir(key) / output_of(read_manifest(key)).file;
}

std::string Store::input_file_hash(const fs::path& file) const {
  const std::string path = fs::absolute(file).lexically_normal().string();
  FileStamp st;
  if (!stamp_of(file, st)) {
    std::error_code ec;
    throw std::runtime_error(fmt::format("input file '{}' cannot be read{}", file.string(),
                                         fs::exists(file, ec) ? " (not a regular file)"
                                                              : ": no such file"));
  }
  {
    std::lock_guard lock(mutex_);
    if (!index_->loaded) index_->load(root_ / "index");
    auto it = index_->inputs.find(path);
    const bool fresh = index_->changed_inputs.count(path) > 0;
    if (it != index_->inputs.end() && it->second.stamp == st && !index_->racy(st, !fresh))
      return it->second.sha256;
  }
  std::string sha = sha256_file(file);
  std::lock_guard lock(mutex_);
  index_->inputs[path] = {st, sha};
  index_->changed_inputs.insert(path);
  return sha;
}

bool Store::lock_is_current(const fs::path& lock_file, const std::string& digest) const {
  FileStamp st;
  if (!stamp_of(lock_file, st)) return false;
  const std::string path = fs::absolute(lock_file).lexically_normal().string();
  std::lock_guard lock(mutex_);
  if (!index_->loaded) index_->load(root_ / "index");
  auto it = index_->locks.find(path);
  const bool fresh = index_->changed_locks.count(path) > 0;
  return it != index_->locks.end() && it->second.stamp == st && it->second.sha256 == digest &&
         !index_->racy(st, !fresh);
}

void Store::remember_lock(const fs::path& lock_file, const std::string& digest) const {
  FileStamp st;
  if (!stamp_of(lock_file, st)) return;
  const std::string path = fs::absolute(lock_file).lexically_normal().string();
  std::lock_guard lock(mutex_);
  if (!index_->loaded) index_->load(root_ / "index");
  index_->locks[path] = {st, digest};
  index_->changed_locks.insert(path);
}

void Store::save_index() const {
  std::lock_guard lock(mutex_);
  if (!index_->loaded) return;
  std::error_code ec;
  if (!fs::exists(root_, ec)) fs::create_directories(root_, ec);
  index_->save(root_ / "index");
}

fs::path Store::make_staging(const std::string& key) const {
  // Named like every wvbi temporary (meshio/atomic_file.hpp), so that gc recognises it.
  static std::atomic<unsigned> counter{0};
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  const fs::path dir = root_ / "tmp" /
                       fmt::format(".{}.wvbi-tmp.{}.{}.{}", key.substr(0, 16),
                                   host[0] ? host : "localhost", getpid(), counter++);
  fs::create_directories(dir);
  return dir;
}

bool Store::publish(const fs::path& staging, const std::string& key, bool replace) const {
  const fs::path target = entry_dir(key);
  fs::create_directories(target.parent_path());
  std::error_code ec;
  // The manifest was synced with its directory when written; the stage's files are synced here,
  // so that the rename below never publishes data still in the page cache only.
  for (const auto& f : fs::directory_iterator(staging))
    if (f.is_regular_file() && f.path().filename() != "manifest.yaml") fsync_file(f.path());
  const EntryCheck existing = check_fully(key);
  if (existing.state != EntryCheck::State::Absent && (replace || !existing.good())) {
    // Swap the old (or damaged) entry out of the way first (rename is atomic), then delete it.
    const fs::path old = fs::path(staging).concat(".old");
    if (std::rename(target.c_str(), old.c_str()) != 0 && errno != ENOENT)
      throw std::runtime_error(io_error("cannot move the old store entry out of the way", target,
                                        errno));
    fs::remove_all(old, ec);
  }
  if (std::rename(staging.c_str(), target.c_str()) == 0) {
    fsync_directory(target.parent_path());
    // The manifest's hash was just computed from this very file: record its stamps unhashed.
    FileStamp out, man;
    const ManifestOutput rec = output_of(read_manifest(key));
    if (rec.problem.empty() && stamp_of(target / rec.file, out) &&
        stamp_of(target / "manifest.yaml", man)) {
      std::lock_guard lock(mutex_);
      if (!index_->loaded) index_->load(root_ / "index");
      index_->entries[key] = {out, man, rec.file};
      index_->changed_entries.insert(key);
      index_->removed.erase(key);
    }
    return true;
  }
  const int err = errno;
  // The entry appeared meanwhile (another rank or job finished the same task): keep it.
  if (check_fully(key).good()) {
    fs::remove_all(staging, ec);
    return false;
  }
  throw std::runtime_error(fmt::format("cannot move {} to {}: {}", staging.string(),
                                       target.string(), std::strerror(err)));
}

std::vector<std::string> Store::keys() const {
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path objects = root_ / "objects";
  if (!fs::exists(objects, ec)) return out;
  for (const auto& fan : fs::directory_iterator(objects))
    if (fan.is_directory(ec))
      for (const auto& e : fs::directory_iterator(fan.path()))
        if (e.is_directory(ec) && e.path().filename().string().size() == 64)
          out.push_back(e.path().filename().string());
  return out;
}

void Store::remove(const std::string& key) const {
  std::error_code ec;
  fs::remove_all(entry_dir(key), ec);
  fs::remove(log_file(key), ec);
  fs::remove(failed_marker(key), ec);
  std::lock_guard lock(mutex_);
  if (!index_->loaded) index_->load(root_ / "index");
  index_->entries.erase(key);
  index_->changed_entries.erase(key);
  index_->removed.insert(key);
}

fs::path Store::log_file(const std::string& key) const { return root_ / "logs" / (key + ".log"); }
fs::path Store::failed_marker(const std::string& key) const {
  return root_ / "logs" / (key + ".failed");
}

TaskClaim::TaskClaim(const Store& store, const std::string& key)
    : path_(store.root() / "locks" / key) {
  fs::create_directories(path_.parent_path());
  // Lock-file protocol that survives the holder unlinking it: after the lock is ours, the path
  // must still name the inode we locked, otherwise try again on the new file.
  for (;;) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(io_error("cannot create the task lock", path_, errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      waited_ = true;
      while (::flock(fd_, LOCK_EX) != 0)
        if (errno != EINTR) {
          const int err = errno;
          ::close(fd_);
          fd_ = -1;
          throw std::runtime_error(io_error("cannot lock", path_, err));
        }
    }
    struct stat held {}, now {};
    if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &now) == 0 &&
        held.st_ino == now.st_ino && held.st_dev == now.st_dev)
      return;
    ::close(fd_);
    fd_ = -1;
  }
}

TaskClaim::~TaskClaim() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

StoreRunLock::StoreRunLock(const Store& store, Mode mode) {
  std::error_code ec;
  fs::create_directories(store.root(), ec);
  const fs::path file = store.root() / "run.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(io_error("cannot open the store lock", file, errno));
  if (mode == Mode::Shared) {
    while (::flock(fd_, LOCK_SH) != 0)
      if (errno != EINTR) {
        const int err = errno;
        ::close(fd_);
        throw std::runtime_error(io_error("cannot lock", file, err));
      }
    held_ = true;
  } else {
    held_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
  }
}

StoreRunLock::~StoreRunLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace wvbi::workflows::pipeline
