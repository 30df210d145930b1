// Road-profile generation benchmark (docs/performance.md, issue 13 target: a 1,400 m two-line
// profile at 0.01 m, 6.3e-4 to 20 cycles/m, dn = 1e-4 cycles/m, in at most 0.1 s).
// Runs a family of inputs (line correlation x waviness x slope on/off) and prints, for each,
// the first call (FFTW planning, ρ(n), first touch of the buffers) and the median and worst of
// the repeats, wall and CPU time; then the worst median of the family. --one-shot runs each
// case in a fresh process of its own (as `wvbi road` runs once), so that every case's first
// call pays what a one-shot run pays; the process starts glibc's malloc with transparent huge
// pages, as `wvbi` does.
//   bench_road [--threads 2] [--repeats 7] [--length 1400] [--smoke] [--one-shot] [--case K]
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "meshio/huge_pages.hpp"
#include "wvbi/road/road_generator.hpp"

using namespace wvbi::road;

namespace {
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  wvbi::use_huge_page_malloc(argv);  // as the wvbi executable (may re-execute this program)
  int threads = 2, repeats = 7, only_case = -1;
  bool one_shot = false;
  double length = 1400, dn = 1e-4;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string("0"); };
    if (a == "--smoke") {
      length = 140;
      dn = 1e-3;
      repeats = 2;
    } else if (a == "--threads")
      threads = std::stoi(next());
    else if (a == "--repeats")
      repeats = std::stoi(next());
    else if (a == "--length")
      length = std::stod(next());
    else if (a == "--case")
      only_case = std::stoi(next());
    else if (a == "--one-shot")
      one_shot = true;
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  struct Case {
    LineCorrelation corr;
    double w;
    bool slope;
  };
  const std::vector<Case> cases = {
      {LineCorrelation::isotropic, 2.0, false},   {LineCorrelation::paper_eq15b, 2.0, false},
      {LineCorrelation::independent, 2.0, false}, {LineCorrelation::isotropic, 2.5, false},
      {LineCorrelation::isotropic, 2.0, true},    {LineCorrelation::paper_eq15b, 2.5, true},
  };
  if (only_case < 0)
    std::printf("road profile: 2 lines over %.0f m at dx = 0.01 m, band [6.3e-4, 20] cycles/m, "
                "dn = %g, threads %d, %d repeats%s\n",
                length, dn, threads, repeats, one_shot ? ", each case in its own process" : "");
  if (one_shot) {
    // Each case in a fresh process: its first call is a one-shot run's.
    std::printf("%-12s %4s %5s | %9s %9s | %9s %9s %9s | %7s %7s %7s\n", "correlation", "w",
                "slope", "first_s", "first_cpu", "median_s", "worst_s", "med_cpu", "coef_s",
                "fft_s", "out_s");
    std::fflush(stdout);
    int failed = 0;
    double worst_first = 0, worst_first_cpu = 0;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const std::string cmd =
          std::filesystem::read_symlink("/proc/self/exe").string() + " --case " + std::to_string(k) + " --threads " + std::to_string(threads) +
          " --repeats " + std::to_string(repeats) + " --length " + std::to_string(length) +
          (dn == 1e-4 ? "" : " --smoke");
      FILE* child = popen(cmd.c_str(), "r");
      if (!child) return 1;
      char line[512];
      while (std::fgets(line, sizeof line, child)) {
        std::fputs(line, stdout);
        double first = 0, first_cpu = 0;
        if (std::sscanf(line, "%*s %*f %*s | %lf %lf", &first, &first_cpu) == 2) {
          worst_first = std::max(worst_first, first);
          worst_first_cpu = std::max(worst_first_cpu, first_cpu);
        }
      }
      failed += pclose(child) != 0;
    }
    std::printf("worst first call of a fresh process: %.4f s wall, %.4f s CPU (target 0.1 s for "
                "the profile)\n",
                worst_first, worst_first_cpu);
    return failed ? 1 : 0;
  }
  repeats = std::max(repeats, 1);
  if (only_case < 0)
    std::printf("%-12s %4s %5s | %9s %9s | %9s %9s %9s | %7s %7s %7s\n", "correlation", "w",
                "slope", "first_s", "first_cpu", "median_s", "worst_s", "med_cpu", "coef_s",
                "fft_s", "out_s");
  double worst_median = 0, worst_median_noslope = 0;
  double checksum = 0;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    if (only_case >= 0 && ci != static_cast<std::size_t>(only_case)) continue;
    const Case& k = cases[ci];
    RoadConfig c;
    c.iso_class = "A";
    c.gd_n0_m3 = 16e-6;
    c.waviness = k.w;
    c.dn_cpm = dn;
    c.deck_x_start_m = 0;
    c.deck_x_end_m = length - 100;
    c.approach_before_m = c.approach_after_m = 50;
    c.half_spacing_m = 1.1;
    c.correlation = k.corr;
    c.slope = k.slope;
    std::vector<double> wall, cpu;
    RoadReport rep;
    for (int r = 0; r <= repeats; ++r) {
      c.record = r;  // a new record each time: nothing is reused but the FFTW plan
      const double c0 = cpu_seconds();
      const auto t0 = std::chrono::steady_clock::now();
      const RoadProfile p = generate_road(c, 42, threads, &rep);
      const auto t1 = std::chrono::steady_clock::now();
      cpu.push_back(cpu_seconds() - c0);
      wall.push_back(std::chrono::duration<double>(t1 - t0).count());
      checksum += p.r[1][static_cast<std::size_t>(p.samples() / 2)];
    }
    const double first = wall[0], first_cpu = cpu[0];
    wall.erase(wall.begin());
    cpu.erase(cpu.begin());
    std::vector<double> ws = wall, cs = cpu;
    std::sort(ws.begin(), ws.end());
    std::sort(cs.begin(), cs.end());
    const double med = ws[ws.size() / 2], worst = ws.back(), medc = cs[cs.size() / 2];
    worst_median = std::max(worst_median, med);
    if (!k.slope) worst_median_noslope = std::max(worst_median_noslope, med);
    std::printf("%-12s %4.1f %5s | %9.4f %9.4f | %9.4f %9.4f %9.4f | %7.4f %7.4f %7.4f\n",
                correlation_name(k.corr), k.w, k.slope ? "yes" : "no", first, first_cpu, med,
                worst, medc, rep.seconds_coefficients, rep.seconds_fft, rep.seconds_output);
  }
  if (only_case >= 0) return 0;
  std::printf("worst median over the family: %.4f s without slope, %.4f s with slope "
              "(target 0.1 s for the profile); checksum %.6g\n",
              worst_median_noslope, worst_median, checksum);
  return 0;
}
