// Buffeting response benchmark (docs/performance.md): the reference long bridge
// (examples/long-bridge, modelled after paper Sect. 5.1), its 74 lowest modes, wind at the 110
// WIND_POINTS, 600 s at 0.01 s (60,000 steps), deck forces on the upwind girder DECK_UP with the
// self-excited terms on. Wind generation is excluded from the timings. For each case (β and the
// envelope node set) it prints the wall and CPU time of the response (loads, integration,
// monitor + envelopes), the memory it added (peak RSS increase) and the output file size.
//   bench_buffeting [--modes 74] [--duration 600] [--threads 2] [--smoke]
#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "meshio/huge_pages.hpp"
#include "meshio/inp_reader.hpp"
#include "modal/eigensolver.hpp"
#include "modal/fe_system.hpp"
#include "modal/modal_basis.hpp"
#include "wvbi/buffeting/buffeting_run.hpp"
#include "wvbi/wind/wind_generator.hpp"
#include "wvbi/wind/wind_h5.hpp"

using namespace wvbi;

namespace {

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// kB value of a /proc/self/status line ("VmRSS", "VmHWM").
double status_mb(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;
  return 0;
}

void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

wind::WindFile wind_file(wind::WindField&& f, const wind::WindConfig& c) {
  wind::to_structural_axes(f);
  wind::WindFile w;
  w.config = c;
  const auto n = static_cast<Eigen::Index>(f.site.x.size());
  const Eigen::Index L = f.length();
  w.sin_beta = f.site.sin_beta;
  w.cos_beta = f.site.cos_beta;
  w.x = Eigen::Map<const Eigen::VectorXd>(f.site.x.data(), n);
  w.z = Eigen::Map<const Eigen::VectorXd>(f.site.z.data(), n);
  w.U = Eigen::Map<const Eigen::VectorXd>(f.site.U.data(), n);
  w.t = Eigen::VectorXd::LinSpaced(L, 0.0, f.dt_s * static_cast<double>(L - 1));
  h5::RowMatrix* dst[3] = {&w.u_tot, &w.v_tot, &w.w_tot};
  for (int comp = 0; comp < 3; ++comp) {
    dst[comp]->resize(n, L);
    for (Eigen::Index j = 0; j < n; ++j)
      dst[comp]->row(j) = Eigen::Map<const Eigen::RowVectorXd>(f.series(comp, static_cast<std::size_t>(j)), L);
    f.data[static_cast<std::size_t>(comp)].reset();
  }
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  use_huge_page_malloc(argv);  // as wvbi itself does (meshio/huge_pages.hpp)
  bool smoke = false;
  int modes = 74;
  double duration = 600;
  int threads = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string("0"); };
    if (a == "--smoke")
      smoke = true;
    else if (a == "--modes")
      modes = std::stoi(next());
    else if (a == "--duration")
      duration = std::stod(next());
    else if (a == "--threads")
      threads = std::stoi(next());
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  const std::string deck = std::string(WVBI_SOURCE_DIR) +
                           (smoke ? "/examples/deck/three_span_deck.inp" : "/examples/long-bridge/long_bridge.inp");
  if (smoke) modes = 20, duration = 20;
  const std::string deck_set = smoke ? "DECK" : "DECK_UP", wind_set = smoke ? "DECK" : "WIND_POINTS";

