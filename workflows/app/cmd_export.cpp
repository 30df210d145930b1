// `wvbi export FILE.h5 ...`: a wvbi output in the formats other tools read (docs/interop.md):
// VTK XML (.vtu/.pvd) for ParaView, TurbSim .bts for OpenFAST users, mode-shape CSV. The kind of
// FILE is told by its schema attribute; every conversion is the owning library's writer.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "meshio/mode_set.hpp"
#include "meshio/h5io.hpp"
#include "modal/mode_set_export.hpp"
#include "modal/modal_basis.hpp"
#include "modal/vtu_export.hpp"
#include "wvbi/buffeting/buffeting_vtu.hpp"
#include "wvbi/vbi/vbi_vtu.hpp"
#include "wvbi/wind/turbsim_bts.hpp"
#include "wvbi/wind/wind_h5.hpp"

namespace wvbi::app {

namespace {

struct ExportOptions {
  std::string file, vtu_dir, bts, csv, modes, node_set;
  bool pvd = false, binary = false, monitored = false;
  std::size_t every = 1;
};

enum class FileKind { modal, wind, buffeting, vbi };

const char* kind_name(FileKind k) {
  switch (k) {
    case FileKind::modal: return "modal basis";
    case FileKind::wind: return "wind field";
    case FileKind::buffeting: return "buffeting response";
    case FileKind::vbi: return "vbi run";
  }
  return "?";
}

// The root attribute `schema` names the format (docs/formats.md); each reader checks it again.
FileKind detect_kind(const std::string& path) {
  std::string schema;
  {
    auto lock = h5::lock();
    H5::H5File f = h5::open_file(path);
    H5::Group root = f.openGroup("/");
    if (h5::has_attr(root, "schema")) schema = h5::attr_string(root, "schema");
  }
  if (schema == modal::kModalBasisSchema.name) return FileKind::modal;
  if (schema == wind::kWindFieldSchema.name) return FileKind::wind;
  if (schema == buffeting::kBuffetingSchema.name) return FileKind::buffeting;
  if (schema == vbi::kVbiSchema.name) return FileKind::vbi;
  throw std::runtime_error(fmt::format(
      "'{}': {}: wvbi export reads a modal basis ({}), a wind field ({}), a buffeting response "
      "({}) or a vbi run ({})", path, schema.empty() ? "no schema attribute" : "schema '" + schema + "'",
      modal::kModalBasisSchema.name, wind::kWindFieldSchema.name, buffeting::kBuffetingSchema.name,
      vbi::kVbiSchema.name));
}

void refuse(bool given, const char* option, FileKind k, const char* what) {
  if (given)
    throw std::runtime_error(fmt::format("{} does not apply to a {} ({})", option, kind_name(k), what));
}

modal::VtuExportOptions vtu_options(const ExportOptions& o) {
  modal::VtuExportOptions v;
  v.encoding = o.binary ? vtk::Encoding::appended_raw : vtk::Encoding::ascii;
  v.node_set = o.node_set;
  v.monitored = o.monitored;
  v.pvd = o.pvd;
  v.stride = o.every;
  return v;
}

void report(const std::vector<std::filesystem::path>& files) {
  if (files.empty()) return;
  std::printf("wrote %zu file(s) in %s: %s%s\n", files.size(),
              files.front().parent_path().string().c_str(),
              files.front().filename().string().c_str(),
              files.size() > 1 ? (" ... " + files.back().filename().string()).c_str() : "");
}

modal::ModalBasis response_basis(const ExportOptions& o, FileKind k) {
  if (o.modes.empty())
    throw std::runtime_error(fmt::format(
        "--vtu of a {} needs --modes MODES.h5: the response file holds modal coordinates, the "
        "shapes are in the modal basis it was computed with", kind_name(k)));
  return modal::read_modal_basis(o.modes);
}

int run_export(const ExportOptions& o) {
  if (o.vtu_dir.empty() && o.bts.empty() && o.csv.empty())
    throw std::runtime_error("nothing to export: give --vtu DIR, --bts FILE or --csv FILE");
  if (o.every == 0) throw std::runtime_error("--every must be at least 1");
  if (o.monitored && !o.node_set.empty())
    throw std::runtime_error("give --set NAME or --monitored, not both");
  const FileKind kind = detect_kind(o.file);
  switch (kind) {
    case FileKind::modal: {
      refuse(!o.bts.empty(), "--bts", kind, "a .bts file holds a wind field");
      refuse(!o.modes.empty(), "--modes", kind, "the file is the modal basis");
      refuse(o.monitored, "--monitored", kind, "a modal basis monitors no node: use --set NAME");
      const modal::ModalBasis basis = modal::read_modal_basis(o.file);
      if (!o.vtu_dir.empty()) report(modal::export_modes_vtu(basis, o.vtu_dir, vtu_options(o)));
      if (!o.csv.empty()) {
        meshio::write_csv_modes(modal::to_mode_set(basis, o.file), o.csv);
        std::printf("wrote %s: %zu modes x %zu nodes\n", o.csv.c_str(), basis.num_modes_stored(),
                    basis.num_nodes());
      }
      return 0;
    }
    case FileKind::wind: {
      refuse(!o.vtu_dir.empty(), "--vtu", kind, "export a response or a modal basis");
      refuse(o.monitored, "--monitored", kind, "it applies to --vtu of a response");
      refuse(!o.csv.empty(), "--csv", kind, "the CSV layout is that of mode shapes");
      const wind::WindFile w = wind::read_wind_file(o.file);
      const double x_center = 0.5 * (w.x.minCoeff() + w.x.maxCoeff());
      const std::string description = fmt::format(
          "wvbi wind field {}: beta_deg={:.17g} x_center_m={:.17g} seed={}; axes X=+y Y=-(x-x_center) Z=z",
          std::filesystem::path(o.file).filename().string(), w.config.beta_deg, x_center, w.seed);
      const wind::BtsFile b = wind::wind_to_bts(w, description);
      wind::write_bts(o.bts, b);
      std::printf("wrote %s: %d x %d grid (dy = %g m, dz = %g m), %lld steps of %g s, x_center_m = %.17g\n",
                  o.bts.c_str(), b.ny, b.nz, b.dy_m, b.dz_m, static_cast<long long>(b.steps()),
                  b.dt_s, x_center);
      return 0;
    }
    case FileKind::buffeting: {
      refuse(!o.bts.empty() || !o.csv.empty(), "--bts/--csv", kind, "only --vtu applies");
      if (o.vtu_dir.empty()) throw std::runtime_error("a buffeting response exports with --vtu DIR");
      const buffeting::BuffetingResult r = buffeting::read_buffeting_file(o.file);
      report(buffeting::export_response_vtu(r, response_basis(o, kind), o.vtu_dir, vtu_options(o)));
      return 0;
    }
    case FileKind::vbi: {
      refuse(!o.bts.empty() || !o.csv.empty(), "--bts/--csv", kind, "only --vtu applies");
      if (o.vtu_dir.empty()) throw std::runtime_error("a vbi run exports with --vtu DIR");
      const vbi::VbiOutput run = vbi::read_vbi_file(o.file);
      report(vbi::export_run_vtu(run, response_basis(o, kind), o.vtu_dir, vtu_options(o)));
      return 0;
    }
  }
  return 1;
}

}  // namespace

void add_export_command(CLI::App& app, CommandSet& set) {
  auto opts = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write a wvbi output in the formats other tools read (docs/interop.md); the kind of FILE is\n"
      "told by its schema attribute.\n"
      "  modal basis:  --vtu DIR (DIR/modes.vtu: every mode as point vectors, frequencies as field\n"
      "                data; --pvd adds one file per mode and DIR/modes.pvd), --csv FILE (the\n"
      "                mode,frequency_hz,node,ux,...,rz layout `meshio` reads back)\n"
      "  wind field:   --bts FILE (TurbSim full-field binary; the points must be a rectangular\n"
      "                x-z grid with even spacings)\n"
      "  buffeting response, vbi run: --vtu DIR --modes MODES.h5 (a .pvd time series of the\n"
      "                displacement u = sum phi_i q_i(t) at every node, of --set NAME, or of\n"
      "                the run's monitored nodes with --monitored)\n"
      "Examples:\n"
      "  wvbi export modes.h5 --vtu paraview --pvd      # then open paraview/modes.pvd\n"
      "  wvbi export wind.h5 --bts wind.bts\n"
      "  wvbi export response.h5 --vtu response --modes modes.h5 --set DECK --every 10 --binary");
  cmd->add_option("file", opts->file, "HDF5 file written by wvbi")->required()->check(CLI::ExistingFile);
  cmd->add_option("--vtu", opts->vtu_dir, "Directory for VTK XML files (.vtu, .pvd)");
  cmd->add_flag("--pvd", opts->pvd, "Modes: also one .vtu per mode and modes.pvd (step = mode)");
  cmd->add_flag("--binary", opts->binary, "VTU data appended raw binary instead of ASCII");
  cmd->add_option("--set", opts->node_set, "Export only this node set (and its elements)");
  cmd->add_flag("--monitored", opts->monitored, "Histories: only the run's monitored nodes");
  cmd->add_option("--every", opts->every, "Histories: every N-th time step (default 1)");
  cmd->add_option("--modes", opts->modes, "Modal basis the response was computed with")
      ->check(CLI::ExistingFile);
  cmd->add_option("--bts", opts->bts, "TurbSim .bts file to write (wind field)");
  cmd->add_option("--csv", opts->csv, "Mode-shape CSV file to write (modal basis)");
  cmd->callback([&set, opts] { set.selected = [opts] { return run_export(*opts); }; });
}

}  // namespace wvbi::app
