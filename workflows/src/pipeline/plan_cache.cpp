// The plan cache of a no-op run (plan_cache.hpp says what is checked before it is used).
//
// Text format, one record a line (paths and ids last, so they may contain spaces):
//   wvbi-plan-cache 1
//   file <absolute pipeline path>
//   program <program fingerprint>
//   name <pipeline name>
//   lock <lock file path>
//   source <sha256> <absolute path>     every file the pipeline was read from, main file last
//   input <sha256> <path>               every input file of a task, as the task names it
//   step <tasks> <kind> <name>          in step order
//   task <key> <id>                     in task order
//   end <sha256 of every line above>
#include "workflows/pipeline/plan_cache.hpp"

#include <fmt/format.h>
#include <link.h>
#include <spdlog/spdlog.h>

#include <charconv>
#include <map>
#include <string_view>

#include "meshio/atomic_file.hpp"
#include "meshio/build_info.hpp"
#include "meshio/input_limits.hpp"
#include "meshio/yaml_guard.hpp"
#include "workflows/pipeline/canonical.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kHeader = "wvbi-plan-cache 1";

fs::path cache_file(const Store& store, const fs::path& absolute_pipeline) {
  return store.root() / "plans" / sha256_hex(absolute_pipeline.string()).substr(0, 32);
}

fs::path absolute_of(const fs::path& file) {
  std::error_code ec;  // never throws on a user's path (meshio/path_probe.hpp)
  return fs::absolute(file, ec).lexically_normal();
}

int add_object(dl_phdr_info* info, std::size_t, void* data) {
  auto& out = *static_cast<std::string*>(data);
  const std::string name = info->dlpi_name && *info->dlpi_name ? info->dlpi_name : "/proc/self/exe";
  FileStamp s;
  const bool ok = stamp_of(name, s);
  out += fmt::format("{} {} {} {} {}\n", name, ok ? s.size : 0, ok ? s.mtime_ns : 0,
                     ok ? s.inode : 0, ok ? s.device : 0);
  return 0;
}

bool plain_line(std::string_view s) { return s.find_first_of("\n\r") == std::string_view::npos; }

// The text without its last line (`end <sha256>`), if that line checks.
std::optional<std::string_view> checked_body(std::string_view text) {
  if (text.size() < 70 || text.back() != '\n') return std::nullopt;
  const auto at = text.rfind("\nend ", text.size() - 2);
  if (at == std::string_view::npos) return std::nullopt;
  const std::string_view body = text.substr(0, at + 1);
  const std::string_view sum = text.substr(at + 5, text.size() - at - 6);
  if (sum != sha256_hex(std::string(body))) return std::nullopt;
  return body;
}

// Splits "WORD REST": the first word, and the rest of the line after one space.
std::pair<std::string_view, std::string_view> split_word(std::string_view line) {
  const auto sp = line.find(' ');
  if (sp == std::string_view::npos) return {line, {}};
  return {line.substr(0, sp), line.substr(sp + 1)};
}

}  // namespace

std::string program_fingerprint(const StageRegistry& stages) {
  std::string text = fmt::format("{} {}\n", build_info().version, build_info().git_revision);
  dl_iterate_phdr(add_object, &text);
  for (const auto& kind : stages.kinds())
    text += fmt::format("kind {} {}\n", kind, stages.find(kind)->code_version());
  std::error_code ec;
  text += "cwd " + fs::current_path(ec).string() + "\n";
  return sha256_hex(text);
}

std::optional<fs::path> pipeline_store_dir(const fs::path& file) {
  try {
    const YAML::Node root = config::load_yaml_file_within(file.string(), {});
    if (!root.IsMap()) return std::nullopt;
    const YAML::Node s = root["store"];
    if (s && !s.IsScalar()) return std::nullopt;
    const fs::path store = s ? fs::path(s.Scalar()) : fs::path(".wvbi");
    const fs::path abs = absolute_of(file);
    return (store.is_relative() ? abs.parent_path() / store : store).lexically_normal();
  } catch (const std::exception&) {
    return std::nullopt;  // the full load reports it
  }
}

