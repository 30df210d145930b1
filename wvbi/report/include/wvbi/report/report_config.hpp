#pragma once
// The `report` stage's parameters (keys in docs/report.md): which step outputs the page shows —
// the risk aggregate (paper Fig. 16), one crossing (Fig. 15), its wind field (Figs. 8, 12), the
// modal basis, buffeting runs (Fig. 14) — and how the wind statistics are estimated.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "meshio/diagnostics.hpp"
#include "meshio/input_ref.hpp"

namespace wvbi::report {

// An input given as {from: FILE_OR_STEP}: a file (resolved against the configuration's
// directory) or the output of a pipeline step (one file, or every file of a fan-in
// {from: STEP, over: VAR}).
using InputRef = config::InputRef;  // meshio/input_ref.hpp

struct SpectraConfig {
  std::optional<long long> node;                 // node id in the wind file; default: mid-deck
  std::optional<std::pair<long long, long long>> pair;  // default: node and the next one in x
  std::optional<double> segment_s;               // Welch segment; default: wind::default_welch_segment
  double overlap = 0.5;
};

struct ReportConfig {
  std::string title = "wvbi study report";
  InputRef aggregate, vbi, wind, modal;
  std::vector<InputRef> buffeting;      // one or several runs (or fan-ins), Fig. 14
  std::vector<InputRef> extra_steps;    // further outputs whose parameters the page lists
  std::optional<std::string> vehicle;   // which vehicle of the vbi run (default: the only one)
  SpectraConfig spectra;

  // Every reference in key order (for ParsedParams::references / input_files).
  std::vector<const InputRef*> all_inputs() const;
};

// Errors go into `diag` as file:line:col; unknown keys with did-you-mean.
ReportConfig parse_report_config(const YAML::Node& params, const std::string& file,
                                 const std::filesystem::path& base_dir, Diagnostics& diag);
// Every default filled in (hashed into the task key).
YAML::Node canonical_yaml(const ReportConfig& c);

}  // namespace wvbi::report
