// Modal benchmark (docs/performance.md, "Modal basis"): the reference deck of
// deck_generator.hpp, written as .inp, then parse -> assembly -> 100 lowest modes, timed.
//   bench_modal [--chain N] [--modes N] [--threads N] [--slice N] [--repeat N] [--write-deck PATH]
//               [--solver lanczos|spectra]
//   bench_modal --smoke     (a short deck, quick, for CTest)
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <spdlog/spdlog.h>

#include "deck_generator.hpp"
#include "viaduct_generator.hpp"
#include "meshio/inp_reader.hpp"
#include "modal/eigensolver.hpp"
#include "modal/fe_system.hpp"
#include "modal/modal_basis.hpp"
#include "meshio/huge_pages.hpp"

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

int usage() {
  std::fputs("usage: bench_modal [--smoke] [--chain N] [--modes N] [--threads N] [--slice N] "
             "[--repeat N] [--write-deck PATH] [--solver lanczos|spectra]\n"
             "       [--viaduct SPANS [--span-m L] [--random-spans SEED] [--copies N] [--free-free]\n"
             "        [--massless-rotations] [--torsion-mechanism]]\n", stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  wvbi::use_huge_page_malloc(argv);  // as wvbi itself does (meshio/huge_pages.hpp)
  wvbi::bench::DeckSpec spec;
  int modes = 100, threads = 2, repeat = 1, slice = 0;
  std::string write_deck;
  bool smoke = false;
  wvbi::bench::ViaductSpec via;
  bool viaduct = false;
  auto backend = wvbi::modal::EigenOptions::Backend::Lanczos;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--smoke") smoke = true;
    else if (a == "--chain") spec.chain = std::atoi(next().c_str());
    else if (a == "--modes") modes = std::atoi(next().c_str());
    else if (a == "--threads") threads = std::atoi(next().c_str());
    else if (a == "--repeat") repeat = std::atoi(next().c_str());
    else if (a == "--slice") slice = std::atoi(next().c_str());
    else if (a == "--write-deck") write_deck = next();
    else if (a == "--viaduct") { viaduct = true; via.spans = std::atoi(next().c_str()); }
    else if (a == "--span-m") via.span_m = std::atof(next().c_str());
    else if (a == "--random-spans") via.random_seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--copies") via.copies = std::atoi(next().c_str());
    else if (a == "--free-free") via.free_free = true;
    else if (a == "--massless-rotations") via.massless_rotations = true;
    else if (a == "--torsion-mechanism") via.torsion_mechanism = true;
    else if (a == "--solver") {
      const std::string b = next();
      if (b == "spectra") backend = wvbi::modal::EigenOptions::Backend::Spectra;
      else if (b != "lanczos") return usage();
    }
    else if (a == "-v") spdlog::set_level(spdlog::level::debug);
    else return usage();
  }
  if (spec.chain < 1 || modes < 1 || threads < 1 || repeat < 1) return usage();
  if (smoke) {
    spec.element_length_m = 2.5;
    spec.pier_elements = 4;
    modes = 30;
  }
  const std::string path = write_deck.empty()
                               ? (std::filesystem::temp_directory_path() /
                                  ("wvbi_bench_deck_" + std::to_string(spec.chain) + "_" + std::to_string(getpid()) + ".inp")).string()
                               : write_deck;
  {
    // The deck text goes out of scope here: the timed runs read the file, as `wvbi modal` does.
    via.modes = modes;
    const std::string text = viaduct ? wvbi::bench::viaduct_inp(via) : wvbi::bench::reference_deck_inp(spec);
    std::ofstream os(path, std::ios::binary);
    os << text;
    if (!os) {
      std::fprintf(stderr, "cannot write %s\n", path.c_str());
      return 1;
    }
    if (!write_deck.empty()) {
      std::printf("wrote %s (%zu bytes)\n", path.c_str(), text.size());
      return 0;
    }
  }

  try {
    double best_total = 1e300;
    for (int r = 0; r < repeat; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      auto t = t0;
      const wvbi::meshio::Model model = wvbi::meshio::read_inp(path);
      const double parse_s = since(t);
      t = std::chrono::steady_clock::now();
      const wvbi::modal::FeSystem sys = wvbi::modal::assemble(model);
      const double assembly_s = since(t);
      wvbi::modal::EigenOptions o;
      o.num_modes = modes;
      o.threads = threads;
      o.modes_per_slice = slice;
      o.backend = backend;
      t = std::chrono::steady_clock::now();
      const double cpu0 = cpu_seconds();
      const wvbi::modal::EigenResult eig = wvbi::modal::solve_eigenproblem(sys.K, sys.M, o);
      const double solve_s = since(t);
      const double solve_cpu_s = cpu_seconds() - cpu0;
      const double total = since(t0);
      t = std::chrono::steady_clock::now();
      const double post_cpu0 = cpu_seconds();
      wvbi::modal::BasisOptions bo;
      bo.threads = threads;
      const wvbi::modal::ModalBasis basis = wvbi::modal::make_modal_basis(model, sys, eig, bo);
      const double post_s = since(t);
      const double post_cpu_s = cpu_seconds() - post_cpu0;
      best_total = std::min(best_total, total);
      std::printf(
          "deck x%d: %ld nodes, %ld DOF, %d modes (f1 = %.6f Hz, f%d = %.6f Hz), %d windows, "
          "%lld restarts, %lld op applications, %d reruns, ortho err %.1e, residual %.1e\n",
          spec.chain, static_cast<long>(sys.num_nodes()), static_cast<long>(sys.K.rows()),
          static_cast<int>(eig.omega2.size()), basis.frequency_hz[0], modes,
          basis.frequency_hz[basis.frequency_hz.size() - 1], eig.slices, eig.lanczos_restarts, eig.operator_applications,
          eig.reruns, eig.orthonormality_error, eig.max_relative_residual);
      std::printf(
          "  wall end to end %.3f s = parse %.3f + assembly %.3f + solve %.3f (factorisation %.3f, "
          "Lanczos %.3f incl. merge %.3f, Sturm %.3f); participation+classification %.3f s (CPU %.3f s); threads %d; solve CPU %.3f s\n",
          total, parse_s, assembly_s, solve_s, eig.timings.factorisation_s, eig.timings.lanczos_s,
          eig.timings.merge_s, eig.timings.sturm_s, post_s, post_cpu_s, threads, solve_cpu_s);
    }
    std::printf("best wall end to end %.3f s, peak RSS %.0f MB\n", best_total, peak_rss_mb());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_modal: %s\n", e.what());
    return 1;
  }
  std::filesystem::remove(path);
  return 0;
}