  const auto tm0 = std::chrono::steady_clock::now();
  const meshio::Model model = meshio::read_inp(deck);
  const modal::FeSystem sys = modal::assemble(model);
  modal::EigenOptions eo;
  eo.num_modes = modes;
  const modal::EigenResult eig = modal::solve_eigenproblem(sys.K, sys.M, eo);
  const modal::ModalBasis basis = modal::make_modal_basis(model, sys, eig);
  std::printf("bench_buffeting: %d threads, %s, %zu modes (%.3f-%.3f Hz), modal solve %.2f s (not timed below)\n",
              threads, deck.c_str(), basis.num_modes_stored(), basis.frequency_hz(0),
              basis.frequency_hz(basis.frequency_hz.size() - 1),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - tm0).count());
  std::map<std::int64_t, Eigen::Index> row;
  for (std::size_t i = 0; i < basis.node_ids.size(); ++i) row[basis.node_ids[i]] = static_cast<Eigen::Index>(i);

  aero::DeckCoefficients box;  // a box girder (values for the benchmark, not from the paper)
  box.B_m = 12, box.D_m = 4, box.CD = 1.1, box.CL = -0.25, box.CM = 0.04;
  box.dCD = 0.3, box.dCL = 4.5, box.dCM = 1.1;

  double worst_wall = 0, worst_cpu = 0, worst_ratio = 0;
  for (double beta : {45.0, 90.0, 135.0}) {
    wind::WindConfig c;
    c.beta_deg = beta;
    c.profile.model = wind::ProfileModel::log;
    c.profile.z0_m = 0.05;
    c.profile.reference_speed_mps = 22.35;  // the paper's Û_b (50 mph) at the lowest point
    c.profile.reference_lowest = true;
    c.turbulence.intensity = wind::IntensityModel::log_law;
    c.turbulence.length_model = wind::LengthScaleModel::given;
    c.spectrum.model = wind::SpectrumKind::kaimal;
    c.dt_s = 0.01;
    c.duration_s = duration;
    c.samples = std::llround(duration / c.dt_s);
    c.seed = 1;
    c.has_seed = true;
    for (auto id : basis.node_sets.at(wind_set)) {
      c.points.x.push_back(basis.coords(row.at(id), 0));
      c.points.z.push_back(std::max(1.0, basis.coords(row.at(id), 2)));
    }
    const wind::WindConfig cc = c;
    wind::WindFile w = wind_file(wind::generate_gp_field(c, wind::resolve_points(c.points), c.seed, 2), cc);

    for (const std::string& env : {wind_set, deck_set}) {
      buffeting::BuffetingConfig bc;
      bc.coefficients = box;
      bc.deck_set = deck_set;
      bc.envelope_set = env;
      if (!smoke) bc.monitor_sets = {"MIDSPAN"};
      bc.forces.ramp_s = 10;
      malloc_trim(0);  // freed pages of the previous case back to the OS, so reuse shows in RSS
      const double rss0 = status_mb("VmRSS");
      reset_peak_rss();
      const double cpu0 = cpu_seconds();
      const auto t0 = std::chrono::steady_clock::now();
      buffeting::BuffetingTimings tm;
      buffeting::BuffetingResult r = buffeting::run_buffeting(bc, basis, w, {box}, &tm, threads);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = cpu_seconds() - cpu0;
      const double added = status_mb("VmHWM") - rss0;
      const std::string path = (std::filesystem::temp_directory_path() /
                                ("wvbi_bench_buffeting_" + std::to_string(::getpid()) + ".h5")).string();
      const auto tw = std::chrono::steady_clock::now();
      buffeting::write_buffeting_file(r, path, {"bench", "bench", {}});
      const double write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tw).count();
      const double out_mb = static_cast<double>(std::filesystem::file_size(path)) / (1024.0 * 1024.0);
      std::filesystem::remove(path);
      std::printf("  beta %5.1f, %zu wind points, %zu deck nodes, %lld steps, envelope over %s (%zu nodes):\n",
                  beta, static_cast<std::size_t>(w.x.size()), r.deck_node_id.size(),
                  static_cast<long long>(r.t.size()), env.c_str(), r.envelope_node_id.size());
      std::printf("    response wall %.3f s (loads %.3f, integration %.3f, monitor+envelope %.3f)\n"
                  "    response CPU %.3f s (loads %.3f, integration %.3f, monitor+envelope %.3f); HDF5 write %.3f s wall\n",
                  wall, tm.loads_s, tm.integrate_s, tm.post_s, cpu, tm.loads_cpu_s, tm.integrate_cpu_s,
                  tm.post_cpu_s, write_s);
      std::printf("    memory added %.1f MiB, output %.1f MiB, ratio %.2f; monitor node %lld peak |p| %.4g m, |h| %.4g m\n",
                  added, out_mb, added / out_mb, static_cast<long long>(r.monitor.node_id.front()),
                  r.monitor.displacement.row(0).cwiseAbs().maxCoeff(),
                  r.monitor.displacement.row(1).cwiseAbs().maxCoeff());
      std::printf("    envelope extremes: %s, %lld of %lld rows in double, %lld candidate samples evaluated in double\n",
                  tm.extremes.screened ? "float32-screened" : "double", static_cast<long long>(tm.extremes.double_rows),
                  static_cast<long long>(tm.extremes.rows), static_cast<long long>(tm.extremes.candidates));
      worst_wall = std::max(worst_wall, wall);
      if (env == wind_set) worst_cpu = std::max(worst_cpu, cpu);
      worst_ratio = std::max(worst_ratio, added / out_mb);
    }
  }
  std::printf("  worst: response wall %.3f s, CPU %.3f s (envelope over %s), memory/output %.2f\n",
              worst_wall, worst_cpu, wind_set.c_str(), worst_ratio);
  return 0;
}
