#include "meshio/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace wvbi {

namespace fs = std::filesystem;

namespace {

const char* kTag = ".wvbi-tmp.";

std::string host_name() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0 || !host[0]) return "localhost";
  for (char* c = host; *c; ++c)
    if (*c == '/') *c = '_';
  return host;
}

// WVBI_FSYNC=0: atomic but not durable (no fsync), like SQLite's synchronous=OFF; for scratch
// stores and benchmarks only (docs/reliability.md).
bool fsync_enabled() {
  static const bool on = [] {
    const char* v = std::getenv("WVBI_FSYNC");
    return !(v && std::string_view(v) == "0");
  }();
  return on;
}

int sync_fd(int fd) {
  if (!fsync_enabled()) return 0;
  // EINVAL/ENOTSUP: a file system without fsync (some FUSE, pipes): nothing to make durable.
  if (::fsync(fd) == 0 || errno == EINVAL || errno == ENOTSUP) return 0;
  return -1;
}

}  // namespace

std::string io_error(std::string_view what, const fs::path& file, int err) {
  return fmt::format("{} '{}': {}", what, file.string(), std::strerror(err));
}

AtomicFile::AtomicFile(fs::path target, bool durable)
    : target_(std::move(target)), durable_(durable) {
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  temp_ = dir / fmt::format(".{}{}{}.{}.{}", target_.filename().string(), kTag, host_name(),
                            static_cast<long>(getpid()), counter++);
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(io_error("cannot create a temporary file to write", target_, errno));
  // Replacing a file keeps its permissions (a file replaced with --force stays read-only).
  struct stat st {};
  if (::stat(target_.c_str(), &st) == 0 && S_ISREG(st.st_mode))
    (void)::fchmod(fd_, st.st_mode & 07777);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  ::unlink(temp_.c_str());
}

void AtomicFile::close_fd() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw std::runtime_error(io_error("cannot write", target_, errno));
}

void AtomicFile::write(std::string_view data) {
  if (fd_ < 0) throw std::logic_error("AtomicFile::write after commit or for a by-name file");
  while (!data.empty()) {
    const ssize_t n = ::write(fd_, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(io_error("cannot write", target_, errno));
    }
    if (n == 0) throw std::runtime_error(io_error("cannot write", target_, ENOSPC));
    data.remove_prefix(static_cast<std::size_t>(n));
  }
}

void AtomicFile::commit() {
  if (committed_) return;
  if (fd_ >= 0) {
    if (durable_ && sync_fd(fd_) != 0) throw std::runtime_error(io_error("cannot write", target_, errno));
    close_fd();
  } else if (durable_) {
    // Written by name (HDF5 closed it): reopen only to flush it.
    const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw std::runtime_error(io_error("cannot reopen the written", temp_, errno));
    const int rc = sync_fd(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0) throw std::runtime_error(io_error("cannot write", target_, err));
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw std::runtime_error(
        fmt::format("{} (from '{}')", io_error("cannot replace", target_, errno), temp_.string()));
  committed_ = true;
  if (durable_) fsync_directory(target_.has_parent_path() ? target_.parent_path() : fs::path("."));
}

void write_file_atomically(const fs::path& target, std::string_view data, bool durable) {
  AtomicFile f(target, durable);
  f.write(data);
  f.commit();
}

void fsync_file(const fs::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(io_error("cannot open", file, errno));
  const int rc = sync_fd(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw std::runtime_error(io_error("cannot write", file, err));
}

void fsync_directory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(io_error("cannot open the directory", dir, errno));
  const int rc = sync_fd(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw std::runtime_error(io_error("cannot sync the directory", dir, err));
}

bool is_wvbi_temporary(const std::string& name, std::string* host, long* pid) {
  // .<target>.wvbi-tmp.<host>.<pid>.<n>; the host may contain dots, so parse from the end.
  const auto tag = name.rfind(kTag);
  if (name.empty() || name[0] != '.' || tag == std::string::npos || tag < 1) return false;
  const std::string rest = name.substr(tag + std::strlen(kTag));
  const auto last = rest.rfind('.');
  if (last == std::string::npos || last == 0) return false;
  const auto second = rest.rfind('.', last - 1);
  if (second == std::string::npos || second == 0) return false;
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 19 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  const std::string pid_text = rest.substr(second + 1, last - second - 1);
  if (!digits(pid_text) || !digits(rest.substr(last + 1))) return false;
  if (host) *host = rest.substr(0, second);
  if (pid) *pid = std::stol(pid_text);
  return true;
}

}  // namespace wvbi
