// Stage kind `report`: one self-contained HTML page of a study (paper Figs. 8, 12, 14, 15, 16,
// the findings, every parameter, the provenance); docs/report.md. The thin adapter: inputs from
// the pipeline or the files named in the configuration, the page from wvbi/report.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <any>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "workflows/stage.hpp"
#include "wvbi/report/report_config.hpp"
#include "wvbi/report/report_page.hpp"

namespace wvbi::workflows {

namespace {

// The file(s) of one reference: every output of a fan-in ({from: STEP, over: VAR}), the one
// output of a step, or the file itself.
report::ResolvedInput resolve(const report::InputRef& ref, const std::string& key, const StageContext& ctx) {
  report::ResolvedInput r;
  r.key = key;
  if (!ref.from_step) {
    r.label = ref.file.filename().string();
    r.files = {ref.file};
    return r;
  }
  r.label = ref.from;
  if (const auto set = ctx.input_sets.find(ref.from); set != ctx.input_sets.end()) {
    r.files = set->second;
  } else if (const auto one = ctx.inputs.find(ref.from); one != ctx.inputs.end()) {
    r.files = {one->second};
  } else {
    throw std::runtime_error(fmt::format("report: {}.from '{}' is neither a file nor a step of this pipeline",
                                         key, ref.from));
  }
  if (r.files.empty())
    throw std::runtime_error(fmt::format("report: {}.from '{}' gathers no output", key, ref.from));
  return r;
}

class ReportStage final : public Stage {
 public:
  std::string kind() const override { return "report"; }
  std::string code_version() const override { return "report-1"; }
  std::string summary() const override {
    return "one self-contained HTML page of a study: risk vs beta, wind spectra and coherence, deck peaks, "
           "a crossing, parameters, provenance";
  }
  std::string help() const override {
    return "Write one self-contained HTML page (inline SVG plots by gnuplot, no network, no JavaScript) of\n"
           "a study: peak accident risk ratios against beta with +/-1 sigma bands (paper Fig. 16), Welch\n"
           "spectra of one wind node and the coherence of a node pair against their targets (Figs. 8, 12),\n"
           "peak deck displacements along the deck (Fig. 14), one vehicle's forces and risk ratios along\n"
           "its crossing (Fig. 15), the findings against the paper's, a table of every parameter of every\n"
           "input step and the provenance (task keys, tool version, git revision).\n"
           "Input: a YAML block (keys in docs/report.md: title, aggregate, vbi, vehicle, wind, modal,\n"
           "buffeting, extra_steps, spectra.node, spectra.pair, spectra.segment_s, spectra.overlap).\n"
           "Output: the HTML page.\n"
           "Example:\n"
           "  wvbi report report.yaml -o report.html --input risk=aggregate.h5 --input crossing=run.h5";
  }
  std::string output_extension() const override { return ".html"; }
  bool uses_seed() const override { return false; }

  ParsedParams parse(const YAML::Node& params, const std::string& file, const std::filesystem::path& base_dir,
                     Diagnostics& diag) const override {
    ParsedParams out;
    const std::filesystem::path base =
        base_dir.empty() ? std::filesystem::current_path() : std::filesystem::absolute(base_dir);
    report::ReportConfig c = report::parse_report_config(params, file, base, diag);
    out.canonical = report::canonical_yaml(c);
    for (const report::InputRef* ref : c.all_inputs()) add_input_ref(out, *ref);
    out.config = std::move(c);
    return out;
  }

  void run(const ParsedParams& params, const StageContext& ctx) const override {
    const auto& c = std::any_cast<const report::ReportConfig&>(params.config);
    report::ReportInputs in;
    if (c.aggregate.given()) in.aggregate = resolve(c.aggregate, "aggregate", ctx);
    if (c.vbi.given()) in.vbi = resolve(c.vbi, "vbi", ctx);
    if (c.wind.given()) in.wind = resolve(c.wind, "wind", ctx);
    if (c.modal.given()) in.modal = resolve(c.modal, "modal", ctx);
    for (const auto& b : c.buffeting) in.buffeting.push_back(resolve(b, "buffeting", ctx));
    for (const auto& e : c.extra_steps) in.extra_steps.push_back(resolve(e, "extra_steps", ctx));
    report::ReportProvenance own;
    own.tool_version = ctx.provenance.tool_version;
    own.git_revision = ctx.provenance.git_revision;
    if (const auto it = ctx.provenance.extra.find("task_key"); it != ctx.provenance.extra.end())
      if (const auto* s = std::get_if<std::string>(&it->second)) own.task_key = *s;
    own.canonical = params.canonical;
    const std::string html = report::build_report(c, in, own);
    std::ofstream f(ctx.output, std::ios::binary);
    f << html;
    f.close();
    if (!f) throw std::runtime_error("report: cannot write " + ctx.output.string());
    spdlog::info("report: {} bytes of HTML, {} figure(s)", html.size(), count_figures(html));
  }

 private:
  static std::size_t count_figures(const std::string& html) {
    std::size_t n = 0;
    for (std::size_t p = html.find("<figure"); p != std::string::npos; p = html.find("<figure", p + 1)) ++n;
    return n;
  }
};

}  // namespace

std::unique_ptr<Stage> make_report_stage() { return std::make_unique<ReportStage>(); }

}  // namespace wvbi::workflows
