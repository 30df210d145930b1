// Modal benchmark (docs/performance.md, "Modal basis"): a generated deck written as .inp, then
// parse -> assembly -> eigensolver -> modal basis -> HDF5 + CSV output, timed end to end.
//   bench_modal [--chain N] [--modes N] [--threads N] [--slice N] [--repeat N] [--write-deck PATH]
//               [--solver lanczos|spectra] [--coarse] [--no-output] [-v]
//               [--viaduct SPANS [--span-m L] [--random-spans SEED] [--copies N] [--free-free]
//                [--massless-rotations] [--torsion-mechanism]]
//   bench_modal --family small|large|all   every deck of the family (issue 11), each in its own
//                                          process (peak RSS per deck), worst case per class
//   bench_modal --smoke                    the small family on coarse decks (CTest)
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "deck_generator.hpp"
#include "meshio/huge_pages.hpp"
#include "meshio/inp_reader.hpp"
#include "modal/eigensolver.hpp"
#include "modal/fe_system.hpp"
#include "modal/modal_basis.hpp"
#include "viaduct_generator.hpp"

extern char** environ;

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
  std::fputs("usage: bench_modal [--smoke] [--family small|large|all] [--chain N] [--modes N] [--threads N]\n"
             "       [--slice N] [--repeat N] [--write-deck PATH] [--solver lanczos|spectra] [--coarse]\n"
             "       [--no-output] [-v] [--viaduct SPANS [--span-m L] [--random-spans SEED] [--copies N]\n"
             "        [--free-free] [--massless-rotations] [--torsion-mechanism]]\n", stderr);
  return 2;
}

// One member of the family: its arguments, its class and the target for it.
struct Member {
  std::string name;
  std::vector<std::string> args;
  std::string cls;      // "16k", "16k/1000 modes", "165k"
  double target_s;      // end-to-end wall target
  double target_mb;     // peak RSS target (0: none)
};

std::vector<Member> family(const std::string& which, bool smoke) {
  std::vector<Member> small = {
      {"reference 18-span deck", {}, "16k", 0.25, 0},
      {"18 identical spans", {"--viaduct", "18"}, "16k", 0.25, 0},
      {"18 random spans (seed 7)", {"--viaduct", "18", "--random-spans", "7"}, "16k", 0.25, 0},
      {"9 spans, twin bridges", {"--viaduct", "9", "--copies", "2"}, "16k", 0.25, 0},
      {"18 spans, massless rotations", {"--viaduct", "18", "--massless-rotations"}, "16k", 0.25, 0},
      {"18 spans, free-free", {"--viaduct", "18", "--free-free"}, "16k", 0.25, 0},
      {"reference deck, 1,000 modes", {"--modes", "1000"}, "16k/1000 modes", 3.0, 0},
  };
  std::vector<Member> large = {
      {"reference deck chained 10x", {"--chain", "10"}, "165k", 3.0, 600},
      {"180 identical spans", {"--viaduct", "180"}, "165k", 3.0, 600},
      {"180 random spans (seed 7)", {"--viaduct", "180", "--random-spans", "7"}, "165k", 3.0, 600},
      {"90 spans, twin viaducts", {"--viaduct", "90", "--copies", "2"}, "165k", 3.0, 600},
      {"180 spans, massless rotations", {"--viaduct", "180", "--massless-rotations"}, "165k", 3.0, 600},
      {"180 spans, free-free", {"--viaduct", "180", "--free-free"}, "165k", 3.0, 600},
      {"250 identical 50-m spans", {"--viaduct", "250", "--span-m", "50"}, "165k", 3.0, 600},
  };
  if (smoke) {
    // Coarse decks, fewer spans and modes: the same code paths in seconds.
    small = {
        {"reference deck (coarse)", {"--coarse", "--modes", "30"}, "smoke", 0, 0},
        {"6 identical spans (coarse)", {"--coarse", "--viaduct", "6", "--modes", "30"}, "smoke", 0, 0},
        {"6 random spans (coarse)", {"--coarse", "--viaduct", "6", "--random-spans", "7", "--modes", "30"}, "smoke", 0, 0},
        {"3 spans, twin (coarse)", {"--coarse", "--viaduct", "3", "--copies", "2", "--modes", "30"}, "smoke", 0, 0},
        {"6 spans, massless rotations (coarse)",
         {"--coarse", "--viaduct", "6", "--massless-rotations", "--modes", "30"}, "smoke", 0, 0},
        {"6 spans, free-free (coarse)", {"--coarse", "--viaduct", "6", "--free-free", "--modes", "30"}, "smoke", 0, 0},
    };
    return small;
  }
  std::vector<Member> out;
  if (which == "small" || which == "all") out.insert(out.end(), small.begin(), small.end());
  if (which == "large" || which == "all") out.insert(out.end(), large.begin(), large.end());
  return out;
}

