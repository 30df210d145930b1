#pragma once
// `wvbi regress` (docs/study.md): the key figures of a run pipeline's outputs (wvbi/study
// key_figures) against a stored baseline. Prints to stdout; returns the process exit code.

#include <filesystem>

#include "workflows/pipeline/stage_registry.hpp"

namespace wvbi::workflows::pipeline {

struct RegressRequest {
  std::filesystem::path pipeline;   // a pipeline whose tasks are in its store
  std::filesystem::path baseline;   // YAML (wvbi/study/regression.hpp); empty: only --csv
  bool update = false;              // write the baseline from the results instead
  bool all_rows = false;            // print every figure, not only the failing ones
  std::filesystem::path csv_dir;    // if set: key_figures.csv and one CSV per aggregate task
};
// 0: no regression (or baseline written); 1: a figure drifted, is missing or not finite, or a
// task has no output yet.
int regress_results(const RegressRequest& req, const StageRegistry& stages);

}  // namespace wvbi::workflows::pipeline
