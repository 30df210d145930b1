#pragma once
// The risk aggregate as the report uses it (paper Sect. 6, Fig. 16), read through the `aggregate`
// stage's own reader.

#include <string>
#include <vector>

#include "wvbi/study/risk_statistics.hpp"

namespace wvbi::report {

struct RiskData {
  std::string vehicle;
  double critical_fraction = 0;
  std::vector<study::CrossingPeaks> crossings;
  std::vector<study::AngleStatistics> by_angle;
  study::CriticalRange critical;
};

RiskData read_risk(const std::string& aggregate_file);

// What the study finds about the wind incidence angle, as sentences, with the paper's values
// beside them (Sect. 6: critical β from 40° to 70°, η_y, η_s, η_o 25 %, 28 %, 45 % above the
// cross-wind values, no accident at β ≥ 90°). Reported as found, never adjusted.
std::vector<std::string> risk_findings(const RiskData& r);

}  // namespace wvbi::report
