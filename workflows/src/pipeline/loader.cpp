// Reading a pipeline file: top-level keys, includes, defaults, matrix and steps, and the step
// graph (references, cycles). Expansion into tasks is in expand.cpp.
#include <fmt/format.h>

#include <algorithm>

#include "loader_detail.hpp"
#include "meshio/input_limits.hpp"
#include "substitute.hpp"
#include "meshio/config_reader.hpp"
#include "meshio/path_probe.hpp"
#include "meshio/yaml_guard.hpp"
#include "workflows/pipeline/canonical.hpp"

namespace wvbi::workflows::pipeline {

using config::ConfigReader;
using config::location_of;
namespace fs = std::filesystem;

namespace {

struct Source {
  YAML::Node root;
  std::string file;
  fs::path canonical;  // to recognise a fragment included twice
  fs::path dir;
  std::string sha256;  // of the bytes parsed
};

struct RawStep {
  YAML::Node key;
  YAML::Node body;
  const Source* source;
};

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string near = closest_match(word, candidates);
  return near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near);
}

// Loads `file` and, depth first, the fragments it includes (fragments before the includer, so
// the includer's own definitions come last and win for defaults).
void load_sources(const fs::path& file, bool is_main, std::vector<fs::path>& stack,
                  std::vector<std::unique_ptr<Source>>& out, Diagnostics& diag,
                  const SourceLocation& included_from) {
  // No throwing overloads on a user's path (a name too long must be an error at its line).
  std::error_code ec;
  fs::path canon = fs::weakly_canonical(file, ec);
  if (ec) canon = fs::absolute(file, ec).lexically_normal();
  if (std::find(stack.begin(), stack.end(), canon) != stack.end()) {
    diag.error(included_from, fmt::format("'{}' includes itself (through the chain of includes)",
                                          file.string()));
    return;
  }
  for (const auto& s : out)
    if (s->canonical == canon) return;  // included twice: read once
  auto src = std::make_unique<Source>();
  src->file = file.string();
  src->canonical = canon;
  src->dir = file.parent_path();
  // Stages resolve relative paths against an absolute base directory; for a file named without
  // a directory each of 1,000 tasks asked the kernel for the working directory (getcwd: 6 % of
  // a no-op run). The same directory, found once.
  if (src->dir.empty()) src->dir = fs::current_path();
  try {
    // The bytes parsed are the bytes hashed (the plan cache trusts a plan only for them).
    const std::string text =
        meshio::read_input_file(src->file, config::YamlBounds{}.file_bytes, "YAML file");
    src->sha256 = sha256_hex(text);
    src->root = config::load_yaml_text(text, src->file);
  } catch (const SourceError& e) {
    for (const auto& d : e.diagnostics())
      diag.error(d.where.line ? d.where : included_from,
                 d.where.line ? d.message : fmt::format("cannot read '{}'", src->file));
    return;
  }
  if (!src->root.IsMap()) {
    diag.error(location_of(src->root, src->file),
               is_main ? "a pipeline file is a mapping with keys pipeline, seed, steps, ..."
                       : "an included fragment is a mapping with keys defaults, matrix, steps");
    return;
  }
  stack.push_back(canon);
  if (const YAML::Node inc = src->root["include"]) {
    std::vector<YAML::Node> items;
    if (inc.IsScalar()) items.push_back(inc);
    if (inc.IsSequence())
      for (const auto& i : inc) items.push_back(i);
    if (!inc.IsScalar() && !inc.IsSequence())
      diag.error(location_of(inc, src->file), "'include' expects a path or a list of paths");
    for (const auto& i : items) {
      if (!i.IsScalar()) {
        diag.error(location_of(i, src->file), "'include' entries are paths to YAML fragments");
        continue;
      }
      fs::path p = i.Scalar();
      if (p.is_relative()) p = src->dir / p;
      const PathProbe probe = probe_path(p);
      if (!probe.is_file()) {
        diag.error(location_of(i, src->file),
                   path_problem(p, probe, "included file"));
        continue;
      }
      load_sources(p, false, stack, out, diag, location_of(i, src->file));
    }
  }
  stack.pop_back();
  out.push_back(std::move(src));
}

}  // namespace

