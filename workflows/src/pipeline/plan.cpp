#include "workflows/pipeline/plan.hpp"

#include <fmt/format.h>


#include "workflows/pipeline/canonical.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

const char* reason_name(Reason r) {
  switch (r) {
    case Reason::Cached: return "cached";
    case Reason::New: return "new";
    case Reason::ChangedParameters: return "changed parameter";
    case Reason::ChangedCode: return "changed code";
    case Reason::ChangedInputs: return "changed input";
    case Reason::ChangedSeed: return "changed seed";
    case Reason::Missing: return "missing from store";
    case Reason::Forced: return "forced";
    case Reason::Damaged: return "damaged in store";
  }
  return "?";
}

std::size_t Plan::to_run() const {
  std::size_t n = 0;
  for (const auto& t : tasks) n += t.runs();
  return n;
}

namespace {

std::string first_difference(const YAML::Node& old_params, const YAML::Node& new_params) {
  std::map<std::string, std::pair<std::string, std::string>> diff;
  if (old_params.IsMap())
    for (const auto& kv : old_params) diff[kv.first.Scalar()].first = canonical_text(kv.second);
  if (new_params.IsMap())
    for (const auto& kv : new_params) diff[kv.first.Scalar()].second = canonical_text(kv.second);
  for (const auto& [k, v] : diff)
    if (v.first != v.second)
      return fmt::format("{}: {} -> {}", k, v.first.empty() ? "(unset)" : v.first,
                         v.second.empty() ? "(unset)" : v.second);
  return "";
}

void explain(const YAML::Node& old, const TaskPlan& now, TaskPlan& out) {
  auto text = [](const YAML::Node& n) { return n ? canonical_text(n) : std::string(); };
  if (text(old["code_version"]) != text(now.record["code_version"])) {
    out.reason = Reason::ChangedCode;
    out.detail = fmt::format("code version {} -> {}", text(old["code_version"]),
                             text(now.record["code_version"]));
  } else if (text(old["params"]) != text(now.record["params"])) {
    out.reason = Reason::ChangedParameters;
    out.detail = first_difference(old["params"], now.record["params"]);
  } else if (text(old["input_files"]) != text(now.record["input_files"])) {
    out.reason = Reason::ChangedInputs;
    out.detail = "an input file changed";
    for (const auto& f : now.record["input_files"]) {
      bool same = false;
      for (const auto& g : old["input_files"])
        same = same || text(g) == text(f);
      if (!same) out.detail = fmt::format("input file {} changed", f["path"].Scalar());
    }
  } else if (text(old["inputs"]) != text(now.record["inputs"])) {
    out.reason = Reason::ChangedInputs;
    out.detail = "an upstream task changed";
    for (const auto& kv : now.record["inputs"])
      if (text(old["inputs"][kv.first.Scalar()]) != text(kv.second))
        out.detail = fmt::format("upstream step '{}' changed", kv.first.Scalar());
  } else if (text(old["seed"]) != text(now.record["seed"])) {
    out.reason = Reason::ChangedSeed;
    out.detail = fmt::format("seed {} -> {}", text(old["seed"]), text(now.record["seed"]));
  } else {
    out.reason = Reason::Missing;
    out.detail = "same key as the lock, output not in the store";
  }
}

}  // namespace

namespace {

// The key's text: canonical_text of the mapping {kind, code_version, params, seed (if the stage
// uses it), input_files: [their SHA-256], inputs: {step: key or [keys]}}, written directly in
// canonical order (keys sorted) instead of through a YAML node: building ~20 yaml-cpp nodes per
// task was most of a no-op run's time. Byte-identical to the YAML route (test_task_keys), or
// every existing store would be invalidated.
std::string key_text(const Pipeline& p, const Plan& plan, std::size_t i) {
  const Task& t = p.tasks[i];
  const Step& st = p.step_of(t);
  const TaskPlan& tp = plan.tasks[i];
  std::map<std::string, std::string> inputs;  // step -> canonical text of its key(s), sorted
  for (const auto& [name, ti] : t.inputs) append_canonical_scalar(inputs[name], plan.tasks[ti].key);
  for (const auto& [name, set] : t.input_sets) {
    std::string& v = inputs[name] = "[";
    for (std::size_t k = 0; k < set.size(); ++k) {
      if (k) v += ',';
      append_canonical_scalar(v, plan.tasks[set[k]].key);
    }
    v += ']';
  }
  std::string s = "{\"code_version\":";
  append_canonical_scalar(s, st.stage->code_version());
  s += ",\"input_files\":[";
  for (std::size_t k = 0; k < tp.input_file_hashes.size(); ++k) {
    if (k) s += ',';
    append_canonical_scalar(s, tp.input_file_hashes[k]);
  }
  s += "],\"inputs\":{";
  bool first = true;
  for (const auto& [name, v] : inputs) {
    if (!first) s += ',';
    first = false;
    append_canonical_string(s, name);
    s += ':';
    s += v;
  }
  s += "},\"kind\":";
  append_canonical_scalar(s, st.kind);
  // canonical_text normalises numbers itself: the same text as of normalised_copy(canonical).
  s += ",\"params\":";
  s += t.parsed.canonical ? canonical_text(t.parsed.canonical) : std::string("{}");
  if (st.stage->uses_seed()) {
    s += ",\"seed\":";
    append_canonical_scalar(s, std::to_string(p.seed));
  }
  s += '}';
  return s;
}

}  // namespace

