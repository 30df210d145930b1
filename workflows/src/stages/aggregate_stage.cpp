// Stage kind `aggregate`: the peak risk ratios of a study's crossings gathered over records and
// angles (paper Sect. 6, Fig. 16), written as aggregate.h5 (docs/formats.md "Risk aggregate").
#include <spdlog/spdlog.h>

#include <any>
#include <cstdio>
#include <memory>

#include "meshio/atomic_file.hpp"
#include "workflows/stage.hpp"
#include "wvbi/study/aggregate.hpp"

namespace wvbi::workflows {

namespace {

class AggregateStage final : public Stage {
 public:
  std::string kind() const override { return "aggregate"; }
  std::string code_version() const override { return "aggregate-1"; }
  std::string summary() const override {
    return "risk ratios over records and angles: mean, sigma, accidents, critical beta range";
  }
  std::string help() const override {
    return "Aggregate the accident risk ratios of a study (paper Sect. 6, Fig. 16): for every wind\n"
           "incidence angle beta, the mean and standard deviation over records of the peak\n"
           "eta_o, eta_s, eta_y (Eq. 28) of the vbi runs, the number of records with an accident\n"
           "(eta >= 1) or a wheel lift-off, and the critical beta range.\n"
           "Input: runs ({from: STEP, over: [beta_deg, record]} in a pipeline, or a list of\n"
           "run.h5 files), vehicle, critical_fraction (keys in docs/study.md).\n"
           "Output: HDF5 (docs/formats.md \"Risk aggregate\"); prints the per-beta table; --csv\n"
           "writes it (in a pipeline: `wvbi regress PIPELINE --csv DIR`).\n"
           "Examples:\n"
           "  wvbi aggregate risk.yaml -o risk.h5 --csv risk.csv   # runs: [run_45_0.h5, ...]\n"
           "  wvbi run examples/skew-study/small.yaml              # as the step `risk`";
  }
  std::string csv_help() const override { return "Also write the per-beta table as CSV (docs/formats.md)"; }
  std::vector<std::filesystem::path> extra_outputs(const std::filesystem::path&,
                                                   const Extras& e) const override {
    if (e.csv.empty()) return {};
    return {e.csv};
  }
  void after_standalone(const std::filesystem::path& output, const Extras& e) const override {
    const std::string csv = study::format_aggregate_csv(study::read_aggregate_file(output.string()));
    std::fputs(csv.c_str(), stdout);
    if (!e.csv.empty()) {
      write_file_atomically(e.csv, csv);
      spdlog::info("aggregate: wrote {}", e.csv);
    }
  }
  bool uses_seed() const override { return false; }

  ParsedParams parse(const YAML::Node& params, const std::string& file,
                     const std::filesystem::path& base_dir, Diagnostics& diag) const override {
    ParsedParams out;
    const std::filesystem::path base =
        base_dir.empty() ? std::filesystem::current_path() : std::filesystem::absolute(base_dir);
    study::AggregateConfig c = study::parse_aggregate_config(params, file, base, diag);
    out.canonical = study::canonical_yaml(c);
    if (!c.runs_step.empty()) out.references.push_back(c.runs_step);
    for (const auto& f : c.run_files) out.input_files.push_back(f);
    out.config = std::move(c);
    return out;
  }

  void run(const ParsedParams& params, const StageContext& ctx) const override {
    const auto& c = std::any_cast<const study::AggregateConfig&>(params.config);
    std::vector<std::filesystem::path> runs = c.run_files;
    if (!c.runs_step.empty()) {
      if (const auto set = ctx.input_sets.find(c.runs_step); set != ctx.input_sets.end())
        runs = set->second;
      else if (const auto one = ctx.inputs.find(c.runs_step); one != ctx.inputs.end())
        runs = {one->second};
      else
        throw std::runtime_error("aggregate: runs.from '" + c.runs_step +
                                 "' is not a step of this pipeline");
    }
    const study::Aggregate a = study::aggregate_runs(runs, c);
    spdlog::info("aggregate: {} crossings at {} angles of vehicle '{}'; critical beta {}..{} deg "
                 "(largest mean {} = {:.4g} at {} deg)",
                 a.crossings.size(), a.by_angle.size(), a.vehicle, a.critical.beta_min_deg,
                 a.critical.beta_max_deg,
                 study::kRatioNames[static_cast<std::size_t>(a.critical.peak_ratio)],
                 a.critical.peak_mean, a.critical.beta_peak_deg);
    spdlog::info("aggregate: per beta (CSV)\n{}", study::format_aggregate_csv(a));
    study::write_aggregate_file(ctx.output.string(), a, ctx.provenance);
  }
};

}  // namespace

std::unique_ptr<Stage> make_aggregate_stage() { return std::make_unique<AggregateStage>(); }

}  // namespace wvbi::workflows
