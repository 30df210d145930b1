#pragma once
// Which task may start next: the dependency bookkeeping shared by the local and MPI executors.
// Not thread-safe (callers hold their own lock). Ready tasks start in task order.
// Tasks of one run with the same key (identical work under different step names or matrix
// labels) are computed once: a later twin waits for the first and then takes its store entry
// (reported cached); it never starts.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "workflows/pipeline/executor.hpp"

namespace wvbi::workflows::pipeline::detail {

class Scheduler {
 public:
  Scheduler(const Pipeline& p, const Plan& plan, bool keep_going);

  std::optional<std::size_t> next();  // marks it running
  void finished(std::size_t task, TaskOutcome outcome);
  bool done() const { return running_ == 0 && (ready_.empty() || stopped_); }
  std::size_t running() const { return running_; }
  std::size_t to_run() const { return to_run_; }
  std::size_t finished_count() const { return finished_; }

  RunReport& report() { return report_; }

 private:
  void skip_dependents(std::size_t task);
  void release_dependents(std::size_t task);

  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  std::vector<std::vector<std::size_t>> dependents_;
  std::vector<std::size_t> pending_;  // unfinished dependencies per task
  std::vector<std::size_t> twin_of_;  // the first task of the run with the same key, or kNone
  std::set<std::size_t> ready_;
  RunReport report_;
  bool keep_going_;
  bool stopped_ = false;
  std::size_t running_ = 0, to_run_ = 0, finished_ = 0;
};

// One line of progress: "[ 12/40] 2 running, 0:12 elapsed, ETA 0:30".
class TaskProgress {
 public:
  TaskProgress(std::size_t total, bool enabled);
  void started(const std::string& id, std::size_t running);
  void finished(const std::string& id, const TaskOutcome& o, std::size_t done, std::size_t running);
  void tick(std::size_t done, std::size_t running);  // redraw on a terminal
  void close();

 private:
  void draw(std::size_t done, std::size_t running, const std::string& last);
  std::size_t total_;
  bool enabled_, tty_;
  double start_;
  bool drawn_ = false;
};

}  // namespace wvbi::workflows::pipeline::detail
