// Stage kind `vbi`: vehicles crossing the bridge under the deck wind, coupled through the rough
// road (paper Eq. 17), with the accident-risk ratios of Eq. (28); run.h5 of docs/formats.md.
// `wvbi vbi` and the pipeline engine both run it through here; the physics is in wvbi/vbi.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <any>
#include <cstdio>
#include <memory>

#include "meshio/atomic_file.hpp"
#include "workflows/stage.hpp"
#include "wvbi/vbi/vbi_config.hpp"
#include "wvbi/vbi/vbi_h5.hpp"
#include "wvbi/vbi/vbi_run.hpp"

namespace wvbi::workflows {

namespace {

class VbiStage final : public Stage {
 public:
  std::string kind() const override { return "vbi"; }
  std::string code_version() const override { return "vbi-5"; }  // 2: wind_beta_deg/wind_record, no loop_wall_s in run.h5; 3: axle stencil sums; 4: axle columns (round-off); 5: wind-speed ramp, initial bridge acceleration
  std::string summary() const override {
    return "vehicles crossing the bridge under wind, coupled (Eq. 17), with accident-risk ratios (Eq. 28), HDF5";
  }
  bool uses_seed() const override { return false; }
  std::string help() const override {
    return "Vehicles crossing the bridge under a skew wind (paper Eq. 17, Sect. 5.4, 6): the bridge's\n"
           "modes and every vehicle's DOFs solved coupled at every step (Newmark), wheels in point\n"
           "contact with the deck through the rough road, deck and vehicle wind forces; accident-risk\n"
           "ratios eta_o, eta_s, eta_y (Eq. 28).\n"
           "Input: a YAML block (keys in docs/vbi.md: modes, wind, aero or coefficients, deck_set,\n"
           "lanes, vehicles, dt_s, scheme, approach_length_m, damping_ratio, mu_c, monitor_nodes, ...);\n"
           "files it names, or --input STEP=FILE for {from: STEP} references.\n"
           "Output: HDF5 with wheel forces, vehicle DOFs, relative wind, risk histories and peaks,\n"
           "deck response (docs/formats.md); prints the peak ratios.\n"
           "Example:\n"
           "  wvbi vbi examples/vbi/crossing.yaml -o run.h5 --csv run.csv";
  }
  std::string csv_help() const override {
    return "Also write the per-vehicle summary (peaks, flags) as CSV";
  }
  std::vector<std::filesystem::path> extra_outputs(const std::filesystem::path&,
                                                   const Extras& e) const override {
    if (e.csv.empty()) return {};
    return {e.csv};
  }
  void after_standalone(const std::filesystem::path& output, const Extras& e) const override {
    const vbi::VbiOutput r = vbi::read_vbi_file(output.string());
    std::fputs(vbi::format_vbi_peak_table(r).c_str(), stdout);
    if (!e.csv.empty()) {
      write_file_atomically(e.csv, vbi::format_vbi_summary_csv(r));
      spdlog::info("vbi: wrote {}", e.csv);
    }
  }

  ParsedParams parse(const YAML::Node& params, const std::string& file, const std::filesystem::path& base_dir,
                     Diagnostics& diag) const override {
    ParsedParams out;
    const std::filesystem::path base =
        base_dir.empty() ? std::filesystem::current_path() : std::filesystem::absolute(base_dir);
    vbi::VbiConfig c = vbi::parse_vbi_config(params, file, base, diag);
    out.canonical = vbi::canonical_yaml(c);
    std::vector<const vbi::InputRef*> refs = {&c.modes, &c.wind, &c.aero};
    for (const auto& l : c.lanes) refs.push_back(&l.road);
    for (const auto& v : c.vehicles) refs.push_back(&v.vehicle);
    for (const auto* ref : refs) add_input_ref(out, *ref);
    out.config = std::move(c);
    return out;
  }

  void run(const ParsedParams& params, const StageContext& ctx) const override {
    const auto& c = std::any_cast<const vbi::VbiConfig&>(params.config);
    vbi::VbiFiles files;
    files.modes = resolve_input(c.modes, ctx, "vbi", "modes");
    files.wind = resolve_input(c.wind, ctx, "vbi", "wind");
    files.aero = resolve_input(c.aero, ctx, "vbi", "aero");
    for (const auto& l : c.lanes) files.lane_roads.push_back(resolve_input(l.road, ctx, "vbi", "road"));
    for (const auto& v : c.vehicles) files.vehicles.push_back(resolve_input(v.vehicle, ctx, "vbi", "vehicle"));
    const vbi::VbiOutput out = vbi::run_vbi(c, files);
    spdlog::info("vbi: {} vehicles, {} steps of {} s ({} scheme), coupled contacts <= {}: time loop {:.3f} s wall, "
                 "{:.3f} s CPU",
                 out.vehicles.size(), out.run.steps, out.run.dt_s, out.scheme, out.run.max_coupled_contacts,
                 out.run.loop_wall_s, out.run.loop_cpu_s);
    vbi::write_vbi_file(ctx.output.string(), out, ctx.provenance);
  }
};

}  // namespace

std::unique_ptr<Stage> make_vbi_stage() { return std::make_unique<VbiStage>(); }

}  // namespace wvbi::workflows
