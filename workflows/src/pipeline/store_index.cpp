// The store's stat cache (`STORE/index`), as Git's index: for every entry verified against its
// manifest, the (size, mtime_ns, inode, device) of its manifest and output; for every input file
// hashed, its stamp and SHA-256. A stamp that still matches means the bytes are those that were
// hashed, so a no-op run needs two stat(2) per task and no hashing. Racy entries (a file whose
// mtime is not older than the index file itself, so that a later change within the same
// timestamp tick would be invisible) are hashed again, as Git does.
//
// Text format, one record a line (paths last, so they may contain spaces):
//   wvbi-store-index 1
//   E <key> <out size> <out mtime_ns> <out inode> <out dev> <man size> <man mtime_ns> <man inode>
//     <man dev> <output file name>
//   I <sha256> <size> <mtime_ns> <inode> <dev> <absolute path>
//   L <sha256 of the lock's task id/key list> <size> <mtime_ns> <inode> <dev> <lock file path>
// The index only saves time: a missing, stale or unreadable index makes the next run verify
// everything by hash, never trust more.
#include <fcntl.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <charconv>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

#include "meshio/atomic_file.hpp"
#include "store_index.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

bool stamp_of(const fs::path& file, FileStamp& out) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  out.size = static_cast<std::uint64_t>(st.st_size);
  out.mtime_ns = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  out.inode = static_cast<std::uint64_t>(st.st_ino);
  out.device = static_cast<std::uint64_t>(st.st_dev);
  return true;
}

namespace {

constexpr const char* kHeader = "wvbi-store-index 1";

// Space-separated fields of a line, the last one taking the rest of the line.
class Fields {
 public:
  explicit Fields(std::string_view line) : rest_(line) {}
  std::string_view word() {
    const auto sp = rest_.find(' ');
    std::string_view w = rest_.substr(0, sp);
    rest_ = sp == std::string_view::npos ? std::string_view() : rest_.substr(sp + 1);
    return w;
  }
  template <class T>
  bool number(T& out) {
    const std::string_view w = word();
    const auto r = std::from_chars(w.data(), w.data() + w.size(), out);
    return r.ec == std::errc() && r.ptr == w.data() + w.size();
  }
  bool stamp(FileStamp& s) {
    return number(s.size) && number(s.mtime_ns) && number(s.inode) && number(s.device);
  }
  std::string_view rest() const { return rest_; }

 private:
  std::string_view rest_;
};

std::string stamp_text(const FileStamp& s) {
  return fmt::format("{} {} {} {}", s.size, s.mtime_ns, s.inode, s.device);
}

// One process-independent lock around read-merge-write of the index file.
class IndexFileLock {
 public:
  explicit IndexFileLock(const fs::path& file) {
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~IndexFileLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  IndexFileLock(const IndexFileLock&) = delete;
  IndexFileLock& operator=(const IndexFileLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

void StoreIndex::load(const fs::path& file) {
  loaded = true;
  entries.clear();
  inputs.clear();
  locks.clear();
  read_into(file, entries, inputs, locks, index_mtime_ns);
}

bool StoreIndex::read_into(const fs::path& file, std::unordered_map<std::string, Entry>& e,
                           std::unordered_map<std::string, Input>& in,
                           std::unordered_map<std::string, Input>& lk, std::int64_t& mtime_ns) {
  FileStamp st;
  mtime_ns = 0;
  if (!stamp_of(file, st)) return false;
  std::ifstream f(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (!f.good() && !f.eof()) return false;
  std::string_view all(text);
  const auto first = all.find('\n');
  if (first == std::string_view::npos || all.substr(0, first) != kHeader) {
    spdlog::warn("store index {} is not a wvbi index: every entry will be hashed again",
                 file.string());
    return false;
  }
  mtime_ns = st.mtime_ns;
  std::size_t pos = first + 1;
  while (pos < all.size()) {
    auto nl = all.find('\n', pos);
    if (nl == std::string_view::npos) break;  // an incomplete last line is ignored
    Fields fl(all.substr(pos, nl - pos));
    pos = nl + 1;
    const std::string_view tag = fl.word();
    if (tag == "E") {
      const std::string key(fl.word());
      Entry en;
      if (key.size() != 64 || !fl.stamp(en.output) || !fl.stamp(en.manifest)) continue;
      en.output_name = std::string(fl.rest());
      if (en.output_name.empty()) continue;
      e[key] = std::move(en);
    } else if (tag == "I" || tag == "L") {
      Input i;
      i.sha256 = std::string(fl.word());
      if (i.sha256.size() != 64 || !fl.stamp(i.stamp) || fl.rest().empty()) continue;
      (tag == "I" ? in : lk)[std::string(fl.rest())] = std::move(i);
    }
  }
  return true;
}

void StoreIndex::save(const fs::path& file) {
  if (changed_entries.empty() && changed_inputs.empty() && changed_locks.empty() &&
      removed.empty())
    return;
  try {
    IndexFileLock guard(fs::path(file).concat(".lock"));
    // Merge with what other processes saved since we loaded it.
    std::unordered_map<std::string, Entry> disk_entries;
    std::unordered_map<std::string, Input> disk_inputs, disk_locks;
    std::int64_t ignored = 0;
    read_into(file, disk_entries, disk_inputs, disk_locks, ignored);
    for (const auto& k : removed) disk_entries.erase(k);
    for (const auto& k : changed_entries) {
      auto it = entries.find(k);
      if (it != entries.end()) disk_entries[k] = it->second;
      else disk_entries.erase(k);
    }
    for (const auto& p : changed_inputs) {
      auto it = inputs.find(p);
      if (it != inputs.end()) disk_inputs[p] = it->second;
    }
    for (const auto& p : changed_locks) {
      auto it = locks.find(p);
      if (it != locks.end()) disk_locks[p] = it->second;
    }
    std::string out = std::string(kHeader) + "\n";
    out.reserve(disk_entries.size() * 140 + disk_inputs.size() * 160 + 32);
    for (const auto& [k, en] : disk_entries)
      out += fmt::format("E {} {} {} {}\n", k, stamp_text(en.output), stamp_text(en.manifest),
                         en.output_name);
    for (const auto& [p, i] : disk_inputs)
      if (p.find('\n') == std::string::npos)
        out += fmt::format("I {} {} {}\n", i.sha256, stamp_text(i.stamp), p);
    for (const auto& [p, i] : disk_locks)
      if (p.find('\n') == std::string::npos)
        out += fmt::format("L {} {} {}\n", i.sha256, stamp_text(i.stamp), p);
    write_file_atomically(file, out, /*durable=*/false);  // a cache: losing it costs time only
    changed_entries.clear();
    changed_inputs.clear();
    changed_locks.clear();
    removed.clear();
  } catch (const std::exception& ex) {
    spdlog::warn("the store's stat cache could not be saved ({}); the next run hashes again",
                 ex.what());
  }
}

}  // namespace wvbi::workflows::pipeline