void save_plan_cache(const Pipeline& p, const Plan& plan, const Store& store,
                     const StageRegistry& stages) {
  try {
    std::string text = fmt::format("{}\nfile {}\nprogram {}\nname {}\nlock {}\n", kHeader,
                                   p.file.string(), program_fingerprint(stages), p.name,
                                   p.lock_file.string());
    bool plain = plain_line(p.file.string()) && plain_line(p.name) &&
                 plain_line(p.lock_file.string());
    for (const auto& [path, sha] : p.sources) {
      plain = plain && plain_line(path.string());
      text += fmt::format("source {} {}\n", sha, path.string());
    }
    std::map<std::string, std::string> inputs;
    for (std::size_t i = 0; i < p.tasks.size(); ++i) {
      const auto& files = p.tasks[i].parsed.input_files;
      for (std::size_t k = 0; k < files.size(); ++k) {
        const auto [it, fresh] = inputs.emplace(files[k].string(), plan.tasks[i].input_file_hashes[k]);
        if (!fresh && it->second != plan.tasks[i].input_file_hashes[k]) return;  // changed meanwhile
      }
    }
    for (const auto& [path, sha] : inputs) {
      plain = plain && plain_line(path);
      text += fmt::format("input {} {}\n", sha, path);
    }
    for (const auto& st : p.steps) text += fmt::format("step {} {} {}\n", st.tasks.size(), st.kind, st.name);
    for (std::size_t i = 0; i < p.tasks.size(); ++i) {
      plain = plain && plain_line(p.tasks[i].id);
      text += fmt::format("task {} {}\n", plan.tasks[i].key, p.tasks[i].id);
    }
    if (!plain) return;  // a newline in a name or a path: not worth an escape syntax
    text += fmt::format("end {}\n", sha256_hex(text));
    const fs::path target = cache_file(store, p.file);
    std::error_code ec;
    if (fs::file_size(target, ec) == text.size() && !ec &&
        meshio::read_input_file(target.string(), limits::data_file_bytes, "plan cache") == text)
      return;  // unchanged
    fs::create_directories(target.parent_path());
    write_file_atomically(target, text, /*durable=*/false);  // a cache: a lost one costs a load
  } catch (const std::exception& e) {
    spdlog::warn("could not write the plan cache in {}: {}", store.root().string(), e.what());
  }
}

std::optional<CachedPlan> load_plan_cache(const fs::path& file, const Store& store,
                                          const StageRegistry& stages) {
  const fs::path abs = absolute_of(file);
  std::string text;
  try {
    const fs::path cf = cache_file(store, abs);
    std::error_code ec;
    if (!fs::is_regular_file(cf, ec)) return std::nullopt;
    text = meshio::read_input_file(cf.string(), limits::data_file_bytes, "plan cache");
  } catch (const std::exception&) {
    return std::nullopt;
  }
  const auto body = checked_body(text);
  if (!body) return std::nullopt;
  CachedPlan out;
  out.store_dir = store.root();
  std::size_t tasks_expected = 0;
  bool header = false;
  try {
    std::string_view rest = *body;
    while (!rest.empty()) {
      const auto nl = rest.find('\n');
      const std::string_view line = rest.substr(0, nl);
      rest = rest.substr(nl + 1);
      if (!header) {
        if (line != kHeader) return std::nullopt;
        header = true;
        continue;
      }
      const auto [word, value] = split_word(line);
      if (word == "file") {
        if (value != abs.string()) return std::nullopt;
      } else if (word == "program") {
        if (value != program_fingerprint(stages)) return std::nullopt;
      } else if (word == "name") {
        out.name = value;
      } else if (word == "lock") {
        out.lock_file = fs::path(value);
      } else if (word == "source" || word == "input") {
        const auto [sha, path] = split_word(value);
        // The exact bytes that were parsed (sources); through the store's stat cache (inputs).
        const std::string now =
            word == "source"
                ? sha256_hex(meshio::read_input_file(std::string(path), limits::config_file_bytes,
                                                     "YAML file"))
                : store.input_file_hash(fs::path(path));
        if (now != sha) return std::nullopt;
      } else if (word == "step") {
        const auto [count, kind_name] = split_word(value);
        const auto [kind, name] = split_word(kind_name);
        CachedPlan::StepRow row{std::string(name), std::string(kind), 0};
        const auto r = std::from_chars(count.data(), count.data() + count.size(), row.tasks);
        if (r.ec != std::errc() || r.ptr != count.data() + count.size()) return std::nullopt;
        tasks_expected += row.tasks;
        out.steps.push_back(std::move(row));
      } else if (word == "task") {
        const auto [key, id] = split_word(value);
        if (key.size() != 64) return std::nullopt;
        out.tasks.emplace_back(std::string(id), std::string(key));
      } else {
        return std::nullopt;
      }
    }
  } catch (const std::exception&) {
    return std::nullopt;  // a source or an input file that cannot be read: the full load says why
  }
  if (!header || out.name.empty() || out.lock_file.empty() || out.steps.empty() ||
      out.tasks.size() != tasks_expected)
    return std::nullopt;
  return out;
}

}  // namespace wvbi::workflows::pipeline
