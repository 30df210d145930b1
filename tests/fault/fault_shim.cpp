// LD_PRELOAD fault injector for the write-fault campaign (issue 10), as SQLite's I/O error tests:
// fails the N-th call of one kind of I/O on regular files, once, with the errno a full disk or a
// failing device gives, and lets every other call through.
//   WVBI_FAULT_OP    write | fsync | rename | close   (write covers write, pwrite, writev)
//   WVBI_FAULT_AT    N (1-based); 0 or unset: fail nothing, only count
//   WVBI_FAULT_COUNT file that receives, at exit, how many calls of that kind were made
// Only regular files count (not the terminal, pipes or sockets), so logs to stderr never fail.
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

enum class Op { None, Write, Fsync, Rename, Close };

struct Config {
  Op op = Op::None;
  long at = 0;
  const char* count_file = nullptr;
  Config() {
    const char* o = std::getenv("WVBI_FAULT_OP");
    if (o) {
      if (!std::strcmp(o, "write")) op = Op::Write;
      if (!std::strcmp(o, "fsync")) op = Op::Fsync;
      if (!std::strcmp(o, "rename")) op = Op::Rename;
      if (!std::strcmp(o, "close")) op = Op::Close;
    }
    if (const char* a = std::getenv("WVBI_FAULT_AT")) at = std::atol(a);
    count_file = std::getenv("WVBI_FAULT_COUNT");
  }
};

Config& config() {
  static Config c;
  return c;
}
std::atomic<long> calls{0};

template <class F>
F next(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

bool regular(int fd) {
  struct stat st {};
  return fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
}

// True if this call is the one to fail.
bool hit(Op op) {
  if (config().op != op) return false;
  const long n = ++calls;
  return config().at > 0 && n == config().at;
}

struct Reporter {
  ~Reporter() {
    if (!config().count_file) return;
    if (std::FILE* f = std::fopen(config().count_file, "w")) {
      std::fprintf(f, "%ld\n", calls.load());
      std::fclose(f);
    }
  }
} reporter;

}  // namespace

extern "C" {

ssize_t write(int fd, const void* buf, size_t n) {
  static auto real = next<ssize_t (*)(int, const void*, size_t)>("write");
  if (regular(fd) && hit(Op::Write)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buf, n);
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t off) {
  static auto real = next<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
  if (regular(fd) && hit(Op::Write)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buf, n, off);
}

ssize_t pwrite64(int fd, const void* buf, size_t n, off_t off) {
  static auto real = next<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite64");
  if (regular(fd) && hit(Op::Write)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, buf, n, off);
}

ssize_t writev(int fd, const struct iovec* iov, int cnt) {
  static auto real = next<ssize_t (*)(int, const struct iovec*, int)>("writev");
  if (regular(fd) && hit(Op::Write)) {
    errno = ENOSPC;
    return -1;
  }
  return real(fd, iov, cnt);
}

int fsync(int fd) {
  static auto real = next<int (*)(int)>("fsync");
  if (hit(Op::Fsync)) {
    errno = EIO;
    return -1;
  }
  return real(fd);
}

int fdatasync(int fd) {
  static auto real = next<int (*)(int)>("fdatasync");
  if (hit(Op::Fsync)) {
    errno = EIO;
    return -1;
  }
  return real(fd);
}

int rename(const char* from, const char* to) {
  static auto real = next<int (*)(const char*, const char*)>("rename");
  if (hit(Op::Rename)) {
    errno = ENOSPC;
    return -1;
  }
  return real(from, to);
}

int close(int fd) {
  static auto real = next<int (*)(int)>("close");
  if (regular(fd) && hit(Op::Close)) {
    real(fd);  // the descriptor is gone either way, as with a real delayed write error
    errno = EIO;
    return -1;
  }
  return real(fd);
}

}  // extern "C"
