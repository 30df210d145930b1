// `wvbi modal MODEL.inp [--fmax HZ] [--modes N] [--shift HZ] [-o modes.h5] [--csv modes.csv]`:
// the modal basis through the `modal` Stage, then the frequency table on stdout. Without -o the
// HDF5 file is written to a private temporary directory, read back for the table and removed:
// nothing lands at a path the user did not choose (docs/modal.md).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <stdlib.h>  // mkdtemp

#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "commands.hpp"
#include "stage_command.hpp"
#include "modal/modal_basis.hpp"
#include "workflows/stage.hpp"

namespace wvbi::app {

namespace {

struct ModalOptions {
  std::string model;
  std::optional<double> fmax_hz, shift_hz;
  std::optional<int> modes;
  std::string output;  // empty: keep no HDF5 file
  std::string csv;
  std::string dominant_set;
  std::string solver;  // "" = the stage default (lanczos)
  int threads = 0;
  bool force = false;
};

void print_table(const modal::ModalBasis& b) {
  const bool dom = b.dominant.size() == b.num_modes_stored();
  const bool eff = b.effective_mass.rows() == static_cast<Eigen::Index>(b.num_modes_stored());
  std::fputs(fmt::format("{:>5} {:>14} {:>12} {:<13}{}\n", "mode", "frequency_hz", "period_s", "dominant",
                         eff ? "  cum_X    cum_Y    cum_Z    cum_RX" : "").c_str(), stdout);
  for (std::size_t k = 0; k < b.num_modes_stored(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const double f = b.frequency_hz[i];
    std::string line = fmt::format("{:>5} {:>14.9f} {:>12} {:<13}", k + 1, f,
                                   f > 0 ? fmt::format("{:.6f}", 1.0 / f) : std::string("inf"),
                                   dom ? b.dominant[k] : std::string("-"));
    if (eff)
      line += fmt::format("  {:.4f}   {:.4f}   {:.4f}   {:.4f}", b.cumulative_ratio(i, 0), b.cumulative_ratio(i, 1),
                          b.cumulative_ratio(i, 2), b.cumulative_ratio(i, 3));
    std::fputs((line + "\n").c_str(), stdout);
  }
}

int run_modal(const workflows::pipeline::StageRegistry& stages, const ModalOptions& o) {
  const workflows::Stage* stage = stages.find("modal");
  if (!stage) throw std::runtime_error("the modal stage is not registered");
  // The flags become the same parameters a pipeline step would give (no second code path).
  YAML::Node params(YAML::NodeType::Map);
  params["model"] = o.model;
  if (o.fmax_hz) params["fmax_hz"] = *o.fmax_hz;
  if (o.modes) params["modes"] = *o.modes;
  if (o.shift_hz) params["shift_hz"] = *o.shift_hz;
  if (!o.dominant_set.empty()) params["dominant_set"] = o.dominant_set;
  if (!o.solver.empty()) params["solver"] = o.solver;
  Diagnostics diag;
  const workflows::ParsedParams parsed =
      stage->parse(params, "<command line>", std::filesystem::current_path(), diag);
  diag.log_warnings();
  diag.throw_if_errors();

  // Without -o: a private temporary directory, removed whatever happens.
  struct TemporaryDir {
    std::filesystem::path path;
    ~TemporaryDir() {
      std::error_code ignored;
      if (!path.empty()) std::filesystem::remove_all(path, ignored);
    }
  } scratch;
  StandaloneRun run;
  if (o.output.empty()) {
    std::string tmpl = (std::filesystem::temp_directory_path() / "wvbi-modal-XXXXXX").string();
    if (!::mkdtemp(tmpl.data()))
      throw std::runtime_error("modal: cannot create a temporary directory in " +
                               std::filesystem::temp_directory_path().string());
    scratch.path = tmpl;
    run.output = scratch.path / "modes.h5";
  } else {
    run.output = o.output;
  }
  run.threads = o.threads;
  run.force = o.force;
  if (!o.csv.empty()) run.extra_outputs.emplace_back(o.csv);
  run_stage_standalone(*stage, parsed, run);
  const modal::ModalBasis basis = modal::read_modal_basis(run.output.string());
  print_table(basis);
  if (basis.sturm_count >= 0)
    std::fputs(fmt::format("found {} of {} modes below f_max = {} Hz\n", basis.found_below_fmax,
                           basis.sturm_count, basis.fmax_hz.value_or(0.0))
                   .c_str(),
               stdout);
  else
    std::fputs(fmt::format("found {} of {} modes below {:.6g} Hz (Sturm count); kept the {} {}\n",
                           basis.sturm_window_count, basis.sturm_window_count, basis.sturm_upper_hz,
                           basis.num_modes_stored(), basis.shift_hz ? "nearest the shift" : "lowest")
                   .c_str(),
               stdout);
  if (!o.csv.empty()) {
    modal::write_modal_csv(basis, o.csv);  // atomic (AtomicFile)
    spdlog::info("modal: wrote {}", o.csv);
  }
  if (o.output.empty())
    spdlog::info("modal: no -o given: the modal basis was not kept (pass -o FILE.h5 to keep it)");
  else
    spdlog::info("modal: wrote {}", o.output);
  return 0;
}

}  // namespace

void add_modal_command(CLI::App& app, CommandSet& set) {
  auto opts = std::make_shared<ModalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "modal",
      "Compute the modal basis of a beam bridge model (Abaqus/CalculiX .inp): frequencies and\n"
      "mass-normalised mode shapes by sparse shift-invert Lanczos on an LDL^T factorisation of\n"
      "K - sigma M. Completeness is proved by a Sturm count: the run prints\n"
      "'found N of N modes below f_max' and never returns fewer modes than exist.\n"
      "  --modes N alone: the N lowest modes.   --fmax HZ: every mode below HZ.\n"
      "  --fmax with --modes: every mode below HZ but at most the N lowest (as Abaqus).\n"
      "  --shift HZ with --modes N: the N modes nearest HZ (negative HZ: -(2 pi HZ)^2, for free\n"
      "  models).\n"
      "  Neither --fmax nor --modes: the deck's own *STEP/*FREQUENCY request (number of modes,\n"
      "  maximum frequency) applies; an error if it has none.\n"
      "  --solver spectra: Spectra's SymGEigsShiftSolver at one shift instead of the default\n"
      "  sliced Lanczos (same Sturm proof; an independent reference, ~4x slower).\n"
      "Output: HDF5 modal basis (nodes, sets, frequencies, shapes for UX..RZ at every node,\n"
      "participation factors, effective masses, dominant motion; docs/formats.md) and, with\n"
      "--csv, a frequency table at 17 significant digits. Timing split and proof go to stderr.\n"
      "Example:\n"
      "  wvbi modal examples/deck/three_span_deck.inp --fmax 5 -o deck_modes.h5 --csv deck_modes.csv");
  cmd->add_option("model", opts->model, "Model deck (.inp)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--fmax", opts->fmax_hz, "All modes below this frequency, Hz")->check(CLI::PositiveNumber);
  cmd->add_option("--modes", opts->modes, "Number of modes (the N lowest, or a cap with --fmax)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--shift", opts->shift_hz, "Centre of the wanted spectrum, Hz (with --modes)");
  cmd->add_option("-o,--output", opts->output,
                  "Output HDF5 file (default: none; the table is printed and no file is kept)");
  cmd->add_option("--csv", opts->csv, "Also write the frequency table as CSV");
  cmd->add_option("--set", opts->dominant_set,
                  "Node set (e.g. DECK) whose motion decides each mode's dominant direction "
                  "(default: all nodes)");
  cmd->add_option("--solver", opts->solver,
                  "Eigensolver backend: lanczos (default, fast) or spectra (reference)")
      ->check(CLI::IsMember({"lanczos", "spectra"}));
  cmd->add_option("-j,--threads", opts->threads,
                  "Threads (default and maximum: all cores); the result does not depend on it")
      ->check(CLI::Range(0, 1 << 20));
  cmd->add_flag("--force", opts->force, "Replace output files even if they are read-only");
  cmd->callback([&set, opts] {
    set.selected = [stages = set.stages, opts] { return run_modal(*stages, *opts); };
  });
}

}  // namespace wvbi::app
