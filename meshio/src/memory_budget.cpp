#include "meshio/memory_budget.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace wvbi::meshio {

double available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024.0;
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

std::string memory_text(double bytes) {
  if (!std::isfinite(bytes)) return "an unbounded amount";
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) {
    bytes /= 1000.0;
    ++u;
  }
  return u == 0 ? fmt::format("{:.0f} bytes", bytes) : fmt::format("{:.3g} {}", bytes, units[u]);
}

void require_memory(double bytes, const std::string& what, const std::string& hint) {
  const double available = available_memory_bytes();
  if (std::isfinite(bytes) && (available <= 0 || bytes <= available)) return;
  throw std::runtime_error(fmt::format("{} needs {} of memory, more than the {} available{}{}",
                                       what, memory_text(bytes), memory_text(available),
                                       hint.empty() ? "" : "; ", hint));
}

}  // namespace wvbi::meshio
