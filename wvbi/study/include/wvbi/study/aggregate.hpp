#pragma once
// The `aggregate` stage's core (paper Sect. 6, Fig. 16): the peak risk ratios of every crossing
// of a study, read from the `vbi` runs, grouped by the wind incidence angle β of the wind field
// each run used; per β the mean ± σ over records, the accident and lift-off counts, and the
// critical β range. Layout of aggregate.h5 and its CSV: docs/formats.md "Risk aggregate".

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "meshio/diagnostics.hpp"
#include "meshio/h5io.hpp"
#include "wvbi/study/risk_statistics.hpp"

namespace wvbi::study {

struct AggregateConfig {
  std::string runs_step;                         // {from: STEP, over: ...} in a pipeline
  std::vector<std::filesystem::path> run_files;  // or explicit run.h5 files
  std::optional<std::string> vehicle;            // which vehicle of each run (its name); required
                                                 // when a run has more than one
  double critical_fraction = 0.9;                // see critical_range()
};

AggregateConfig parse_aggregate_config(const YAML::Node& params, const std::string& file,
                                       const std::filesystem::path& base_dir, Diagnostics& diag);
YAML::Node canonical_yaml(const AggregateConfig& c);

struct Aggregate {
  std::string vehicle;
  double vehicle_speed_kmh = 0;  // signed, the same in every run
  double mu_c = 0.7;             // the same in every run
  double critical_fraction = 0.9;
  std::vector<CrossingPeaks> crossings;  // one per run, sorted by (β, record)
  std::vector<AngleStatistics> by_angle;
  CriticalRange critical;
};

// The peaks of one run as a crossing of the study. Throws std::runtime_error naming `file` for
// a run without the chosen vehicle, one whose vehicle never reached the deck, or one that does
// not record the β and record of its wind field.
struct RunPeaks {
  CrossingPeaks peaks;
  std::string vehicle;
  double speed_kmh = 0, mu_c = 0;
};
RunPeaks read_run_peaks(const std::filesystem::path& file, const std::optional<std::string>& vehicle);

// Reads every run and aggregates. Runs with different vehicles, speeds or μ_c, and a (β, record)
// given twice, are errors naming the files.
Aggregate aggregate_runs(const std::vector<std::filesystem::path>& runs, const AggregateConfig& c);

inline const h5::Schema kAggregateSchema{"wvbi-risk-aggregate", 1};
// Published atomically (h5::OutputFile); refuses non-finite values.
void write_aggregate_file(const std::string& path, const Aggregate& a, const h5::Provenance& prov);
Aggregate read_aggregate_file(const std::string& path);
// One row per β (docs/formats.md "Risk aggregate CSV").
std::string format_aggregate_csv(const Aggregate& a);

}  // namespace wvbi::study
