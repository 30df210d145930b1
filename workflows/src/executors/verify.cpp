// `wvbi verify`: re-hashes every entry of the store against its manifest, like `git fsck`, and
// checks that the lock file's recorded outputs are the ones in the store. Nothing is trusted
// from the stat cache; the cache is refreshed with what was verified.
#include <fmt/format.h>

#include <atomic>
#include <map>
#include <mutex>
#include <thread>

#include "workflows/pipeline/executor.hpp"
#include "workflows/pipeline/run.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

int verify_store(const fs::path& file, const StageRegistry& stages, int jobs) {
  const Pipeline p = load_pipeline_or_throw(file, stages);
  const Store store(p.store_dir);
  const LockFile lock = read_lock(p.lock_file);
  // Which tasks an entry belongs to, for the report (by the pipeline as it is, and the lock).
  std::map<std::string, std::vector<std::string>> owners;
  for (const auto& [id, entry] : lock.tasks())
    if (entry["key"]) owners[entry["key"].as<std::string>()].push_back(id);
  const std::vector<std::string> keys = store.keys();
  std::vector<EntryCheck> results(keys.size());
  std::atomic<std::size_t> next{0};
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int workers = std::clamp(jobs > 0 ? jobs : cores, 1, cores);
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      for (std::size_t i; (i = next++) < keys.size();) results[i] = store.check_fully(keys[i]);
    });
  for (auto& t : pool) t.join();
  std::size_t damaged = 0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (results[i].good()) continue;
    ++damaged;
    const auto it = owners.find(keys[i]);
    std::printf("damaged %s%s: %s\n", store.entry_dir(keys[i]).string().c_str(),
                it == owners.end() ? "" : fmt::format(" ({})", fmt::join(it->second, ", ")).c_str(),
                results[i].problem.c_str());
  }
  // The lock file must describe the bytes in the store.
  std::size_t lock_bad = 0;
  for (const auto& [id, entry] : lock.tasks()) {
    if (!entry["key"] || !entry["output"] || !entry["output"]["sha256"]) continue;
    const std::string key = entry["key"].as<std::string>();
    const EntryCheck c = store.check(key);
    if (!c.good()) continue;  // reported above, or not in the store (run recomputes it)
    const YAML::Node m = store.read_manifest(key);
    if (m["output"]["sha256"].as<std::string>() != entry["output"]["sha256"].as<std::string>()) {
      ++lock_bad;
      std::printf("lock mismatch %s: the lock records output SHA-256 %s, the store holds %s\n",
                  id.c_str(), entry["output"]["sha256"].as<std::string>().substr(0, 12).c_str(),
                  m["output"]["sha256"].as<std::string>().substr(0, 12).c_str());
    }
  }
  store.save_index();
  std::printf("%s: %zu entr%s verified, %zu damaged, %zu lock mismatch%s\n",
              store.root().string().c_str(), keys.size(), keys.size() == 1 ? "y" : "ies", damaged,
              lock_bad, lock_bad == 1 ? "" : "es");
  if (damaged)
    std::printf("`wvbi run %s` computes the damaged entries of this pipeline again; `wvbi gc` "
                "removes the others\n",
                file.string().c_str());
  return damaged || lock_bad ? 1 : 0;
}

}  // namespace wvbi::workflows::pipeline
