#pragma once
// What is at a path a user named, without throwing. std::filesystem's throwing queries turn a
// name too long for the kernel, a loop of symbolic links or a directory without permission into
// std::filesystem::filesystem_error, which escapes a parser as a crash instead of an error at the
// key's line; every check of a path taken from an input goes through probe_path().

#include <filesystem>
#include <string>

namespace wvbi {

enum class PathKind { missing, file, directory, other, inaccessible };

struct PathProbe {
  PathKind kind = PathKind::missing;
  std::string reason;  // the system's reason when inaccessible (e.g. "File name too long")
  bool is_file() const { return kind == PathKind::file; }
  bool exists() const { return kind != PathKind::missing && kind != PathKind::inaccessible; }
};

PathProbe probe_path(const std::filesystem::path& path);

// Why a probe found no usable file, naming the path as `what` (e.g. "included file"):
// "included file 'P' does not exist", "cannot access included file 'P': File name too long",
// "... is a directory, not a file", "... is not a regular file".
std::string path_problem(const std::filesystem::path& path, const PathProbe& probe,
                         const std::string& what = "file");

}  // namespace wvbi
