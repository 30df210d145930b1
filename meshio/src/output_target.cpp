#include "meshio/output_target.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace wvbi {

namespace fs = std::filesystem;

namespace {

const char* kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a FIFO";
  if (S_ISSOCK(m)) return "a socket";
  if (S_ISLNK(m)) return "a symbolic link";
  return "not a regular file";
}

[[noreturn]] void refuse(const fs::path& target, const std::string& why) {
  throw std::runtime_error(fmt::format("cannot write '{}': {}", target.string(), why));
}

}  // namespace

void check_output_target(const fs::path& target, const std::vector<fs::path>& inputs, bool force) {
  if (target.empty()) refuse(target, "empty output path");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  struct stat ds {};
  if (::stat(dir.c_str(), &ds) != 0)
    refuse(target, fmt::format("its directory '{}' does not exist ({})", dir.string(),
                               std::strerror(errno)));
  if (!S_ISDIR(ds.st_mode)) refuse(target, fmt::format("'{}' is not a directory", dir.string()));
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    refuse(target, fmt::format("its directory '{}' is not writable ({})", dir.string(),
                               std::strerror(errno)));
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) {
    if (errno == ENOENT) return;  // a new file
    refuse(target, std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode))
    refuse(target, fmt::format("it is {}; wvbi only replaces regular files (the output is "
                               "written to a temporary and renamed over the target)",
                               kind_of(st.st_mode)));
  for (const auto& in : inputs) {
    struct stat is {};
    if (::stat(in.c_str(), &is) == 0 && is.st_dev == st.st_dev && is.st_ino == st.st_ino)
      refuse(target, fmt::format("it is the input file '{}' of this command", in.string()));
  }
  if (!force && (st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0)
    refuse(target, "it is read-only; pass --force to replace it");
  if (!force && ::access(target.c_str(), W_OK) != 0)
    refuse(target, fmt::format("it is not writable by you ({}); pass --force to replace it",
                               std::strerror(errno)));
}

}  // namespace wvbi
