#include "meshio/library_locks.hpp"

namespace wvbi {

std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace wvbi
