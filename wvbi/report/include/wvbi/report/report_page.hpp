#pragma once
// The `report` stage's page (docs/report.md): reads each input with its producer's reader, makes
// the figures of paper Figs. 8, 12, 14, 15 and 16, the findings, a table of every parameter of
// every input and the provenance, and renders one self-contained HTML page
// (wvbi/study/html_report.hpp: inline SVG, no network, no JavaScript).

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "wvbi/report/report_config.hpp"

namespace wvbi::report {

// One input of the page: its key in the configuration, what to call it (the step name or the
// file name) and its file(s): several for a fan-in ({from: STEP, over: VAR}).
struct ResolvedInput {
  std::string key;
  std::string label;
  std::vector<std::filesystem::path> files;
};

struct ReportInputs {
  std::optional<ResolvedInput> aggregate, vbi, wind, modal;
  std::vector<ResolvedInput> buffeting, extra_steps;
};

// The report's own provenance: the tool, its revision, its task key in a pipeline ("" when run
// alone), its canonical parameters.
struct ReportProvenance {
  std::string tool_version, git_revision, task_key;
  YAML::Node canonical;
};

// The whole page. Throws std::runtime_error naming the file for an input that cannot be read or
// does not fit (a vehicle that is not in the run, a wind node that is not in the field, ...).
std::string build_report(const ReportConfig& c, const ReportInputs& in, const ReportProvenance& own);

}  // namespace wvbi::report
