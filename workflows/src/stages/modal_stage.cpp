// Stage kind `modal`: the modal basis of a beam bridge model (.inp) by sparse shift-invert
// Lanczos with a Sturm-count completeness proof, written as the HDF5 of docs/formats.md
// ("Modal basis (HDF5)"). `wvbi modal` and the pipeline engine both run it through here.
#include <spdlog/spdlog.h>

#include <any>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <utility>

#include "meshio/inp_reader.hpp"
#include "meshio/progress.hpp"
#include "modal/eigensolver.hpp"
#include "modal/fe_system.hpp"
#include "modal/modal_basis.hpp"
#include "modal/zero_modes.hpp"
#include "workflows/stage.hpp"
#include "meshio/config_reader.hpp"
#include "meshio/path_probe.hpp"

namespace wvbi::workflows {

namespace {

// The eigensolver backends by their configuration spelling (docs/eigensolver.md).
const std::vector<std::pair<std::string, modal::EigenOptions::Backend>> kSolvers{
    {"lanczos", modal::EigenOptions::Backend::Lanczos},
    {"spectra", modal::EigenOptions::Backend::Spectra}};

struct ModalConfig {
  std::filesystem::path model;  // resolved, for reading
  // As written in the config: goes into the task key and the output (the file's content is
  // hashed separately), so moving the checkout changes neither.
  std::string model_as_written;
  SourceLocation where;  // of the parameters, for the error when no request is given anywhere
  std::optional<double> fmax_hz, shift_hz;
  std::optional<int> modes;
  modal::EigenOptions::Backend solver = modal::EigenOptions::Backend::Lanczos;
  std::string dominant_set;  // node set for the dominant motion; "" = every node
  bool has_selection = false;
  modal::ModeSelection selection;
};

// What to compute: the parameters' request, or else the deck's *FREQUENCY data line (number of
// modes, maximum frequency). Its shift point is only a solver hint in Abaqus and is not used.
struct Request {
  std::optional<double> fmax_hz, shift_hz;
  std::optional<int> modes;
};

Request effective_request(const ModalConfig& c, const meshio::Model& model) {
  if (c.fmax_hz || c.modes) return {c.fmax_hz, c.shift_hz, c.modes};
  const auto& f = model.frequency;
  if (!f || (!f->num_modes && !f->max_frequency_hz))
    throw SourceError(c.where,
                      "modal: no 'fmax_hz' or 'modes' given (CLI: --fmax, --modes) and the model " +
                          c.model_as_written +
                          " has no *FREQUENCY step with a number of modes or a maximum frequency");
  const Request r{f->max_frequency_hz, std::nullopt, f->num_modes};
  spdlog::info("modal: using the model's *FREQUENCY request ({}): the {} lowest modes{}",
               f->where.str(), r.modes ? std::to_string(*r.modes) : std::string("all"),
               r.fmax_hz ? fmt::format(" below {} Hz", *r.fmax_hz) : std::string());
  if (f->min_frequency_hz && *f->min_frequency_hz > 0)
    spdlog::warn("{}: *FREQUENCY minimum frequency {} Hz ignored: wvbi returns every mode from the "
                 "lowest, so that the basis is complete",
                 f->where.str(), *f->min_frequency_hz);
  return r;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class ModalStage final : public Stage {
 public:
  std::string kind() const override { return "modal"; }
  std::string code_version() const override { return "modal-2"; }  // 2: schema attributes
  std::string summary() const override {
    return "modal basis of a beam FE model (.inp): shift-invert Lanczos + Sturm proof, HDF5";
  }
  bool uses_seed() const override { return false; }
  // `wvbi modal MODEL.inp --fmax HZ ...` (workflows/app/cmd_modal.cpp): flags, not a YAML file.
  Command command() const override { return Command::custom; }

  ParsedParams parse(const YAML::Node& params, const std::string& file,
                     const std::filesystem::path& base_dir, Diagnostics& diag) const override {
    config::ConfigReader r(params, file, diag, "modal");
    ModalConfig c;
    const std::string model = r.string("model");
    c.model_as_written = model;
    if (!model.empty()) {
      std::filesystem::path p(model);
      c.model = std::filesystem::absolute(p.is_absolute() ? p : base_dir / p).lexically_normal();
      const PathProbe probe = probe_path(c.model);
      if (!probe.is_file()) r.error("model", path_problem(c.model, probe, "model file"));
    }
    c.fmax_hz = r.optional_number("fmax_hz", config::positive());
    if (r.has("modes")) c.modes = static_cast<int>(r.integer("modes", config::Range{1, 1e7}));
    c.shift_hz = r.optional_number("shift_hz");
    // Neither fmax_hz nor modes: the deck's own *FREQUENCY request applies (checked in run()).
    c.where = r.where();
    if (c.shift_hz && !c.modes && !c.fmax_hz)
      diag.error(r.where("shift_hz"), "modal: 'shift_hz' needs 'modes' (the N nearest the shift)");
    c.solver = r.choice("solver", kSolvers, modal::EigenOptions::Backend::Lanczos);
    c.dominant_set = r.string("dominant_set", "");
    for (char& ch : c.dominant_set) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    if (r.has("select")) {
      c.has_selection = true;
      config::ConfigReader s = r.child("select");
      c.selection.fmax_hz = s.optional_number("fmax_hz", config::positive());
      if (s.has("count")) c.selection.count = static_cast<int>(s.integer("count", config::Range{0, 1e7}));
      if (s.has("cumulative_mass")) {
        const YAML::Node cm = s.raw("cumulative_mass");
        if (!cm.IsMap()) {
          s.error("cumulative_mass", "expected a mapping of direction to ratio, e.g. {Y: 0.9, Z: 0.9}");
        } else {
          config::ConfigReader cr(cm, file, diag, "modal.select.cumulative_mass");
          for (const char* d : {"X", "Y", "Z", "RX", "RY", "RZ"})
            if (cr.has(d)) c.selection.cumulative_mass[d] = cr.number(d, config::Range{0, 1, true, false});
          cr.finish();
        }
      }
      if (s.has("dominant")) {
        const YAML::Node d = s.raw("dominant");
        const std::vector<std::string> motions{"longitudinal", "lateral", "vertical", "torsional"};
        if (!d.IsSequence()) {
          s.error("dominant", "expected a list, e.g. [lateral, vertical, torsional]");
        } else {
          for (const auto& item : d) {
            const std::string m = item.as<std::string>("");
            if (std::find(motions.begin(), motions.end(), m) == motions.end())
              diag.error(config::location_of(item, file),
                         "modal: unknown dominant motion '" + m +
                             "' (expected longitudinal, lateral, vertical or torsional)");
            else
              c.selection.dominant.insert(m);
          }
        }
      }
      s.finish();
    }
    r.finish();

    ParsedParams out;
    YAML::Node canon(YAML::NodeType::Map);
    if (!c.dominant_set.empty()) canon["dominant_set"] = c.dominant_set;
    if (c.fmax_hz) canon["fmax_hz"] = *c.fmax_hz;
    canon["model"] = c.model_as_written;
    if (c.modes) canon["modes"] = *c.modes;
    if (c.has_selection) {
      YAML::Node sel(YAML::NodeType::Map);
      if (c.selection.count) sel["count"] = *c.selection.count;
      for (const auto& [d, v] : c.selection.cumulative_mass) sel["cumulative_mass"][d] = v;
      for (const auto& m : c.selection.dominant) sel["dominant"].push_back(m);
      if (c.selection.fmax_hz) sel["fmax_hz"] = *c.selection.fmax_hz;
      canon["select"] = sel;
    }
    if (c.shift_hz) canon["shift_hz"] = *c.shift_hz;
    canon["solver"] = config::name_of(kSolvers, c.solver);
    out.canonical = canon;
    // The deck and every file it *INCLUDEs: editing any of them must re-run the task.
    if (!c.model.empty() && probe_path(c.model).is_file()) {
      try {
        for (const auto& f : meshio::inp_source_files(c.model.string())) out.input_files.push_back(f);
      } catch (const SourceError& e) {
        for (const auto& d : e.diagnostics()) diag.error(d.where, d.message);
      }
    } else if (!c.model.empty()) {
      out.input_files.push_back(c.model);
    }
    out.config = std::move(c);
    return out;
  }

  void run(const ParsedParams& params, const StageContext& ctx) const override {
    const auto& c = std::any_cast<const ModalConfig&>(params.config);
    Progress progress("modal", 5, 2.0);
    auto t0 = std::chrono::steady_clock::now();
    const meshio::Model model = meshio::read_inp(c.model.string());
    for (const auto& w : model.warnings) spdlog::warn("{}", w.str());
    const double parse_s = seconds_since(t0);
    progress.advance();

    t0 = std::chrono::steady_clock::now();
    const Request req = effective_request(c, model);
    const modal::FeSystem sys = modal::assemble(model);
    for (const auto& w : sys.warnings) spdlog::warn("{}", w.str());
    const double assembly_s = seconds_since(t0);
    progress.advance();
    spdlog::info("modal: {} nodes, {} free DOFs (of {}), total mass {:.6g} kg", sys.num_nodes(),
                 sys.K.rows(), 6 * sys.num_nodes(), sys.total_mass);

    modal::EigenOptions eo;
    eo.fmax_hz = req.fmax_hz;
    eo.num_modes = req.modes;
    eo.shift_hz = req.shift_hz;
    eo.threads = std::max(1, ctx.threads);
    eo.backend = c.solver;
    // Solver failures name the deck (the model's file), as the parser's errors do.
    modal::EigenResult eig = [&] {
      try {
        return modal::solve_eigenproblem(sys.K, sys.M, eo);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("{}: {}", c.model_as_written, e.what()));
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(fmt::format("{}: {}", c.model_as_written, e.what()));
      }
    }();
    progress.advance();
    for (const auto& note : eig.notes) spdlog::warn("modal: {}", note);
    for (const auto& line : modal::diagnose_zero_modes(sys, eig).messages)
      spdlog::warn("modal: {}: {}", c.model_as_written, line);

    t0 = std::chrono::steady_clock::now();
    modal::BasisOptions bo;
    bo.dominant_set = c.dominant_set;
    bo.threads = eo.threads;
    modal::ModalBasis basis = modal::make_modal_basis(model, sys, eig, bo);
    eig.phi = Eigen::MatrixXd();  // the basis holds the shapes now: 8 n m bytes less at the output's peak
    basis.model_path = c.model_as_written;
    basis.fmax_hz = req.fmax_hz;
    basis.num_modes = req.modes;
    basis.shift_hz = req.shift_hz;
    if (c.has_selection) {
      const auto keep = modal::select_modes(basis, c.selection);
      spdlog::info("modal: selection keeps {} of {} modes", keep.size(), basis.num_modes_stored());
      basis = modal::subset(std::move(basis), keep);
    }
    progress.advance();
    modal::write_modal_basis(basis, ctx.output.string(), ctx.provenance);
    const double output_s = seconds_since(t0);
    progress.advance();
    progress.finish();

    if (eig.sturm_count >= 0) {
      spdlog::info("modal: found {} of {} modes below f_max = {} Hz (Sturm count){}",
                   eig.found_below_fmax, eig.sturm_count, *req.fmax_hz,
                   eig.capped_by_num_modes ? fmt::format(", capped to the lowest {} by 'modes'", *req.modes) : "");
    } else {
      spdlog::info("modal: found {} of {} modes in the Sturm window below {:.6g} Hz; returned the {} {}",
                   eig.sturm_window_count, eig.sturm_window_count, basis.sturm_upper_hz, eig.omega2.size(),
                   req.shift_hz ? "nearest the shift" : "lowest");
    }
    spdlog::info("modal: solver {}: M-orthonormality error {:.2e}, max relative residual {:.2e}, {} window(s), "
                 "{} deflated rerun(s)", config::name_of(kSolvers, c.solver), eig.orthonormality_error, eig.max_relative_residual, eig.slices,
                 eig.reruns);
    const auto& t = eig.timings;
    spdlog::info("modal: time: parse {:.3f} s, assembly {:.3f} s, factorisation {:.3f} s, Lanczos {:.3f} s, "
                 "Sturm {:.3f} s, output {:.3f} s", parse_s, assembly_s, t.factorisation_s, t.lanczos_s,
                 t.sturm_s, output_s);
  }
};

}  // namespace

std::unique_ptr<Stage> make_modal_stage() { return std::make_unique<ModalStage>(); }

}  // namespace wvbi::workflows
