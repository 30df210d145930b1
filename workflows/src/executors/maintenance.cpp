// `wvbi status` and `wvbi gc`.
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <fstream>
#include <set>

#include "meshio/atomic_file.hpp"
#include "workflows/pipeline/executor.hpp"
#include "workflows/pipeline/run.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

int print_status(const fs::path& file, const StageRegistry& stages, bool paths) {
  const Pipeline p = load_pipeline_or_throw(file, stages);
  const Store store(p.store_dir);
  const LockFile lock = read_lock(p.lock_file);
  const Plan plan = make_plan(p, store, lock, {});
  std::size_t width = 4;
  for (const auto& t : p.tasks) width = std::max(width, t.id.size());
  std::size_t done = 0, failed = 0;
  std::string out = paths ? fmt::format("{:<{}}  {}\n", "task", width, "output")
                         : fmt::format("{:<{}}  {:<12}  {}\n", "task", width, "key", "state");
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    const TaskPlan& tp = plan.tasks[i];
    std::string state;
    std::error_code ec;
    if (!tp.runs()) {
      state = "done";
      ++done;
    } else if (tp.reason == Reason::Damaged) {
      state = fmt::format("damaged: {} (the next run computes it again)", tp.detail);
    } else if (fs::exists(store.failed_marker(tp.key), ec)) {
      std::ifstream in(store.failed_marker(tp.key));
      std::string why;
      std::getline(in, why);
      state = fmt::format("failed: {} (log: {})", why, store.log_file(tp.key).string());
      ++failed;
    } else {
      state = fmt::format("pending: {}{}", reason_name(tp.reason),
                          tp.detail.empty() ? "" : " (" + tp.detail + ")");
    }
    if (paths)
      out += fmt::format("{:<{}}  {}\n", p.tasks[i].id, width,
                         tp.runs() ? state : store.verified_output(tp.key).string());
    else
      out += fmt::format("{:<{}}  {:<12}  {}\n", p.tasks[i].id, width, tp.key.substr(0, 12), state);
  }
  out += fmt::format("{}: {} done, {} failed, {} pending of {} tasks (store {})\n", p.name, done,
                     failed, p.tasks.size() - done - failed, p.tasks.size(), store.root().string());
  std::fputs(out.c_str(), stdout);
  store.save_index();
  return 0;
}

namespace {

// wvbi's own temporaries that no live process can still be using: under the store (staging
// directories in tmp/, AtomicFile temporaries anywhere, `.old` entries being deleted) and the
// lock file's own AtomicFile temporaries beside it (a run killed while rewriting the lock leaves
// one there). When no run holds the store's run lock, all of them; otherwise only those of
// processes of this host that are gone. Files wvbi did not make are never touched: beside the
// lock file only temporaries whose target is the lock file itself are considered.
std::vector<fs::path> stale_temporaries(const Store& store, const fs::path& lock_file,
                                        bool no_live_run) {
  std::vector<fs::path> out;
  char host_buf[256] = {};
  gethostname(host_buf, sizeof host_buf - 1);
  const std::string this_host = host_buf[0] ? host_buf : "localhost";
  auto consider = [&](const fs::path& path) {
    std::string name = path.filename().string();
    if (name.size() > 4 && name.ends_with(".old")) name.resize(name.size() - 4);
    std::string host;
    long pid = 0;
    if (!is_wvbi_temporary(name, &host, &pid)) return;
    const bool dead = host == this_host && pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 &&
                      errno == ESRCH;
    if (no_live_run || dead) out.push_back(path);
  };
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(store.root() / "tmp", ec)) consider(e.path());
  for (const auto& sub : {"logs", "objects", "plans", ""})
    for (const auto& e : fs::directory_iterator(store.root() / sub, ec))
      if (e.is_regular_file(ec)) consider(e.path());
  const std::string lock_prefix = "." + lock_file.filename().string() + ".wvbi-tmp.";
  const fs::path lock_dir = lock_file.has_parent_path() ? lock_file.parent_path() : fs::path(".");
  for (const auto& e : fs::directory_iterator(lock_dir, ec))
    if (e.path().filename().string().starts_with(lock_prefix) && e.is_regular_file(ec))
      consider(e.path());
  return out;
}

std::uintmax_t bytes_under(const fs::path& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return fs::file_size(path, ec);
  std::uintmax_t bytes = 0;
  for (const auto& f : fs::recursive_directory_iterator(path, ec))
    if (f.is_regular_file(ec)) bytes += f.file_size(ec);
  return bytes;
}

}  // namespace

int collect_garbage(const fs::path& file, bool dry_run, const StageRegistry& stages) {
  const Pipeline p = load_pipeline_or_throw(file, stages);
  const Store store(p.store_dir);
  const LockFile lock = read_lock(p.lock_file);
  const StoreRunLock exclusive(store, StoreRunLock::Mode::ExclusiveIfFree);
  const Plan plan = make_plan(p, store, lock, {});
  std::set<std::string> keep;
  for (const auto& t : plan.tasks) keep.insert(t.key);
  for (const auto& [id, entry] : lock.tasks())
    if (entry["key"]) keep.insert(entry["key"].as<std::string>());
  const char* verb = dry_run ? "would remove" : "removed";
  std::size_t removed = 0;
  std::uintmax_t bytes = 0;
  for (const auto& key : store.keys()) {
    if (keep.count(key)) continue;
    bytes += bytes_under(store.entry_dir(key));
    std::printf("%s %s\n", verb, store.entry_dir(key).string().c_str());
    if (!dry_run) store.remove(key);
    ++removed;
  }
  std::size_t temporaries = 0;
  for (const auto& t : stale_temporaries(store, p.lock_file, exclusive.held())) {
    bytes += bytes_under(t);
    std::printf("%s %s (left by an interrupted run)\n", verb, t.string().c_str());
    std::error_code ec;
    if (!dry_run) fs::remove_all(t, ec);
    ++temporaries;
  }
  // Task claim files of crashed runs (a live claim is never removed: it is flock'ed).
  if (exclusive.held()) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(store.root() / "locks", ec))
      if (e.is_regular_file(ec) && e.path().filename().string().size() == 64 && !dry_run)
        fs::remove(e.path(), ec);
  }
  if (!dry_run) store.save_index();
  std::printf("%s: %s %zu unreferenced entr%s and %zu temporar%s of interrupted runs (%.1f MB)%s\n",
              store.root().string().c_str(), verb, removed, removed == 1 ? "y" : "ies",
              temporaries, temporaries == 1 ? "y" : "ies", static_cast<double>(bytes) / 1e6,
              exclusive.held() ? ""
                               : "; a run of this store is live, so only the temporaries of "
                                 "finished processes of this host were considered");
  return 0;
}

}  // namespace wvbi::workflows::pipeline
