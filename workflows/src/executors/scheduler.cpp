#include "scheduler.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <string_view>
#include <cstdio>

#include "meshio/logging.hpp"
#include "meshio/progress.hpp"

namespace wvbi::workflows::pipeline::detail {

Scheduler::Scheduler(const Pipeline& p, const Plan& plan, bool keep_going)
    : dependents_(p.tasks.size()), pending_(p.tasks.size(), 0), twin_of_(p.tasks.size(), kNone),
      keep_going_(keep_going) {
  report_.tasks.resize(p.tasks.size());
  std::map<std::string_view, std::size_t> first_with_key;
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    if (!plan.tasks[i].runs()) {
      report_.tasks[i].status = Outcome::Cached;
      continue;
    }
    ++to_run_;
    for (std::size_t d : p.tasks[i].deps) {
      if (!plan.tasks[d].runs()) continue;
      dependents_[d].push_back(i);
      ++pending_[i];
    }
    // A twin depends on its first: it is released (as cached) when the entry exists.
    const auto [first, inserted] = first_with_key.emplace(plan.tasks[i].key, i);
    if (!inserted) {
      twin_of_[i] = first->second;
      dependents_[first->second].push_back(i);
      ++pending_[i];
    }
    if (pending_[i] == 0) ready_.insert(i);
  }
}

std::optional<std::size_t> Scheduler::next() {
  if (stopped_ || ready_.empty()) return std::nullopt;
  const std::size_t t = *ready_.begin();
  ready_.erase(ready_.begin());
  ++running_;
  return t;
}

void Scheduler::skip_dependents(std::size_t task) {
  for (std::size_t d : dependents_[task]) {
    if (report_.tasks[d].status == Outcome::Skipped) continue;
    report_.tasks[d].status = Outcome::Skipped;
    ready_.erase(d);
    skip_dependents(d);
  }
}

void Scheduler::finished(std::size_t task, TaskOutcome outcome) {
  --running_;
  ++finished_;
  report_.tasks[task] = std::move(outcome);
  if (report_.tasks[task].status == Outcome::Failed) {
    skip_dependents(task);
    if (!keep_going_) stopped_ = true;
    return;
  }
  release_dependents(task);
}

void Scheduler::release_dependents(std::size_t task) {
  for (std::size_t d : dependents_[task]) {
    if (--pending_[d] != 0 || report_.tasks[d].status == Outcome::Skipped) continue;
    if (twin_of_[d] == kNone) {
      ready_.insert(d);
      continue;
    }
    // Its first twin succeeded (a failure skips the twin) and made the entry: nothing to run.
    ++finished_;
    report_.tasks[d].status = Outcome::Cached;
    release_dependents(d);
  }
}

static double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

TaskProgress::TaskProgress(std::size_t total, bool enabled)
    : total_(total), enabled_(enabled && logging::chatty() && total > 0),
      tty_(isatty(fileno(stderr)) != 0), start_(now_s()) {}

void TaskProgress::draw(std::size_t done, std::size_t running, const std::string& last) {
  const double elapsed = now_s() - start_;
  std::string eta = "-";
  if (done > 0 && done < total_)
    eta = format_duration(elapsed / static_cast<double>(done) * static_cast<double>(total_ - done));
  const std::string line =
      fmt::format("[{:>{}}/{}] {} running, {} elapsed, ETA {}{}", done,
                  fmt::format("{}", total_).size(), total_, running, format_duration(elapsed), eta,
                  last.empty() ? "" : ", " + last);
  if (tty_)
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
  else
    std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void TaskProgress::started(const std::string& id, std::size_t running) {
  if (enabled_ && tty_) draw(0, running, "started " + id);
  (void)id;
}

void TaskProgress::finished(const std::string& id, const TaskOutcome& o, std::size_t done,
                            std::size_t running) {
  if (!enabled_) return;
  if (o.status == Outcome::Failed) {
    if (tty_ && drawn_) std::fprintf(stderr, "\r\033[K");
    std::fprintf(stderr, "error: task %s failed: %s\n", id.c_str(), o.error.c_str());
  }
  draw(done, running, fmt::format("{} {} ({})", o.status == Outcome::Failed ? "failed" : "done",
                                  id, fmt::format("{:.2f} s", o.wall_s)));
}

void TaskProgress::tick(std::size_t done, std::size_t running) {
  if (enabled_ && tty_) draw(done, running, "");
}

void TaskProgress::close() {
  if (enabled_ && tty_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace wvbi::workflows::pipeline::detail
