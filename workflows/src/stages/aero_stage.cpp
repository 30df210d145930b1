// Stage kind `aero`: the deck's static aerodynamic coefficient tables, their slopes at α_s and
// the sections along the deck (paper Sect. 4 and 5.3), written as aero.h5 (docs/formats.md).
// `wvbi aero` and the pipeline engine both run it through here.
#include <spdlog/spdlog.h>

#include <any>
#include <cstdio>
#include <memory>

#include "workflows/stage.hpp"
#include "wvbi/aero/aero_config.hpp"
#include "wvbi/aero/aero_file.hpp"
#include "wvbi/aero/aero_plot.hpp"

namespace wvbi::workflows {

namespace {

class AeroStage final : public Stage {
 public:
  std::string kind() const override { return "aero"; }
  std::string code_version() const override { return "aero-1"; }
  std::string summary() const override {
    return "deck coefficient tables (CSV, YAML, OpenFOAM), slopes at alpha_s, sections along "
           "the deck, HDF5";
  }
  bool uses_seed() const override { return false; }
  std::string help() const override {
    return "Static aerodynamic coefficients of the deck cross-sections (paper Sect. 4, Eq. 18-20):\n"
           "C_D, C_L, C_M tables from CSV, inline YAML or OpenFOAM forceCoeffs output, converted to\n"
           "the deck's wind axes, their slopes at the static angle alpha_s by a local polynomial\n"
           "least-squares fit, and the sections along the deck (x ranges or node sets, optional\n"
           "linear interpolation). Input: a YAML block (keys in docs/aero.md).\n"
           "Output: HDF5 (docs/formats.md) and, beside it, PREFIX_table.csv, PREFIX_fit.csv,\n"
           "PREFIX_alpha_s.csv (PREFIX: --csv, default the output path without its extension);\n"
           "--plot adds PREFIX_CD.svg, PREFIX_CL.svg, PREFIX_CM.svg, PREFIX_slopes.svg. Prints\n"
           "the coefficients at alpha_s.\n"
           "Example:\n"
           "  wvbi aero examples/aero/three_sections.yaml -o aero.h5 --csv aero --plot";
  }
  std::string csv_help() const override {
    return "Prefix of the CSV and SVG files (default: the output path without its extension)";
  }
  std::string plot_help() const override {
    return "Also plot the tables and fitted curves as SVG (gnuplot), beside the CSV or the output";
  }
  static std::string prefix(const std::filesystem::path& output, const Extras& e) {
    return e.csv.empty() ? std::filesystem::path(output).replace_extension("").string() : e.csv;
  }
  std::vector<std::filesystem::path> extra_outputs(const std::filesystem::path& output,
                                                   const Extras& e) const override {
    std::vector<std::filesystem::path> out;
    for (const std::string& p : aero::aero_csv_paths(prefix(output, e))) out.emplace_back(p);
    if (e.plot)
      for (const std::string& p : aero::aero_plot_paths(prefix(output, e))) out.emplace_back(p);
    return out;
  }
  void after_standalone(const std::filesystem::path& output, const Extras& e) const override {
    // The summaries are made from the file just written: what the user sees is what is stored.
    const aero::AeroModel model = aero::read_aero_file(output.string());
    for (const std::string& p : aero::write_aero_csv(model, prefix(output, e)))
      spdlog::info("aero: wrote {}", p);
    if (e.plot)
      for (const std::string& p : aero::write_aero_plots(model, prefix(output, e)))
        spdlog::info("aero: wrote {}", p);
    std::fputs(aero::format_alpha_s_table(model).c_str(), stdout);
  }

  ParsedParams parse(const YAML::Node& params, const std::string& file,
                     const std::filesystem::path& base_dir, Diagnostics& diag) const override {
    ParsedParams out;
    const std::filesystem::path base =
        base_dir.empty() ? std::filesystem::current_path() : std::filesystem::absolute(base_dir);
    aero::AeroConfig c = aero::parse_aero_config(params, file, base, diag);
    out.canonical = c.canonical;
    out.input_files = c.input_files;
    out.config = std::move(c);
    return out;
  }

  void run(const ParsedParams& params, const StageContext& ctx) const override {
    const auto& c = std::any_cast<const aero::AeroConfig&>(params.config);
    for (const std::string& note : c.notes) spdlog::info("aero: {}", note);
    for (const aero::Section& s : c.model.sections) {
      const aero::DeckCoefficients& k = s.at_alpha_s;
      spdlog::info(
          "aero: section {}: alpha_s = {} deg: CD = {:.5g}, CL = {:.5g}, CM = {:.5g}; per rad "
          "dCD = {:.5g}, dCL = {:.5g}, dCM = {:.5g} ({} points within +-{} deg, degree {})",
          s.name, s.alpha_s_deg, k.CD, k.CL, k.CM, k.dCD, k.dCL, k.dCM, s.fit_points,
          s.fit_half_width_deg, s.slope.degree);
    }
    aero::write_aero_file(c.model, ctx.output.string(), ctx.provenance);
  }
};

}  // namespace

std::unique_ptr<Stage> make_aero_stage() { return std::make_unique<AeroStage>(); }

}  // namespace wvbi::workflows
