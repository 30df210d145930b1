// Stage kind `buffeting`: the bridge's response to a skew wind field without vehicles (paper
// Sect. 4 and 5.3), written as the HDF5 of docs/formats.md. `wvbi buffeting` and the pipeline
// engine both run it through here; the physics is in wvbi/buffeting.
#include <spdlog/spdlog.h>

#include <any>
#include <cstdio>
#include <map>
#include <memory>

#include "meshio/atomic_file.hpp"
#include "modal/modal_basis.hpp"
#include "workflows/stage.hpp"
#include "wvbi/aero/aero_file.hpp"
#include "wvbi/buffeting/buffeting_config.hpp"
#include "wvbi/buffeting/buffeting_h5.hpp"
#include "wvbi/buffeting/buffeting_run.hpp"
#include "wvbi/wind/wind_h5.hpp"
#include "wvbi/wind/wind_input.hpp"

namespace wvbi::workflows {

namespace {

class BuffetingStage final : public Stage {
 public:
  std::string kind() const override { return "buffeting"; }
  std::string code_version() const override { return "buffeting-3"; }  // 3: the ramp is a wind-speed ramp (forces r², C_ae r, K_ae r²)
  std::string summary() const override {
    return "bridge response to the deck wind (mean, buffeting, self-excited; no vehicles), HDF5";
  }
  bool uses_seed() const override { return false; }
  std::string help() const override {
    return "Bridge response to a skew wind field without vehicles (paper Sect. 4, 5.3): mean,\n"
           "buffeting and self-excited deck forces (Eq. 18-20) on the modal basis, integrated by\n"
           "Newmark average acceleration at the wind's time step.\n"
           "Input: a YAML block (keys in docs/buffeting.md: modes, wind, aero or coefficients,\n"
           "deck_set, damping_ratio, air_density_kg_m3, force_scale, ramp_s, self_excited,\n"
           "response, monitor, envelope_set, statistics_from_s); files it names, or\n"
           "--input STEP=FILE for {from: STEP} references.\n"
           "Output: HDF5 with modal coordinates, monitor histories, deck envelopes, C_ae, K_ae\n"
           "(docs/formats.md); prints peaks and RMS at the monitor nodes.\n"
           "Example:\n"
           "  wvbi buffeting buffeting.yaml -o response.h5 --csv response";
  }
  std::string csv_help() const override {
    return "PREFIX: also write PREFIX_envelope.csv (statistics along the deck)";
  }
  std::vector<std::filesystem::path> extra_outputs(const std::filesystem::path&,
                                                   const Extras& e) const override {
    if (e.csv.empty()) return {};
    return {e.csv + "_envelope.csv"};
  }
  void after_standalone(const std::filesystem::path& output, const Extras& e) const override {
    const buffeting::BuffetingResult r = buffeting::read_buffeting_file(output.string());
    std::fputs(buffeting::format_monitor_summary(r).c_str(), stdout);
    if (!e.csv.empty()) {
      write_file_atomically(e.csv + "_envelope.csv", buffeting::format_envelope_csv(r));
      spdlog::info("buffeting: wrote {}_envelope.csv", e.csv);
    }
  }

  ParsedParams parse(const YAML::Node& params, const std::string& file,
                     const std::filesystem::path& base_dir, Diagnostics& diag) const override {
    ParsedParams out;
    const std::filesystem::path base =
        base_dir.empty() ? std::filesystem::current_path() : std::filesystem::absolute(base_dir);
    buffeting::BuffetingConfig c = buffeting::parse_buffeting_config(params, file, base, diag);
    out.canonical = buffeting::canonical_yaml(c);
    for (const auto* ref : {&c.modes, &c.wind, &c.aero}) add_input_ref(out, *ref);
    out.config = std::move(c);
    return out;
  }

  void run(const ParsedParams& params, const StageContext& ctx) const override {
    const auto& c = std::any_cast<const buffeting::BuffetingConfig&>(params.config);
    const modal::ModalBasis basis = modal::read_modal_basis(resolve_input(c.modes, ctx, "buffeting", "modes").string());
    const wind::WindFile wind = wind::read_wind_input(resolve_input(c.wind, ctx, "buffeting", "wind").string(), c.bts);
    std::vector<aero::DeckCoefficients> coeff;
    if (c.coefficients) {
      coeff.push_back(*c.coefficients);
    } else {
      // The aero stage's sections along the deck, evaluated at each node of the deck line.
      const aero::AeroModel model = aero::read_aero_file(resolve_input(c.aero, ctx, "buffeting", "aero").string());
      const auto ids = buffeting::node_set(basis, c.deck_set, "deck_set");
      std::map<std::int64_t, double> x_of;
      for (std::size_t i = 0; i < basis.node_ids.size(); ++i)
        x_of[basis.node_ids[i]] = basis.coords(static_cast<Eigen::Index>(i), 0);
      std::vector<double> x;
      for (auto id : ids) x.push_back(x_of.at(id));  // node_set() ids are nodes of the basis
      coeff = aero::deck_coefficients(model, x, ids, basis.node_sets);
    }
    buffeting::BuffetingTimings tm;
    const buffeting::BuffetingResult r = buffeting::run_buffeting(c, basis, wind, coeff, &tm, ctx.threads);
    spdlog::info("buffeting: {} modes, {} deck nodes, {} wind points, {} steps of {} s: loads "
                 "{:.3f} s, integration {:.3f} s, post-processing {:.3f} s",
                 basis.num_modes_stored(), r.deck_node_id.size(), wind.x.size(), r.t.size(),
                 r.modal.dt_s, tm.loads_s, tm.integrate_s, tm.post_s);
    buffeting::write_buffeting_file(r, ctx.output.string(), ctx.provenance);
  }
};

}  // namespace

std::unique_ptr<Stage> make_buffeting_stage() { return std::make_unique<BuffetingStage>(); }

}  // namespace wvbi::workflows
