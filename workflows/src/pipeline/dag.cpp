// `wvbi dag`: the step (or task) graph as Graphviz DOT and Mermaid.
#include <fmt/format.h>

#include <fstream>
#include <set>

#include "meshio/atomic_file.hpp"
#include "meshio/output_target.hpp"
#include "workflows/pipeline/run.hpp"
#include "workflows/pipeline/pipeline.hpp"

namespace wvbi::workflows::pipeline {

namespace fs = std::filesystem;

namespace {

struct Edge {
  std::size_t from, to;  // data flow
  // Fan-in ({from: STEP, over: VARS}): the variables gathered, e.g. "record"; empty otherwise.
  // Drawn dashed and labelled "over VARS": the consumer reads every task of STEP across them.
  std::string over;
};

struct Graph {
  std::vector<std::pair<std::string, std::string>> nodes;  // id, label
  std::vector<Edge> edges;
};

// The variables of the axes a fan-in gathers over, in matrix order ("speed_kmh, wind_mps" for a
// zip group).
std::string over_label(const Matrix& m, const std::set<std::size_t>& axes) {
  std::vector<std::string> names;
  for (std::size_t a : axes)
    for (const auto& v : m.axes[a].variables) names.push_back(v);
  return fmt::format("{}", fmt::join(names, ", "));
}

Graph make_graph(const Pipeline& p, bool tasks) {
  Graph g;
  if (tasks) {
    for (std::size_t i = 0; i < p.tasks.size(); ++i) {
      const Task& t = p.tasks[i];
      const Step& st = p.steps[t.step];
      g.nodes.emplace_back(fmt::format("t{}", i), t.id);
      for (std::size_t d : t.deps) {
        const std::string& up = p.steps[p.tasks[d].step].name;
        const auto fan = st.fan_in.find(up);
        g.edges.push_back({d, i, fan == st.fan_in.end() ? "" : over_label(p.matrix, fan->second)});
      }
    }
    return g;
  }
  for (std::size_t s = 0; s < p.steps.size(); ++s) {
    const Step& st = p.steps[s];
    std::string label = fmt::format("{}\\n{}, {} task{}", st.name, st.kind, st.tasks.size(),
                                    st.tasks.size() == 1 ? "" : "s");
    if (!st.variables.empty()) label += fmt::format("\\nover {}", fmt::join(st.variables, " x "));
    g.nodes.emplace_back(fmt::format("s{}", s), label);
    for (const auto& r : st.references) {
      const auto fan = st.fan_in.find(r);
      g.edges.push_back({p.step_index.at(r), s,
                         fan == st.fan_in.end() ? "" : over_label(p.matrix, fan->second)});
    }
  }
  return g;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '"' ? std::string("\\\"") : std::string(1, c);
  return out;
}

std::string to_dot(const Pipeline& p, const Graph& g) {
  std::string s = fmt::format("digraph \"{}\" {{\n  rankdir=LR;\n  node [shape=box, style=rounded];\n",
                              escape(p.name));
  for (const auto& [id, label] : g.nodes) s += fmt::format("  {} [label=\"{}\"];\n", id, escape(label));
  for (const auto& e : g.edges) {
    s += fmt::format("  {} -> {}", g.nodes[e.from].first, g.nodes[e.to].first);
    if (!e.over.empty()) s += fmt::format(" [style=dashed, label=\"over {}\"]", escape(e.over));
    s += ";\n";
  }
  return s + "}\n";
}

std::string to_mermaid(const Graph& g) {
  std::string s = "flowchart LR\n";
  for (const auto& [id, label] : g.nodes) {
    std::string l = label;
    for (std::size_t pos; (pos = l.find("\\n")) != std::string::npos;) l.replace(pos, 2, "<br/>");
    for (auto& c : l)
      if (c == '"') c = '\'';
    s += fmt::format("  {}[\"{}\"]\n", id, l);
  }
  for (const auto& e : g.edges) {
    if (e.over.empty())
      s += fmt::format("  {} --> {}\n", g.nodes[e.from].first, g.nodes[e.to].first);
    else  // Mermaid's dotted link with text
      s += fmt::format("  {} -. over {} .-> {}\n", g.nodes[e.from].first, e.over,
                       g.nodes[e.to].first);
  }
  return s;
}

}  // namespace

int write_dag(const DagRequest& req, const StageRegistry& stages) {
  const Pipeline p = load_pipeline_or_throw(req.pipeline, stages);
  const Graph g = make_graph(p, req.tasks);
  if (req.outputs.empty()) {
    std::fputs((req.mermaid ? to_mermaid(g) : to_dot(p, g)).c_str(), stdout);
    return 0;
  }
  for (const auto& out : req.outputs) {
    const std::string ext = out.extension().string();
    std::string text;
    if (ext == ".dot" || ext == ".gv")
      text = to_dot(p, g);
    else if (ext == ".mmd" || ext == ".md")
      text = ext == ".md" ? "```mermaid\n" + to_mermaid(g) + "```\n" : to_mermaid(g);
    else
      throw std::runtime_error(fmt::format("-o {}: use a .dot/.gv (Graphviz) or .mmd/.md (Mermaid) "
                                           "file name",
                                           out.string()));
    check_output_target(out, {req.pipeline}, /*force=*/false);
    write_file_atomically(out, text);
    std::fprintf(stderr, "wrote %s\n", out.string().c_str());
  }
  return 0;
}

}  // namespace wvbi::workflows::pipeline
