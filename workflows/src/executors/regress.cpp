// `wvbi regress`: the key figures of a pipeline's outputs against a stored baseline
// (docs/study.md). The figures themselves are defined next to the formats they read
// (wvbi/study/key_figures.hpp); this file only walks the pipeline's tasks in the store.
#include <fmt/format.h>

#include <filesystem>
#include <set>

#include "meshio/atomic_file.hpp"
#include "meshio/path_probe.hpp"
#include "workflows/pipeline/executor.hpp"
#include "workflows/pipeline/regress.hpp"
#include "wvbi/study/aggregate.hpp"
#include "wvbi/study/key_figures.hpp"
#include "wvbi/study/regression.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

namespace {

// "risk[speed_kmh=-64.4]" -> "risk_speed_kmh=-64.4": a file name without brackets or commas.
std::string file_stem_of(const std::string& task_id) {
  std::string s;
  for (char c : task_id) {
    if (c == '[' || c == ',') s += '_';
    else if (c != ']') s += c;
  }
  return s;
}

}  // namespace

int regress_results(const RegressRequest& req, const StageRegistry& stages) {
  const Pipeline p = load_pipeline_or_throw(req.pipeline, stages);
  const Store store(p.store_dir);
  const LockFile lock = read_lock(p.lock_file);
  const Plan plan = make_plan(p, store, lock, {});
  std::vector<study::KeyFigure> figures;
  std::vector<std::string> pending;
  std::vector<std::pair<std::string, fs::path>> aggregates;  // task id, output
  // A task with the key of an earlier one is the same computation under another name (a sample
  // of a sweep written out for a report): its figures are those of the first, not listed twice.
  std::set<std::string> seen_keys;
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    const Task& t = p.tasks[i];
    const std::string& kind = p.step_of(t).kind;
    if (!study::has_key_figures(kind) || !seen_keys.insert(plan.tasks[i].key).second) continue;
    if (plan.tasks[i].runs()) {
      pending.push_back(t.id);
      continue;
    }
    const fs::path out = store.verified_output(plan.tasks[i].key);
    auto f = study::key_figures(kind, out.string(), t.id);
    figures.insert(figures.end(), f.begin(), f.end());
    if (kind == "aggregate") aggregates.emplace_back(t.id, out);
  }
  store.save_index();
  if (!pending.empty()) {
    std::fprintf(stderr, "regress: %zu task(s) of %s have no output yet (first: %s); run `wvbi run %s` first\n",
                 pending.size(), p.name.c_str(), pending.front().c_str(), req.pipeline.string().c_str());
    return 1;
  }
  if (!req.csv_dir.empty()) {
    fs::create_directories(req.csv_dir);
    write_file_atomically(req.csv_dir / "key_figures.csv", study::format_key_figures_csv(figures));
    for (const auto& [id, out] : aggregates) {
      const fs::path csv = req.csv_dir / (file_stem_of(id) + ".csv");
      write_file_atomically(csv, study::format_aggregate_csv(study::read_aggregate_file(out.string())));
      std::printf("regress: wrote %s\n", csv.string().c_str());
    }
    std::printf("regress: wrote %s (%zu figures)\n", (req.csv_dir / "key_figures.csv").string().c_str(),
                figures.size());
  }
  if (req.baseline.empty()) return 0;  // export only
  if (req.update) {
    std::vector<study::KeyFigure> previous;
    if (probe_path(req.baseline).exists()) previous = study::read_baseline(req.baseline.string());
    study::write_baseline(req.baseline.string(), figures, previous);
    std::printf("regress: wrote %zu figures of %s to %s (tolerances of %zu existing figures kept)\n",
                figures.size(), p.name.c_str(), req.baseline.string().c_str(), previous.size());
    return 0;
  }
  const std::vector<study::KeyFigure> baseline = study::read_baseline(req.baseline.string());
  const std::vector<study::FigureDrift> drifts = study::compare(figures, baseline);
  std::size_t ok = 0, failing = 0, added = 0;
  for (const auto& d : drifts) {
    if (d.status == study::DriftStatus::Ok) ++ok;
    else if (d.status == study::DriftStatus::New) ++added;
    else ++failing;
  }
  const bool regression = study::is_regression(drifts);
  std::fputs(study::drift_table(drifts, !req.all_rows && (regression || drifts.size() > 40)).c_str(), stdout);
  std::printf("regress %s against %s: %zu figures ok, %zu failing, %zu new (not in the baseline)%s\n",
              p.name.c_str(), req.baseline.string().c_str(), ok, failing, added,
              regression ? ": REGRESSION" : "");
  return regression ? 1 : 0;
}

}  // namespace wvbi::workflows::pipeline
