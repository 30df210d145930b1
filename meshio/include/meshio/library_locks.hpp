#pragma once
// The process-wide lock for the FFTW planner (plan creation and destruction; executing a plan is
// thread-safe), shared by every FFTW user (wind, road, ...). The pipeline's local executor runs
// several tasks as threads of one process, so two planning tasks would otherwise corrupt the
// heap. HDF5 has its own process-wide lock, h5::lock() in meshio/h5io.hpp.

#include <mutex>

namespace wvbi {

std::mutex& fftw_planner_mutex();

}  // namespace wvbi
