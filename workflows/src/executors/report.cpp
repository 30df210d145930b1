// What the user reads after (or instead of) a run: the dry-run plan, the summary table, the
// failures with their logs; and the lock file written from the store.
#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "meshio/progress.hpp"
#include "workflows/pipeline/canonical.hpp"
#include "workflows/pipeline/executor.hpp"
#include "workflows/pipeline/plan_cache.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

// Task times are often well under a second: show them with two decimals below a minute.
static std::string seconds(double s) {
  return s < 60 ? fmt::format("{:.2f} s", s) : format_duration(s);
}

void update_lock(const Pipeline& p, const Plan& plan, const Store& store, const LockFile& old) {
  // Fast path of a no-op run: every task cached, and the store's index knows that the lock file
  // (unchanged since) lists exactly these task ids and keys. Then it is not even parsed.
  std::string listing = p.name + "\n";
  bool all_cached = true;
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    all_cached = all_cached && plan.tasks[i].reason == Reason::Cached;
    listing += p.tasks[i].id + ' ' + plan.tasks[i].key + '\n';
  }
  const std::string digest = sha256_hex(listing);
  if (all_cached && store.lock_is_current(p.lock_file, digest)) return;

  std::vector<std::pair<std::string, YAML::Node>> entries;
  bool unchanged = old.pipeline() == p.name;
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    const Task& t = p.tasks[i];
    const std::string& key = plan.tasks[i].key;
    const bool cached = plan.tasks[i].reason == Reason::Cached;  // checked by make_plan
    if (!cached && !store.has(key)) continue;
    const YAML::Node* prev = old.find(t.id);
    YAML::Node entry;
    if (prev && old.key_of(t.id) == key && cached) {
      entry = *prev;  // unchanged: no need to read the manifest again
    } else {
      entry = store.read_manifest(key);
      entry["task"] = t.id;  // an entry may be shared by identical tasks of other steps
      entry["step"] = p.step_of(t).name;
      unchanged = false;
    }
    entries.emplace_back(t.id, entry);
  }
  // A no-op run leaves the lock file alone (and fast: no 1000-entry YAML to emit).
  if (!(unchanged && entries.size() == old.tasks().size()))
    write_lock(p.lock_file, p.name, entries);
  if (entries.size() == p.tasks.size()) store.remember_lock(p.lock_file, digest);
}

void print_dry_run(std::FILE* out, const Pipeline& p, const Plan& plan) {
  std::size_t width = 4;
  for (const auto& t : p.tasks) width = std::max(width, t.id.size());
  std::fprintf(out, "%s: %zu of %zu tasks would run\n", p.name.c_str(), plan.to_run(),
               p.tasks.size());
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    const TaskPlan& tp = plan.tasks[i];
    const std::string why = tp.detail.empty() ? reason_name(tp.reason)
                                              : fmt::format("{} ({})", reason_name(tp.reason), tp.detail);
    std::fputs(fmt::format("  {:<6}  {:<{}}  {}  {}\n", tp.runs() ? "run" : "skip", p.tasks[i].id,
                           width, tp.key.substr(0, 12), why)
                   .c_str(),
               out);
  }
}

static std::string tail_lines(const fs::path& file, std::size_t n) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string s;
  for (std::size_t i = lines.size() > n ? lines.size() - n : 0; i < lines.size(); ++i)
    s += "    | " + lines[i] + "\n";
  return s;
}

namespace {

struct SummaryRow {
  std::string name, kind;
  std::size_t tasks = 0;
  std::size_t n[5] = {};  // per Outcome
  double time = 0;
};

// The summary table: one row per step and the total.
void print_table(std::FILE* out, const std::vector<SummaryRow>& rows, std::size_t tasks,
                        double elapsed_s) {
  std::size_t width = 5;
  for (const auto& r : rows) width = std::max(width, r.name.size());
  std::string table = fmt::format("{:<{}}  {:<8} {:>6} {:>6} {:>7} {:>7} {:>8}  {}\n", "step",
                                  width, "kind", "tasks", "ran", "cached", "failed", "skipped",
                                  "task time");
  std::size_t tot[5] = {};
  double tot_time = 0;
  for (const auto& r : rows) {
    for (int k = 0; k < 5; ++k) tot[k] += r.n[k];
    tot_time += r.time;
    table += fmt::format("{:<{}}  {:<8} {:>6} {:>6} {:>7} {:>7} {:>8}  {}\n", r.name, width, r.kind,
                         r.tasks, r.n[1], r.n[0], r.n[2], r.n[3] + r.n[4], seconds(r.time));
  }
  table += fmt::format("{:<{}}  {:<8} {:>6} {:>6} {:>7} {:>7} {:>8}  {} (elapsed {})\n", "total",
                       width, "", tasks, tot[1], tot[0], tot[2], tot[3] + tot[4],
                       seconds(tot_time), seconds(elapsed_s));
  std::fputs(table.c_str(), out);
}

}  // namespace

void print_cached_summary(std::FILE* out, const CachedPlan& plan) {
  std::vector<SummaryRow> rows;
  for (const auto& s : plan.steps) {
    SummaryRow r{s.name, s.kind, s.tasks, {}, 0};
    r.n[static_cast<int>(Outcome::Cached)] = s.tasks;
    rows.push_back(std::move(r));
  }
  print_table(out, rows, plan.tasks.size(), 0.0);
}

void print_summary(std::FILE* out, const Pipeline& p, const Plan& plan, const RunReport& report,
                   const Store& store) {
  std::vector<SummaryRow> rows;
  std::size_t not_run[2] = {};  // skipped, stopped
  for (const auto& s : p.steps) {
    SummaryRow r{s.name, s.kind, s.tasks.size(), {}, 0};
    for (std::size_t ti : s.tasks) {
      const auto& o = report.tasks[ti];
      r.n[static_cast<int>(o.status)]++;
      if (o.status == Outcome::Ran || o.status == Outcome::Failed) r.time += o.wall_s;
    }
    not_run[0] += r.n[3];
    not_run[1] += r.n[4];
    rows.push_back(std::move(r));
  }
  print_table(out, rows, p.tasks.size(), report.elapsed_s);
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    const auto& o = report.tasks[i];
    if (o.status != Outcome::Failed) continue;
    const fs::path log = store.log_file(plan.tasks[i].key);
    std::fputs(fmt::format("\nFAILED {}: {}\n  log: {}\n{}", p.tasks[i].id, o.error, log.string(),
                           tail_lines(log, 15))
                   .c_str(),
               out);
  }
  if (not_run[0] + not_run[1] > 0)
    std::fprintf(out, "\n%zu task(s) did not run because of failures%s\n", not_run[0] + not_run[1],
                 not_run[1] ? " (use --keep-going to run the independent ones)" : "");
}

}  // namespace wvbi::workflows::pipeline
