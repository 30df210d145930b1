#pragma once
// Statistics of the accident risk ratios over independent records (paper Sect. 6, Fig. 16):
// per wind incidence angle β the mean and standard deviation over records of the peak η_o, η_s,
// η_y (Eq. 28), how many records had an accident (η ≥ 1) or a wheel lift-off, and the critical
// β range where the mean risk is highest.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace wvbi::study {

enum class Ratio { Overturning = 0, SideSlip = 1, Yaw = 2 };  // η_o, η_s, η_y
inline constexpr std::array<const char*, 3> kRatioNames = {"eta_o", "eta_s", "eta_y"};

// The peaks of one crossing (one record at one β).
struct CrossingPeaks {
  double beta_deg = 0;
  long record = 0;
  std::array<double, 3> peak{};  // max over the crossing of η_o, η_s, η_y
  std::array<double, 3> peak_t_s{}, peak_x_m{};  // when and where (vehicle reference x) each was
  bool accident = false;         // some η ≥ 1
  bool lift_off = false;         // some wheel with F_cZ ≤ 0
};

struct AngleStatistics {
  double beta_deg = 0;
  int records = 0;
  std::array<double, 3> mean{}, stddev{};  // over records (sample standard deviation, n − 1)
  std::array<double, 3> max{};             // the largest peak over records
  int accidents = 0, lift_offs = 0;        // records with an accident / a lift-off
};

// Grouped by β (exact value), ascending. Throws std::invalid_argument if a peak is not finite
// or two crossings share (β, record).
std::vector<AngleStatistics> statistics_by_angle(const std::vector<CrossingPeaks>& crossings);

// The governing ratio of a β: max over the three means.
double governing_mean(const AngleStatistics& a);

struct CriticalRange {
  double beta_min_deg = 0, beta_max_deg = 0;  // contiguous range around the maximum
  double beta_peak_deg = 0;                   // β of the largest governing mean
  double peak_mean = 0;                       // that mean
  Ratio peak_ratio = Ratio::Overturning;      // which of the three means it is
  std::optional<double> crosswind_mean;       // governing mean at β = 90°, if 90° was computed
  // Ratio of the peak to the governing mean at β = 90° (pure cross-wind), if 90° was computed.
  std::optional<double> peak_over_crosswind;
};

// The contiguous run of angles around the maximum of `governing_mean` whose governing mean is
// at least `fraction` of the maximum (documented default 0.9). Throws on an empty input or a
// fraction outside (0, 1].
CriticalRange critical_range(const std::vector<AngleStatistics>& by_angle, double fraction);

}  // namespace wvbi::study
