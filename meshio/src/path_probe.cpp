#include "meshio/path_probe.hpp"

#include <system_error>

namespace wvbi {

PathProbe probe_path(const std::filesystem::path& path) {
  PathProbe p;
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec) {
    // ENOENT and ENOTDIR (a file used as a directory) mean "nothing there"; anything else is a
    // real problem the user must see.
    if (ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory) return p;
    p.kind = PathKind::inaccessible;
    p.reason = ec.message();
    return p;
  }
  switch (st.type()) {
    case std::filesystem::file_type::not_found: p.kind = PathKind::missing; break;
    case std::filesystem::file_type::regular: p.kind = PathKind::file; break;
    case std::filesystem::file_type::directory: p.kind = PathKind::directory; break;
    default: p.kind = PathKind::other;
  }
  return p;
}

std::string path_problem(const std::filesystem::path& path, const PathProbe& probe,
                         const std::string& what) {
  const std::string named = what + " '" + path.string() + "'";
  switch (probe.kind) {
    case PathKind::inaccessible: return "cannot access " + named + ": " + probe.reason;
    case PathKind::directory: return named + " is a directory, not a file";
    case PathKind::other: return named + " is not a regular file";
    default: return named + " does not exist";
  }
}

}  // namespace wvbi
