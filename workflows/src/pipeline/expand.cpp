// The step graph (references, cycles, propagation of matrix variables) and the expansion of
// steps into tasks, each validated by its stage's parse().
#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <malloc.h>
#include <set>

#include "loader_detail.hpp"
#include "substitute.hpp"
#include "meshio/config_reader.hpp"
#include "meshio/memory_budget.hpp"

namespace wvbi::workflows::pipeline::detail {

using config::location_of;
using config::NodeOrigins;

namespace {
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string near = closest_match(word, candidates);
  return near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near);
}

const std::vector<std::pair<std::string, std::string>>& foreign_keys_of(const ForeignKeys& f,
                                                                        const std::string& step) {
  static const std::vector<std::pair<std::string, std::string>> none;
  const auto it = f.find(step);
  return it == f.end() ? none : it->second;
}
}  // namespace

NodeOrigins origins_of(const YAML::Node& params,
                       const std::vector<std::pair<std::string, std::string>>& foreign) {
  NodeOrigins o;
  if (foreign.empty() || !params.IsMap()) return o;
  for (const auto& kv : params)
    for (const auto& [key, file] : foreign)
      if (kv.first.Scalar() == key) {
        o.add(kv.first, file);
        o.add(kv.second, file);
      }
  return o;
}

void order_steps(std::vector<Step>& steps, Pipeline& p, Diagnostics& diag, NodeArena& arena,
                 const ForeignKeys& foreign) {
  std::map<std::string, std::size_t> by_name;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    by_name[steps[i].name] = i;
    names.push_back(steps[i].name);
  }
  const std::vector<std::string> var_names = p.matrix.names();
  std::set<std::string> used_vars;
  // step -> referenced step -> the variables it gathers over ({from: STEP, over: VARS}).
  std::map<std::string, std::map<std::string, std::vector<YAML::Node>>> over_of;
  // Kept for the `over` errors below, which point into the parameters before without_over().
  std::map<std::string, NodeOrigins> origins;
  for (auto& st : steps) {
    const NodeOrigins& o = origins[st.name] =
        origins_of(st.params, foreign_keys_of(foreign, st.name));
    const NodeOrigins::Scope scope(o);
    std::vector<ReferenceUse> refs;
    scan_references(st.params, refs);
    std::set<std::string> targets;
    for (const auto& r : refs) {
      if (!r.from.IsScalar() || r.from.Scalar().find('$') != std::string::npos) {
        diag.error(location_of(r.from, st.file),
                   fmt::format("step '{}': 'from' names a step literally (no $variables)", st.name));
        continue;
      }
      const std::string target = r.from.Scalar();
      if (target == st.name) {
        diag.error(location_of(r.from, st.file),
                   fmt::format("step '{}' refers to its own output", st.name));
      } else if (!by_name.count(target)) {
        diag.error(location_of(r.from, st.file),
                   fmt::format("step '{}': no step named '{}'{}", st.name, target,
                               did_you_mean(target, names)));
      } else {
        targets.insert(target);
        if (const YAML::Node over = r.map["over"]) {
          auto& vars = over_of[st.name][target];
          if (over.IsScalar()) vars.push_back(over);
          else if (over.IsSequence())
            for (const auto& v : over) vars.push_back(v);
          else
            diag.error(location_of(over, st.file),
                       "'over' names the matrix variables to gather, e.g. over: record or "
                       "over: [record, beta_deg]");
        }
      }
    }
    st.params = without_over(st.params, arena);
    st.references.assign(targets.begin(), targets.end());
    std::vector<VariableUse> uses;
    scan_variables(st.params, uses);
    for (const auto& u : uses) {
      if (!p.matrix.find(u.name)) {
        diag.error(location_of(u.where, st.file),
                   fmt::format("step '{}': '${}' is not a matrix variable{}", st.name, u.name,
                               var_names.empty() ? " (the pipeline has no 'matrix:')"
                                                 : did_you_mean(u.name, var_names)));
        continue;
      }
      st.direct_variables.insert(u.name);
      used_vars.insert(u.name);
    }
  }
  for (const auto& v : p.matrix.variables)
    if (!used_vars.count(v.name))
      diag.warning(v.where, fmt::format("matrix variable '{}' is defined but no step uses it", v.name));

  // Topological order, stable in file order (Kahn).
  std::vector<int> state(steps.size(), 0);  // 0 new, 1 on stack, 2 done
  std::vector<std::size_t> order;
  std::vector<std::size_t> stack;
  bool cyclic = false;
  std::function<void(std::size_t)> visit = [&](std::size_t i) {
    if (state[i] == 2) return;
    if (state[i] == 1) {
      auto from = std::find(stack.begin(), stack.end(), i);
      std::string chain;
      for (auto it = from; it != stack.end(); ++it) chain += steps[*it].name + " -> ";
      chain += steps[i].name;
      diag.error(steps[i].where, fmt::format("steps form a cycle: {}", chain));
      cyclic = true;
      return;
    }
    state[i] = 1;
    stack.push_back(i);
    for (const auto& r : steps[i].references) {
      visit(by_name.at(r));
      if (cyclic) break;
    }
    stack.pop_back();
    state[i] = 2;
    order.push_back(i);
  };
  for (std::size_t i = 0; i < steps.size() && !cyclic; ++i) visit(i);
  if (cyclic) return;

  for (std::size_t i : order) {
    p.step_index[steps[i].name] = p.steps.size();
    p.steps.push_back(std::move(steps[i]));
  }
  // Variables propagate from referenced steps (already complete: dependency order).
  for (auto& st : p.steps) {
    st.variables = st.direct_variables;
    for (const auto& r : st.references) {
      const Step& up = p.steps[p.step_index.at(r)];
      std::set<std::size_t> over_axes;
      const bool fan_in = over_of.count(st.name) && over_of[st.name].count(r);
      if (fan_in) {
        const NodeOrigins::Scope scope(origins[st.name]);
        for (const auto& v : over_of[st.name][r]) {
          const std::string name = v.IsScalar() ? v.Scalar() : "";
          const MatrixVariable* mv = p.matrix.find(name);
          if (!mv) {
            diag.error(location_of(v, st.file),
                       fmt::format("step '{}': over: '{}' is not a matrix variable{}", st.name,
                                   name, did_you_mean(name, var_names)));
          } else if (!up.variables.count(name)) {
            diag.error(location_of(v, st.file),
                       fmt::format("step '{}': over: step '{}' does not vary over '{}'", st.name,
                                   r, name));
          } else {
            over_axes.insert(mv->axis);
            used_vars.insert(name);
          }
        }
        for (const auto& d : st.direct_variables)
          if (over_axes.count(p.matrix.find(d)->axis))
            diag.error(st.where, fmt::format("step '{}' uses ${} and gathers step '{}' over it: "
                                             "choose one",
                                             st.name, d, r));
        st.fan_in[r] = over_axes;
      }
      for (const auto& v : up.variables)
        if (!over_axes.count(p.matrix.find(v)->axis)) st.variables.insert(v);
    }
    std::set<std::size_t> axes;
    for (const auto& v : st.variables) axes.insert(p.matrix.find(v)->axis);
    st.axes.assign(axes.begin(), axes.end());
  }
}