YAML::Node task_record(const Pipeline& p, const Plan& plan, std::size_t i) {
  const Task& t = p.tasks[i];
  const Step& st = p.step_of(t);
  const TaskPlan& tp = plan.tasks[i];
  YAML::Node rec(YAML::NodeType::Map);
  rec["task"] = t.id;
  rec["step"] = st.name;
  rec["kind"] = st.kind;
  rec["code_version"] = st.stage->code_version();
  rec["params"] = t.parsed.canonical ? normalised_copy(t.parsed.canonical)
                                     : YAML::Node(YAML::NodeType::Map);
  if (st.stage->uses_seed()) rec["seed"] = p.seed;
  YAML::Node files(YAML::NodeType::Sequence);
  for (std::size_t k = 0; k < t.parsed.input_files.size(); ++k) {
    YAML::Node e;
    e["path"] = t.parsed.input_files[k].string();
    e["sha256"] = tp.input_file_hashes.at(k);
    files.push_back(e);
  }
  rec["input_files"] = files;
  YAML::Node inputs(YAML::NodeType::Map);
  for (const auto& [name, ti] : t.inputs) inputs[name] = plan.tasks[ti].key;
  for (const auto& [name, set] : t.input_sets) {
    YAML::Node keys(YAML::NodeType::Sequence);
    for (std::size_t ti : set) keys.push_back(plan.tasks[ti].key);
    inputs[name] = keys;
  }
  rec["inputs"] = inputs;
  rec["key"] = tp.key;
  return rec;
}

Plan make_plan(const Pipeline& p, const Store& store, const LockFile& lock,
               const std::set<std::string>& force_steps) {
  Plan plan;
  plan.tasks.resize(p.tasks.size());
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    const Task& t = p.tasks[i];
    const Step& st = p.step_of(t);
    TaskPlan& tp = plan.tasks[i];
    for (const auto& f : t.parsed.input_files)
      tp.input_file_hashes.push_back(store.input_file_hash(f));
    // The key covers what determines the bytes; names and paths are recorded but not hashed.
    tp.key = sha256_hex(key_text(p, plan, i));
    if (force_steps.count(st.name)) {
      tp.reason = Reason::Forced;
      tp.detail = "--force " + st.name;
    } else if (const EntryCheck c = store.check(tp.key); c.good()) {
      tp.reason = Reason::Cached;
      continue;  // no record: a no-op run builds none (see TaskPlan::record)
    } else if (c.state == EntryCheck::State::Damaged) {
      tp.reason = Reason::Damaged;  // never trusted: reported with its task and run again
      tp.detail = c.problem;
    }
    tp.record = task_record(p, plan, i);
    if (tp.reason == Reason::Forced || tp.reason == Reason::Damaged) continue;
    if (const YAML::Node* old = lock.find(t.id))
      explain(*old, tp, tp);
    else
      tp.reason = Reason::New;
  }
  return plan;
}

std::vector<std::string> lock_mismatches(const Pipeline& p, const Plan& plan, const LockFile& lock) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    const std::string locked = lock.key_of(p.tasks[i].id);
    if (locked == plan.tasks[i].key) continue;
    if (locked.empty()) {
      out.push_back(fmt::format("{}: not in the lock file", p.tasks[i].id));
      continue;
    }
    TaskPlan why = plan.tasks[i];
    if (!why.record.IsMap()) why.record = task_record(p, plan, i);  // a cached task has none
    explain(*lock.find(p.tasks[i].id), why, why);
    out.push_back(fmt::format("{}: {} ({})", p.tasks[i].id, reason_name(why.reason), why.detail));
  }
  return out;
}

}  // namespace wvbi::workflows::pipeline
