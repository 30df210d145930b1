#include "commands.hpp"
#include "workflows/pipeline/regress.hpp"

namespace wvbi::app {

void add_regress_command(CLI::App& app, CommandSet& set) {
  auto* cmd = app.add_subcommand(
      "regress",
      "Compare the key figures of a pipeline's results (modal frequencies, wind statistics, road\n"
      "roughness, peak deck responses and risk ratios of every crossing, eta mean/std per beta\n"
      "and the critical beta range of every aggregate; docs/study.md) with a stored baseline,\n"
      "each with its own tolerance: |current - baseline| <= abs_tol + rel_tol |baseline|.\n"
      "Prints a table of the drifts; exit status 1 if a figure drifted, is missing or is not\n"
      "finite, or a task of the pipeline has no output yet. --update writes the baseline from the\n"
      "results instead (tolerances edited in an existing baseline are kept). Without --baseline,\n"
      "only the CSV files of --csv are written.\n"
      "Examples:\n"
      "  wvbi regress examples/skew-study/small.yaml --baseline examples/skew-study/small-baseline.yaml\n"
      "  wvbi regress study.yaml --baseline base.yaml --update --csv results/");
  auto req = std::make_shared<workflows::pipeline::RegressRequest>();
  auto pipeline = std::make_shared<std::string>();
  auto baseline = std::make_shared<std::string>();
  auto csv = std::make_shared<std::string>();
  cmd->add_option("results", *pipeline, "The pipeline YAML file whose results (store) are compared")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--baseline", *baseline, "Baseline YAML file (without it: only --csv)");
  cmd->add_flag("--update", req->update, "Write the baseline from the results");
  cmd->add_flag("--all", req->all_rows, "Print every figure, not only the failing ones");
  cmd->add_option("--csv", *csv, "Also write DIR/key_figures.csv and DIR/<aggregate task>.csv");
  cmd->callback([&set, req, pipeline, baseline, csv] {
    if (baseline->empty() && csv->empty()) throw CLI::ValidationError("regress", "give --baseline FILE, --csv DIR or both");
    if (baseline->empty() && req->update) throw CLI::ValidationError("regress", "--update needs --baseline FILE");
    req->pipeline = *pipeline;
    req->baseline = *baseline;
    req->csv_dir = *csv;
    set.selected = [req] {
      return workflows::pipeline::regress_results(*req, workflows::pipeline::StageRegistry::builtin());
    };
  });
}

}  // namespace wvbi::app
