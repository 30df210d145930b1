// Stage kind `road`: the road roughness profiles of two wheel lines over the deck and its
// approach slabs (paper Sect. 4, Eq. 15-16, and 5.4, Eq. 27), written as road.h5
// (docs/formats.md). `wvbi road` and the pipeline engine both run it through here.
#include <spdlog/spdlog.h>

#include <any>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <memory>

#include "workflows/stage.hpp"
#include "wvbi/road/road_config.hpp"
#include "wvbi/road/road_generator.hpp"
#include "wvbi/road/road_h5.hpp"

namespace wvbi::workflows {

namespace {

class RoadStage final : public Stage {
 public:
  std::string kind() const override { return "road"; }
  // 2: the root attributes schema/schema_version of h5::write_schema. 3: the inverse DFT as
  // P transforms of N/P points (the same sums, other round-off).
  std::string code_version() const override { return "road-3"; }
  std::string summary() const override {
    return "road roughness of two correlated wheel lines (ISO 8608, inverse FFT), HDF5";
  }
  std::string help() const override {
    return "Generate the road roughness of two wheel lines over the deck and its approach slabs\n"
           "(ISO 8608 PSD, paper Eq. 27; lines correlated as an isotropic surface, Eq. 15-16), by\n"
           "inverse FFT.\n"
           "Input: a YAML block (keys in docs/road.md: class or gd_n0_m3, waviness, n_min_cpm,\n"
           "n_max_cpm, dn_cpm, dx_m, deck_x_m, approach_m, wheel_lines, slope, seed, record).\n"
           "Output: HDF5 with x, y, r, slope and the target spectrum (docs/formats.md); prints\n"
           "each line's rms against the target.\n"
           "Example:\n"
           "  wvbi road examples/road/paper_class_a.yaml -o road.h5 --csv road.csv";
  }
  std::string csv_help() const override {
    return "Also write the samples as CSV (x_m,r0_m,r1_m,...)";
  }
  std::vector<std::filesystem::path> extra_outputs(const std::filesystem::path&,
                                                   const Extras& e) const override {
    if (e.csv.empty()) return {};
    return {e.csv};
  }
  void after_standalone(const std::filesystem::path& output, const Extras& e) const override {
    // Read back through the one reader (what the coupled solver sees).
    const road::RoadFile f = road::read_road_file(output.string());
    std::fputs(road::format_road_summary(f).c_str(), stdout);
    if (!e.csv.empty()) {
      road::write_road_csv(e.csv, f.profile);
      spdlog::info("road: wrote {}", e.csv);
    }
  }

  ParsedParams parse(const YAML::Node& params, const std::string& file,
                     const std::filesystem::path&, Diagnostics& diag) const override {
    ParsedParams out;
    road::RoadConfig c = road::parse_road_config(params, file, diag);
    out.canonical = road::canonical_yaml(c);
    out.config = std::move(c);
    return out;
  }

  void run(const ParsedParams& params, const StageContext& ctx) const override {
    const auto& c = std::any_cast<const road::RoadConfig&>(params.config);
    // The block's own seed wins; otherwise the pipeline's.
    const std::uint64_t seed = c.has_seed ? c.seed : ctx.seed;
    road::RoadReport rep;
    const auto t0 = std::chrono::steady_clock::now();
    const road::RoadProfile p = road::generate_road(c, seed, ctx.threads, &rep);
    const double generated_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double ms0 = 0, ms1 = 0;
    for (std::size_t k = 0; k < p.r[0].size(); ++k) {
      ms0 += p.r[0][k] * p.r[0][k];
      ms1 += p.r[1][k] * p.r[1][k];
    }
    const double m = static_cast<double>(p.samples());
    spdlog::info(
        "road: 2 lines x {} samples ({} to {} m, dx {} m), {} frequencies, FFT {} ({} x {}): rms "
        "{:.4g} / {:.4g} m; generated in {:.3f} s (coefficients {:.3f} s, FFT {:.3f} s)",
        p.samples(), p.x0_m, p.x_last_m(), p.dx_m, rep.bins, rep.fft_length, rep.fft_split,
        rep.fft_length / rep.fft_split,
        std::sqrt(ms0 / m), std::sqrt(ms1 / m), generated_s, rep.seconds_coefficients,
        rep.seconds_fft);
    const auto t1 = std::chrono::steady_clock::now();
    road::write_road_file(ctx.output.string(), p, c, seed, ctx.provenance);
    spdlog::info("road: wrote {} in {:.3f} s", ctx.output.filename().string(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count());
  }
};

}  // namespace

std::unique_ptr<Stage> make_road_stage() { return std::make_unique<RoadStage>(); }

}  // namespace wvbi::workflows