struct Measured {
  bool ok = false;
  double wall = 0, cpu = 0, rss_mb = 0;  // end to end in the child (wall and CPU); its peak RSS
};

// Runs this benchmark on one member in a child process; the child reports its end-to-end wall
// and CPU time (parse to output) through a pipe, wait4() gives its peak RSS.
Measured run_member(const Member& m, const std::vector<std::string>& common) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  std::vector<std::string> args{"/proc/self/exe"};
  args.insert(args.end(), m.args.begin(), m.args.end());
  args.insert(args.end(), common.begin(), common.end());
  args.push_back("--report-fd");
  args.push_back(std::to_string(fds[1]));
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  Measured out;
  if (rc != 0) {
    close(fds[0]);
    return out;
  }
  std::string report;
  char buf[256];
  for (ssize_t got; (got = read(fds[0], buf, sizeof buf)) > 0;) report.append(buf, static_cast<std::size_t>(got));
  close(fds[0]);
  int status = 0;
  rusage u{};
  if (wait4(pid, &status, 0, &u) != pid) return out;
  out.rss_mb = static_cast<double>(u.ru_maxrss) / 1024.0;
  out.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && std::sscanf(report.c_str(), "%lf %lf", &out.wall, &out.cpu) == 2;
  return out;
}

int run_family(const std::string& which, bool smoke, const std::vector<std::string>& common) {
  const std::vector<Member> members = family(which, smoke);
  if (members.empty()) return usage();
  struct Row {
    const Member* m;
    Measured r;
  };
  std::vector<Row> rows;
  bool all_ok = true;
  for (const Member& m : members) {
    std::printf("== %s\n", m.name.c_str());
    std::fflush(stdout);
    rows.push_back({&m, run_member(m, common)});
    all_ok = all_ok && rows.back().r.ok;
  }
  std::printf("\n%-38s %-15s %9s %9s %9s  %s\n", "deck", "class", "wall s", "CPU s", "RSS MB", "target");
  for (const Row& row : rows) {
    if (!row.r.ok) {
      std::printf("%-38s %-15s FAILED\n", row.m->name.c_str(), row.m->cls.c_str());
      continue;
    }
    std::string target = row.m->target_s > 0 ? fmt::format("{} s", row.m->target_s) : "-";
    if (row.m->target_mb > 0) target += fmt::format(", {} MB", row.m->target_mb);
    std::printf("%-38s %-15s %9.3f %9.3f %9.0f  %s\n", row.m->name.c_str(), row.m->cls.c_str(), row.r.wall, row.r.cpu,
                row.r.rss_mb, target.c_str());
  }
  // The worst member of each class, by wall time (and memory where there is a target).
  std::vector<std::string> classes;
  for (const Row& row : rows)
    if (std::find(classes.begin(), classes.end(), row.m->cls) == classes.end()) classes.push_back(row.m->cls);
  for (const std::string& cls : classes) {
    const Row* worst = nullptr;
    const Row* fattest = nullptr;
    for (const Row& row : rows)
      if (row.m->cls == cls && row.r.ok) {
        if (!worst || row.r.wall > worst->r.wall) worst = &row;
        if (!fattest || row.r.rss_mb > fattest->r.rss_mb) fattest = &row;
      }
    if (!worst) continue;
    const bool met = worst->m->target_s <= 0 || worst->r.wall <= worst->m->target_s;
    std::printf("worst %s: %.3f s wall (%.3f s CPU) on \"%s\"%s; peak RSS %.0f MB on \"%s\"%s\n", cls.c_str(),
                worst->r.wall, worst->r.cpu, worst->m->name.c_str(),
                worst->m->target_s > 0 ? (met ? " [target met]" : " [TARGET MISSED]") : "", fattest->r.rss_mb,
                fattest->m->name.c_str(),
                fattest->m->target_mb > 0 ? (fattest->r.rss_mb <= fattest->m->target_mb ? " [target met]" : " [TARGET MISSED]")
                                          : "");
  }
  if (!all_ok) std::printf("some decks FAILED (see above)\n");
  return all_ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  wvbi::use_huge_page_malloc(argv);  // as wvbi itself does (meshio/huge_pages.hpp)
  wvbi::bench::DeckSpec spec;
  int modes = 100, threads = 2, repeat = 1, slice = 0, report_fd = -1;
  std::string write_deck, family_name;
  bool smoke = false, coarse = false, output = true;
  wvbi::bench::ViaductSpec via;
  bool viaduct = false;
  auto backend = wvbi::modal::EigenOptions::Backend::Lanczos;
  std::vector<std::string> passed_on;  // options every member of a family run gets
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--smoke") smoke = true;
    else if (a == "--family") family_name = next();
    else if (a == "--report-fd") report_fd = std::atoi(next().c_str());
    else if (a == "--chain") spec.chain = std::atoi(next().c_str());
    else if (a == "--modes") modes = std::atoi(next().c_str());
    else if (a == "--threads") { threads = std::atoi(next().c_str()); passed_on.insert(passed_on.end(), {a, argv[i]}); }
    else if (a == "--repeat") repeat = std::atoi(next().c_str());
    else if (a == "--slice") { slice = std::atoi(next().c_str()); passed_on.insert(passed_on.end(), {a, argv[i]}); }
    else if (a == "--write-deck") write_deck = next();
    else if (a == "--coarse") coarse = true;
    else if (a == "--no-output") { output = false; passed_on.push_back(a); }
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
      passed_on.insert(passed_on.end(), {a, b});
    }
    else if (a == "-v") { spdlog::set_level(spdlog::level::debug); passed_on.push_back(a); }
    else return usage();
  }
  if (spec.chain < 1 || modes < 1 || threads < 1 || repeat < 1 || via.spans < 1 || via.copies < 1) return usage();
  if (smoke || !family_name.empty()) return run_family(family_name, smoke, passed_on);
  if (coarse) {
    spec.element_length_m = via.element_length_m = 2.5;
    spec.pier_elements = via.pier_elements = 4;
  }
  const std::string stem = std::filesystem::temp_directory_path() /
                           ("wvbi_bench_deck_" + std::to_string(spec.chain) + "_" + std::to_string(getpid()));
  const std::string path = write_deck.empty() ? stem + ".inp" : write_deck;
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

  int rc = 0;
  try {
    double best_total = 1e300, best_cpu = 0;
    for (int r = 0; r < repeat; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      const double total_cpu0 = cpu_seconds();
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
      wvbi::modal::EigenResult eig = wvbi::modal::solve_eigenproblem(sys.K, sys.M, o);
      const double solve_s = since(t);
      const double solve_cpu_s = cpu_seconds() - cpu0;
      t = std::chrono::steady_clock::now();
      const double post_cpu0 = cpu_seconds();
      wvbi::modal::BasisOptions bo;
      bo.threads = threads;
      const wvbi::modal::ModalBasis basis = wvbi::modal::make_modal_basis(model, sys, eig, bo);
      eig.phi = Eigen::MatrixXd();  // as the modal stage does before writing
      const double post_s = since(t);
      const double post_cpu_s = cpu_seconds() - post_cpu0;
      // The outputs `wvbi modal` writes: the modal-basis HDF5 and the frequency CSV.
      t = std::chrono::steady_clock::now();
      if (output) {
        wvbi::modal::write_modal_basis(basis, stem + ".h5", wvbi::h5::Provenance{"bench_modal", "", {}});
        wvbi::modal::write_modal_csv(basis, stem + ".csv");
      }
      const double output_s = since(t);
      const double total = since(t0);
      const double total_cpu = cpu_seconds() - total_cpu0;
      if (total < best_total) {
        best_total = total;
        best_cpu = total_cpu;
      }
      std::printf(
          "deck x%d: %ld nodes, %ld DOF, %d modes (f1 = %.6f Hz, f%d = %.6f Hz), %d windows, %d block runs "
          "(block <= %d), %d new shifts, %lld op applications, ortho err %.1e, residual %.1e\n",
          spec.chain, static_cast<long>(sys.num_nodes()), static_cast<long>(sys.K.rows()),
          static_cast<int>(eig.omega2.size()), basis.frequency_hz[0], modes,
          basis.frequency_hz[basis.frequency_hz.size() - 1], eig.slices, eig.block_runs, eig.max_block_size,
          eig.new_shifts, eig.operator_applications, eig.orthonormality_error, eig.max_relative_residual);
      std::printf(
          "  wall end to end %.3f s = parse %.3f + assembly %.3f + solve %.3f (factorisation %.3f, "
          "Lanczos %.3f incl. merge %.3f, Sturm %.3f) + modal basis %.3f (CPU %.3f) + output %.3f; threads %d; "
          "solve CPU %.3f s; CPU end to end %.3f s\n",
          total, parse_s, assembly_s, solve_s, eig.timings.factorisation_s, eig.timings.lanczos_s,
          eig.timings.merge_s, eig.timings.sturm_s, post_s, post_cpu_s, output_s, threads, solve_cpu_s, total_cpu);
    }
    std::printf("best wall end to end %.3f s (CPU %.3f s), peak RSS %.0f MB\n", best_total, best_cpu, peak_rss_mb());
    if (report_fd >= 0) {
      const std::string line = fmt::format("{:.6f} {:.6f}\n", best_total, best_cpu);
      if (write(report_fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) rc = 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_modal: %s\n", e.what());
    rc = 1;
  }
  std::filesystem::remove(path);
  std::filesystem::remove(stem + ".h5");
  std::filesystem::remove(stem + ".csv");
  return rc;
}
