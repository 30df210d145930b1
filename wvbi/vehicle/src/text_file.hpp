#pragma once
// Writes a text file through meshio's AtomicFile (checked writes, fsync, atomic rename).
#include <string>

#include "meshio/atomic_file.hpp"

namespace wvbi::vehicle::detail {

inline void write_text_atomically(const std::string& path, const std::string& text) {
  AtomicFile out(path);
  out.write(text);
  out.commit();
}

}  // namespace wvbi::vehicle::detail