namespace {

// Row-major index of `axis_index` over `axes` (last axis fastest).
std::size_t flat_index(const std::vector<std::size_t>& axes, const std::vector<std::size_t>& axis_index,
                       const Matrix& m) {
  std::size_t idx = 0;
  for (std::size_t a : axes) idx = idx * m.axes[a].size + axis_index[a];
  return idx;
}

void merge_unique(Diagnostics& into, const Diagnostics& from, std::set<std::string>& seen) {
  for (const auto& d : from.all()) {
    if (!seen.insert(d.str()).second) continue;
    switch (d.severity) {
      case Severity::Error: into.error(d.where, d.message); break;
      case Severity::Warning: into.warning(d.where, d.message); break;
      case Severity::Note: into.note(d.where, d.message); break;
    }
  }
}

// Bytes of the heap in use (glibc's counters; 0 under sanitizers, whose allocator does not keep
// them: the estimate then falls back to kMinTaskBytes).
std::size_t heap_in_use() {
  const struct mallinfo2 mi = mallinfo2();
  return mi.uordblks + mi.hblkhd;
}
// The least a task is assumed to take (its id, assignment, parameters and parsed config).
constexpr double kMinTaskBytes = 2048;

}  // namespace

void expand_tasks(Pipeline& p, Diagnostics& diag, NodeArena& arena, const ForeignKeys& foreign,
                  std::size_t max_tasks) {
  std::set<std::string> seen_messages;
  const Matrix& m = p.matrix;
  for (std::size_t s = 0; s < p.steps.size(); ++s) {
    Step& st = p.steps[s];
    const auto& foreign_keys = foreign_keys_of(foreign, st.name);
    // The product of the step's axis sizes, stopped before it can wrap (5 axes of 10⁵ values
    // overflow 64 bits, and some products wrap to small numbers).
    std::size_t count = 1;
    double count_d = 1;  // the same product in floating point, for the message
    bool too_many = false;
    for (std::size_t a : st.axes) {
      const std::size_t n = m.axes[a].size;
      count_d *= static_cast<double>(n);
      if (n != 0 && count > max_tasks / n) too_many = true;
      else count *= n;
    }
    if (too_many || p.tasks.size() + count > max_tasks) {
      diag.error(st.where, fmt::format("step '{}' expands to {} tasks: the pipeline would exceed "
                                       "{} tasks",
                                       st.name,
                                       too_many ? fmt::format("{:.3g}", count_d) : std::to_string(count),
                                       max_tasks));
      return;
    }
    std::vector<std::size_t> axis_index(m.axes.size(), 0);
    // Memory: the heap taken by the step's tasks 2..9 (the first may fill one-time caches), per
    // task, and the rest refused up front if they cannot fit (issue 10: a clean error with both
    // figures, not the OOM killer after minutes of expansion). The task vectors are reserved
    // first, so that their growth is not mistaken for the tasks'.
    p.tasks.reserve(p.tasks.size() + count);
    st.tasks.reserve(st.tasks.size() + count);
    constexpr std::size_t kProbeFrom = 1, kProbeTo = 9;
    std::size_t heap_before = 0;
    for (std::size_t k = 0; k < count; ++k) {
      if (k == kProbeFrom) heap_before = heap_in_use();
      if (k == kProbeTo) {
        const double per_task = std::max((static_cast<double>(heap_in_use()) -
                                          static_cast<double>(heap_before)) /
                                             static_cast<double>(kProbeTo - kProbeFrom),
                                         kMinTaskBytes);
        const double need = per_task * static_cast<double>(count - kProbeTo);
        const double have = meshio::available_memory_bytes();
        if (need > have) {
          diag.error(st.where, fmt::format(
              "step '{}' expands to {} tasks, which need about {} of memory to plan ({} each, "
              "measured), more than the {} available: split the matrix into several pipelines",
              st.name, count, meshio::memory_text(need), meshio::memory_text(per_task),
              meshio::memory_text(have)));
          return;
        }
      }
      // Decode k (row-major over st.axes).
      std::size_t rest = k;
      for (auto it = st.axes.rbegin(); it != st.axes.rend(); ++it) {
        axis_index[*it] = rest % m.axes[*it].size;
        rest /= m.axes[*it].size;
      }
      Task t;
      t.step = s;
      t.index = k;
      t.axis_index = axis_index;
      std::string label;
      for (std::size_t a : st.axes)
        for (const auto& vname : m.axes[a].variables) {
          const MatrixVariable* v = m.find(vname);
          t.assignment[vname] = v->labels[axis_index[a]];
          label += fmt::format("{}{}={}", label.empty() ? "" : ",", vname, v->labels[axis_index[a]]);
        }
      t.id = label.empty() ? st.name : fmt::format("{}[{}]", st.name, label);
      for (const auto& r : st.references) {
        const Step& up = p.steps[p.step_index.at(r)];
        auto fan = st.fan_in.find(r);
        if (fan == st.fan_in.end()) {
          const std::size_t ti = up.tasks.at(flat_index(up.axes, axis_index, m));
          t.inputs[r] = ti;
          t.deps.push_back(ti);
          continue;
        }
        // Every task of `up` that agrees with this one on the axes it is not gathered over.
        for (std::size_t ti : up.tasks) {
          bool match = true;
          for (std::size_t a : up.axes)
            if (!fan->second.count(a) && p.tasks[ti].axis_index[a] != axis_index[a]) match = false;
          if (!match) continue;
          t.input_sets[r].push_back(ti);
          t.deps.push_back(ti);
        }
      }
      std::sort(t.deps.begin(), t.deps.end());
      t.deps.erase(std::unique(t.deps.begin(), t.deps.end()), t.deps.end());
      t.params = substitute(st.params, [&](const std::string& name) {
        const MatrixVariable* v = m.find(name);
        if (!v) return YAML::Node("$" + name);  // already reported as undefined
        return v->values[axis_index[v->axis]];
      }, arena);
      Diagnostics task_diag;
      {
        const NodeOrigins origins = origins_of(t.params, foreign_keys);
        const NodeOrigins::Scope scope(origins);
        t.parsed = st.stage->parse(t.params, st.file, st.base_dir, task_diag);
      }
      for (const auto& r : t.parsed.references)
        if (!std::binary_search(st.references.begin(), st.references.end(), r))
          task_diag.error(st.where, fmt::format("step '{}': the '{}' stage reads step '{}', which is "
                                                "not named by a {{from: {}}} reference",
                                                st.name, st.kind, r, r));
      merge_unique(diag, task_diag, seen_messages);
      st.tasks.push_back(p.tasks.size());
      p.tasks.push_back(std::move(t));
    }
  }
}

}  // namespace wvbi::workflows::pipeline::detail