Pipeline load_pipeline(const fs::path& file_arg, const StageRegistry& stages, Diagnostics& diag,
                       std::size_t max_tasks) {
  Pipeline p;
  p.file = fs::absolute(file_arg).lexically_normal();
  const std::string file = file_arg.string();
  std::vector<std::unique_ptr<Source>> sources;
  std::vector<fs::path> stack;
  load_sources(file_arg, true, stack, sources, diag, {file, 0, 0});
  if (sources.empty() || sources.back()->file != file) return p;  // main file unreadable
  const Source& main = *sources.back();
  for (const auto& src : sources) {
    std::error_code ec;  // read already, so absolute() can only fail without a working directory
    p.sources.emplace_back(fs::absolute(src->file, ec).lexically_normal(), src->sha256);
  }
  detail::NodeArena arena;  // every node of this load shares one yaml-cpp memory (see there)
  for (const auto& src : sources) arena.adopt(src->root);

  // Top level of the main file.
  ConfigReader top(main.root, file, diag);
  p.name = top.string("pipeline");
  if (top.has("pipeline") && !limits::is_plain_name(p.name, "_.-", false))
    top.error("pipeline", fmt::format("the name may use letters, digits, '_', '-' and '.' (at "
                                      "most {} characters)",
                                      limits::yaml_key_chars));
  p.seed = static_cast<std::uint64_t>(top.integer("seed", {0, 9007199254740992.0}));
  const std::string store = top.string("store", ".wvbi");
  p.store_dir = fs::path(store).is_relative() ? p.file.parent_path() / store : fs::path(store);
  p.store_dir = p.store_dir.lexically_normal();
  p.lock_file = p.file.parent_path() / (p.file.stem().string() + ".lock");
  top.raw("include");
  top.raw("defaults");
  top.raw("matrix");
  top.raw("steps");
  top.finish();
  // Fragments: only these keys.
  for (std::size_t i = 0; i + 1 < sources.size(); ++i) {
    ConfigReader frag(sources[i]->root, sources[i]->file, diag, "fragment");
    for (const char* k : {"include", "defaults", "matrix", "steps"}) frag.raw(k);
    frag.finish();
  }

  // Defaults per kind (later sources win key by key).
  const std::vector<std::string> kinds = stages.kinds();
  struct Default {
    YAML::Node key, value;
    const std::string* file;  // the file the default is written in
  };
  std::map<std::string, std::vector<Default>> defaults;
  for (const auto& src : sources) {
    const YAML::Node d = src->root["defaults"];
    if (!d) continue;
    if (!d.IsMap()) {
      diag.error(location_of(d, src->file),
                 "'defaults' expects a mapping of kind -> parameters, e.g. {wind: {duration_s: "
                 "600}}");
      continue;
    }
    for (const auto& kv : d) {
      const std::string kind = kv.first.Scalar();
      if (!stages.find(kind)) {
        diag.error(location_of(kv.first, src->file),
                   fmt::format("defaults: unknown step kind '{}'{}", kind, did_you_mean(kind, kinds)));
        continue;
      }
      if (!kv.second.IsMap()) {
        diag.error(location_of(kv.second, src->file),
                   fmt::format("defaults for '{}' must be a mapping of parameters", kind));
        continue;
      }
      auto& list = defaults[kind];
      for (const auto& e : kv.second) {
        if (e.first.Scalar() == "kind") {
          diag.error(location_of(e.first, src->file), "defaults cannot set 'kind'");
          continue;
        }
        auto same = std::find_if(list.begin(), list.end(), [&](const Default& x) {
          return x.key.Scalar() == e.first.Scalar();
        });
        if (same != list.end()) *same = {e.first, e.second, &src->file};
        else list.push_back({e.first, e.second, &src->file});
      }
    }
  }

  // Matrix.
  std::vector<std::pair<YAML::Node, std::string>> zips;
  for (const auto& src : sources)
    if (const YAML::Node m = src->root["matrix"]) read_matrix_block(m, src->file, p.matrix, zips, diag);
  finish_matrix(p.matrix, zips, diag);

  // Steps, in file order (fragments first).
  std::vector<RawStep> raw;
  for (const auto& src : sources) {
    const YAML::Node s = src->root["steps"];
    if (!s) continue;
    if (!s.IsMap()) {
      diag.error(location_of(s, src->file),
                 "'steps' expects a mapping of step name -> {kind: KIND, parameters...}");
      continue;
    }
    for (const auto& kv : s) raw.push_back({kv.first, kv.second, src.get()});
  }
  if (raw.empty())
    diag.error(location_of(top.has("steps") ? main.root["steps"] : main.root, file),
               "the pipeline has no steps: add 'steps:' with at least one {kind: KIND, ...}");

  std::vector<Step> steps;
  detail::ForeignKeys foreign;
  for (const auto& r : raw) {
    const std::string& sfile = r.source->file;
    Step st;
    st.name = r.key.Scalar();
    st.file = sfile;
    st.base_dir = r.source->dir;
    st.where = location_of(r.key, sfile);
    if (!limits::is_plain_name(st.name, "_-", true)) {
      diag.error(st.where, fmt::format("step name '{}': use letters, digits, '_' and '-', "
                                       "starting with a letter (at most {} characters)",
                                       limits::quote(st.name), limits::yaml_key_chars));
      continue;
    }
    auto dup = std::find_if(steps.begin(), steps.end(), [&](const Step& s) { return s.name == st.name; });
    if (dup != steps.end()) {
      diag.error(st.where, fmt::format("step '{}' is defined twice (also at {})", st.name,
                                       dup->where.str()));
      continue;
    }
    if (!r.body.IsMap()) {
      diag.error(location_of(r.body, sfile),
                 fmt::format("step '{}': expected a mapping {{kind: KIND, ...}}", st.name));
      continue;
    }
    const YAML::Node kind = r.body["kind"];
    if (!kind || !kind.IsScalar()) {
      diag.error(location_of(r.body, sfile),
                 fmt::format("step '{}': missing 'kind' (one of: {})", st.name,
                             kinds.empty() ? "none registered" : fmt::format("{}", fmt::join(kinds, ", "))));
      continue;
    }
    st.kind = kind.Scalar();
    st.stage = stages.find(st.kind);
    if (!st.stage) {
      diag.error(location_of(kind, sfile),
                 fmt::format("step '{}': unknown kind '{}'{}", st.name, st.kind,
                             did_you_mean(st.kind, kinds)));
      continue;
    }
    // Parameters: the step's own keys, then defaults it does not set.
    st.params = detail::node_at(r.body.Mark(), "{}", &arena);
    for (const auto& kv : r.body)
      if (kv.first.Scalar() != "kind") st.params.force_insert(kv.first, kv.second);
    for (const auto& d : defaults[st.kind]) {
      if (r.body[d.key.Scalar()]) continue;
      st.params.force_insert(d.key, d.value);
      if (*d.file != sfile) foreign[st.name].emplace_back(d.key.Scalar(), *d.file);
    }
    steps.push_back(std::move(st));
  }

  detail::order_steps(steps, p, diag, arena, foreign);
  detail::expand_tasks(p, diag, arena, foreign, max_tasks);
  return p;
}

Pipeline load_pipeline_or_throw(const fs::path& file, const StageRegistry& stages) {
  Diagnostics diag;
  Pipeline p = load_pipeline(file, stages, diag);
  diag.log_warnings();
  diag.throw_if_errors();
  return p;
}

}  // namespace wvbi::workflows::pipeline
