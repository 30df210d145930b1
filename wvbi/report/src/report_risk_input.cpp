// TEMPORARY (not for main): until the `aggregate` stage's reader lands (study helper), the
// aggregate input cannot be read.
#include <stdexcept>

#include "wvbi/report/report_risk.hpp"

namespace wvbi::report {
RiskData read_risk(const std::string& f) {
  throw std::runtime_error(f + ": the aggregate reader is not on this branch yet");
}
}  // namespace wvbi::report
