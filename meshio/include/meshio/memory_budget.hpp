#pragma once
// Up-front memory estimates (issue 10): a task that cannot fit is refused before it allocates,
// with both figures ("this wind field needs 2.3 TB ... 20 GB are available"), instead of ending
// in std::bad_alloc or the OOM killer half-way.
#include <cstddef>
#include <string>

namespace wvbi::meshio {

// Memory the kernel says a new allocation can get without swapping: MemAvailable of
// /proc/meminfo, or the physical memory where that is missing. Bytes.
double available_memory_bytes();

// "2.3 TB", "512 MB": decimal units, three significant digits.
std::string memory_text(double bytes);

// Throws std::runtime_error "WHAT needs N of memory, more than the M available; HINT" when
// `bytes` exceeds the available memory (or is not finite).
void require_memory(double bytes, const std::string& what, const std::string& hint);

}  // namespace wvbi::meshio
