#include "meshio/input_limits.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace wvbi::limits {

std::string quote(const std::string& text) {
  if (text.size() <= quoted_chars) return text;
  return fmt::format("{}... ({} characters)", text.substr(0, quoted_chars), text.size());
}

bool is_plain_name(const std::string& s, const char* extra, bool identifier) {
  if (s.empty() || s.size() > yaml_key_chars) return false;
  const auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); };
  if (identifier && !letter(s[0]) && s[0] != '_') return false;
  for (const char c : s)
    if (!letter(c) && !(c >= '0' && c <= '9') && !std::strchr(extra, c)) return false;
  return true;
}

}  // namespace wvbi::limits

namespace wvbi::meshio {

namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string size_text(std::size_t bytes) {
  if (bytes >= (1u << 30))
    return fmt::format("{:.3g} GiB ({} bytes)", bytes / double(1u << 30), bytes);
  if (bytes >= (1u << 20))
    return fmt::format("{:.3g} MiB ({} bytes)", bytes / double(1u << 20), bytes);
  return fmt::format("{} bytes", bytes);
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string input_file_problem(const std::string& path, std::size_t max_bytes, const char* what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return std::strerror(errno);  // the caller says what it could not open (tests pin that text)
  if (!S_ISREG(st.st_mode))
    return fmt::format("the {} is {}: wvbi reads regular files only", what, kind_of(st.st_mode));
  if (static_cast<std::size_t>(st.st_size) > max_bytes)
    return fmt::format("the {} is {}, more than the {} a {} may have", what,
                       size_text(static_cast<std::size_t>(st.st_size)), size_text(max_bytes), what);
  return "";
}

std::string read_input_file(const std::string& path, std::size_t max_bytes, const char* what) {
  const SourceLocation at{path, 0, 0};
  // O_NONBLOCK: opening a FIFO for reading must not wait for a writer before fstat refuses it.
  Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) throw SourceError(at, fmt::format("cannot open the {}: {}", what, std::strerror(errno)));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0)
    throw SourceError(at, fmt::format("cannot read the {}: {}", what, std::strerror(errno)));
  if (!S_ISREG(st.st_mode))
    throw SourceError(at, fmt::format("the {} is {}: wvbi reads regular files only", what,
                                      kind_of(st.st_mode)));
  const auto declared = static_cast<std::size_t>(st.st_size);
  if (declared > max_bytes)
    throw SourceError(at, fmt::format("the {} is {}, more than the {} a {} may have", what,
                                      size_text(declared), size_text(max_bytes), what));
  // Back to blocking reads for a regular file (O_NONBLOCK has no effect on them, but be plain).
  ::fcntl(f.fd, F_SETFL, ::fcntl(f.fd, F_GETFL) & ~O_NONBLOCK);
  // Read the declared size in place, then on in chunks until end of file: a file that reports
  // 0 bytes (/proc) or grows while it is read is still bounded by max_bytes.
  std::string text(declared, '\0');
  std::size_t have = 0;
  char chunk[65536];
  for (;;) {
    const bool in_place = have < text.size();
    char* dst = in_place ? text.data() + have : chunk;
    const std::size_t room = in_place ? text.size() - have : sizeof chunk;
    const ssize_t n = ::read(f.fd, dst, room);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw SourceError(at, fmt::format("cannot read the {}: {}", what, std::strerror(errno)));
    }
    if (n == 0) break;
    if (!in_place) text.append(chunk, static_cast<std::size_t>(n));
    have += static_cast<std::size_t>(n);
    if (have > max_bytes)
      throw SourceError(at, fmt::format("the {} is more than the {} a {} may have (it grew "
                                        "while it was read)", what, size_text(max_bytes), what));
  }
  text.resize(have);
  return text;
}

}  // namespace wvbi::meshio
