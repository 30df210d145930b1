#pragma once
// What the study finds about the wind incidence angle (paper Sect. 6, Fig. 16), from the risk
// aggregate as the `aggregate` stage's own reader returns it (study::read_aggregate_file).

#include <string>
#include <vector>

#include "wvbi/study/aggregate.hpp"

namespace wvbi::report {

// As sentences, with the paper's values beside them (Sect. 6: critical β from 40° to 70°, η_y,
// η_s, η_o 25 %, 28 %, 45 % above the cross-wind values, no accident at β ≥ 90°). Reported as
// found, never adjusted.
std::vector<std::string> risk_findings(const study::Aggregate& a);

}  // namespace wvbi::report
