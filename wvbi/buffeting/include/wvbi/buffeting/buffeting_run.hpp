#pragma once
// The bridge's response to a skew wind field without vehicles (paper Sect. 5.3): deck loads,
// modal integration, monitor histories and deck envelopes, as the `buffeting` stage runs it.

#include <vector>

#include "wvbi/aero/deck_coefficients.hpp"
#include "wvbi/buffeting/buffeting_config.hpp"
#include "wvbi/buffeting/buffeting_h5.hpp"

namespace wvbi::modal {
struct ModalBasis;
}
namespace wvbi::wind {
struct WindFile;
}

namespace wvbi::buffeting {

struct BuffetingTimings {
  double loads_s = 0, integrate_s = 0, post_s = 0;              // wall time of each phase
  double loads_cpu_s = 0, integrate_cpu_s = 0, post_cpu_s = 0;  // CPU time of the process
  RowExtremesStats extremes;                                    // how the envelope was found
};

// The node ids of a set of the basis, or an error naming the set and the available ones.
std::vector<std::int64_t> node_set(const modal::ModalBasis& basis, const std::string& name,
                                   const std::string& what);

// `deck_coeff` holds one set of coefficients per node of c.deck_set (in the set's order) or one
// for all. Throws std::invalid_argument / std::runtime_error with a clear message on bad input
// (unknown sets or nodes, damping list of the wrong length, statistics window past the end).
// Uses up to `threads` threads (force products, envelope); the result is the same bits for any
// thread count.
BuffetingResult run_buffeting(const BuffetingConfig& c, const modal::ModalBasis& basis,
                              const wind::WindFile& wind,
                              const std::vector<aero::DeckCoefficients>& deck_coeff,
                              BuffetingTimings* timings = nullptr, int threads = 1);

}  // namespace wvbi::buffeting
