// One task, start to finish: inputs verified by hash, the stage run into a private staging
// directory, output hashed, manifest written, entry published with one rename.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <fstream>

#include "meshio/atomic_file.hpp"
#include "meshio/build_info.hpp"
#include "task_log.hpp"
#include "workflows/pipeline/canonical.hpp"
#include "workflows/pipeline/executor.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Cached: return "cached";
    case Outcome::Ran: return "ran";
    case Outcome::Failed: return "FAILED";
    case Outcome::Skipped: return "skipped (upstream failed)";
    case Outcome::NotRun: return "not run";
  }
  return "?";
}

std::size_t RunReport::count(Outcome o) const {
  std::size_t n = 0;
  for (const auto& t : tasks) n += t.status == o;
  return n;
}

static void write_text(const fs::path& file, const std::string& text, bool durable) {
  fs::create_directories(file.parent_path());
  write_file_atomically(file, text, durable);
}

TaskOutcome execute_task(const Pipeline& p, const Plan& plan, std::size_t i, const Store& store,
                         int threads) {
  const Task& t = p.tasks[i];
  const Step& st = p.step_of(t);
  const TaskPlan& tp = plan.tasks[i];
  TaskOutcome outcome;
  const auto t0 = std::chrono::steady_clock::now();
  std::string log = fmt::format("task {}\nkind {} (code version {})\nkey {}\n\n", t.id, st.kind,
                                st.stage->code_version(), tp.key);
  fs::path staging;
  try {
    detail::TaskLogCapture capture(log);
    // One task runs in one process at a time; a concurrent run that made it meanwhile wins,
    // whether it still held the claim (we waited) or had already finished and released it
    // between our plan and our claim (so the store is checked again after every claim).
    const TaskClaim claim(store, tp.key);
    if (tp.reason != Reason::Forced && store.check(tp.key).good()) {
      outcome.status = Outcome::Cached;
      return outcome;
    }
    staging = store.make_staging(tp.key);
    StageContext ctx;
    ctx.output = staging / ("output" + st.stage->output_extension());
    for (const auto& [name, ti] : t.inputs) ctx.inputs[name] = store.verified_output(plan.tasks[ti].key);
    for (const auto& [name, set] : t.input_sets)
      for (std::size_t ti : set) ctx.input_sets[name].push_back(store.verified_output(plan.tasks[ti].key));
    ctx.seed = p.seed;
    ctx.threads = std::max(1, threads);
    const auto& b = build_info();
    ctx.provenance.tool_version = b.version;
    ctx.provenance.git_revision = b.git_revision;
    ctx.provenance.extra["kind"] = st.kind;
    ctx.provenance.extra["task_key"] = tp.key;
    st.stage->run(t.parsed, ctx);
    std::error_code ec;
    if (!fs::exists(ctx.output, ec))
      throw std::runtime_error(fmt::format("the '{}' stage finished without writing its output",
                                           st.kind));
    outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    YAML::Node manifest = YAML::Clone(tp.record);
    manifest["output"]["file"] = ctx.output.filename().string();
    manifest["output"]["sha256"] = sha256_file(ctx.output);
    manifest["output"]["bytes"] = static_cast<std::uint64_t>(fs::file_size(ctx.output));
    manifest["tool_version"] = b.version;
    manifest["git_revision"] = b.git_revision;
    manifest["wall_time_s"] = fmt::format("{:.3f}", outcome.wall_s);
    YAML::Emitter e;
    e << manifest;
    write_text(staging / "manifest.yaml", std::string(e.c_str()) + "\n", true);
    store.publish(staging, tp.key, tp.reason == Reason::Forced);
    staging.clear();
    outcome.status = Outcome::Ran;
    write_text(store.log_file(tp.key), log, false);
    fs::remove(store.failed_marker(tp.key), ec);
  } catch (const std::exception& ex) {
    outcome.status = Outcome::Failed;
    outcome.error = ex.what();
    outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::error_code ec;
    if (!staging.empty()) fs::remove_all(staging, ec);
    log += fmt::format("\nerror: {}\n", ex.what());
    try {
      write_text(store.log_file(tp.key), log, false);
      write_text(store.failed_marker(tp.key), ex.what() + std::string("\n"), false);
    } catch (const std::exception&) {  // the error itself is what matters; keep it
    }
  }
  return outcome;
}

}  // namespace wvbi::workflows::pipeline
