// The Python examples of docs/formats.md (examples/python/) read real wvbi outputs with h5py
// alone, and what they print agrees with what wvbi's own readers see.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include <fstream>
#include <map>
#include <unistd.h>

#include "modal/modal_basis.hpp"
#include "run_command.hpp"
#include "wvbi/aero/aero_file.hpp"
#include "wvbi/buffeting/buffeting_h5.hpp"
#include "wvbi/road/road_h5.hpp"
#include "wvbi/vbi/vbi_h5.hpp"
#include "wvbi/vehicle/vehicle_h5.hpp"
#include "wvbi/wind/wind_h5.hpp"

namespace {
namespace fs = std::filesystem;
const fs::path src = WVBI_SOURCE_DIR;
const fs::path tmp = fs::temp_directory_path();

bool python_ready() {
  return wvbi::test::shell("/usr/bin/python3 -c 'import h5py, matplotlib, numpy'").status == 0;
}
#define SKIP_WITHOUT_PYTHON()                                                                  \
  if (!python_ready()) {                                                                       \
    BOOST_TEST_MESSAGE("skipped: /usr/bin/python3 with h5py, numpy and matplotlib is absent "  \
                       "(scripts/install-deps.sh installs python3-h5py python3-matplotlib)");  \
    return;                                                                                    \
  }
// One output of every stage from tests/data/interop/short_crossing.yaml (seconds), by step name.
struct StageOutputs {
  fs::path dir;
  std::map<std::string, std::string> file;
  StageOutputs() {
    dir = tmp / ("wvbi_py_outputs_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ifstream in(src / "tests/data/interop/short_crossing.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at; (at = text.find("../../../examples")) != std::string::npos;)
      text.replace(at, 17, (src / "examples").string());
    std::ofstream(dir / "p.yaml") << text;
    const auto run = wvbi::test::run_wvbi("run " + (dir / "p.yaml").string() + " -q");
    BOOST_REQUIRE_MESSAGE(run.status == 0, run.out);
    std::istringstream lines(wvbi::test::run_wvbi("status " + (dir / "p.yaml").string() + " --paths").out);
    for (std::string name, path; lines >> name >> path; lines.ignore(1 << 20, '\n'))
      if (path.size() > 3 && path.substr(path.size() - 3) == ".h5") file[name] = path;
  }
  ~StageOutputs() { fs::remove_all(dir); }
  const std::string& at(const std::string& step) const {
    BOOST_REQUIRE_MESSAGE(file.count(step), "the pipeline has no output for " << step);
    return file.at(step);
  }
};
const StageOutputs& stage_outputs() {
  static const StageOutputs o;
  return o;
}

// Runs examples/python/NAME.py on FILE, requires a figure, returns what it printed.
std::string run_example(const std::string& name, const std::string& file) {
  const fs::path png = tmp / ("wvbi_py_" + name + "_" + std::to_string(::getpid()) + ".png");
  const auto r = wvbi::test::shell("/usr/bin/python3 " + (src / "examples/python" / (name + ".py")).string() +
                                   " " + file + " -o " + png.string());
  BOOST_TEST_MESSAGE(name << ".py:\n" << r.out);
  BOOST_REQUIRE(r.status == 0);
  BOOST_TEST(fs::file_size(png) > 10000u);
  fs::remove(png);
  return r.out;
}
// The value printed after `key ` on a line of `out`, NaN if absent.
double printed(const std::string& out, const std::string& key) {
  const auto at = out.find(key + " ");
  return at == std::string::npos ? std::nan("") : std::stod(out.substr(at + key.size() + 1));
}
// Field `col` (0-based) of the first CSV line of `out` starting with `first`.
double csv_field(const std::string& out, const std::string& first, int col) {
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(first + ",", 0) != 0) continue;
    std::istringstream cells(line);
    std::string cell;
    for (int c = 0; std::getline(cells, cell, ','); ++c)
      if (c == col) return std::stod(cell);
  }
  return std::nan("");
}
bool close(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)); }

}  // namespace

BOOST_AUTO_TEST_SUITE(python_examples)

// Each example prints numbers that wvbi's own reader of the same file must agree with (to the
// printed digits).
BOOST_AUTO_TEST_CASE(read_aero_agrees_with_read_aero_file) {
  SKIP_WITHOUT_PYTHON();
  const std::string f = stage_outputs().at("aero");
  const std::string out = run_example("read_aero", f);
  const auto m = wvbi::aero::read_aero_file(f);
  BOOST_REQUIRE(!m.sections.empty());
  const auto& s = m.sections.front();
  BOOST_TEST(csv_field(out, s.name, 1) == s.B_m);
  BOOST_TEST(csv_field(out, s.name, 2) == s.D_m);
  BOOST_TEST(csv_field(out, s.name, 3) == static_cast<double>(s.table.alpha_deg.size()));
}

BOOST_AUTO_TEST_CASE(read_vehicle_agrees_with_read_vehicle_file) {
  SKIP_WITHOUT_PYTHON();
  const std::string f = stage_outputs().at("truck");
  const std::string out = run_example("read_vehicle", f);
  const auto v = wvbi::vehicle::read_vehicle_file(f);
  BOOST_TEST(close(printed(out, "total_mass_kg"), v.model.total_mass_kg, 1e-9));
  BOOST_TEST(close(printed(out, "f1_hz"), v.modes.frequency_hz[0], 1e-6));
}

BOOST_AUTO_TEST_CASE(read_road_agrees_with_read_road_file) {
  SKIP_WITHOUT_PYTHON();
  const std::string f = stage_outputs().at("road");
  const std::string out = run_example("read_road", f);
  const auto r = wvbi::road::read_road_file(f);
  for (int line = 0; line < 2; ++line) {
    const auto& e = r.profile.r[static_cast<std::size_t>(line)];
    double ss = 0;
    for (double z : e) ss += z * z;
    const double rms = std::sqrt(ss / static_cast<double>(e.size()));
    const auto at = out.find("line " + std::to_string(line) + " ");
    BOOST_REQUIRE(at != std::string::npos);
    BOOST_TEST(close(printed(out.substr(at), "rms_m"), rms, 1e-8));
  }
}

BOOST_AUTO_TEST_CASE(read_buffeting_agrees_with_read_buffeting_file) {
  SKIP_WITHOUT_PYTHON();
  const std::string f = stage_outputs().at("response");
  const std::string out = run_example("read_buffeting", f);
  const auto r = wvbi::buffeting::read_buffeting_file(f);
  BOOST_REQUIRE(!r.monitor.node_id.empty());
  // Row 1 of the first monitor node is h; its standard deviation over t >= statistics_from_s.
  const Eigen::Index first = [&] {
    Eigen::Index k = 0;
    while (k < r.t.size() && r.t[k] < r.statistics_from_s) ++k;
    return k;
  }();
  const Eigen::VectorXd h = r.monitor.displacement.row(1).segment(first, r.t.size() - first);
  const double std_h = std::sqrt((h.array() - h.mean()).square().mean());
  BOOST_TEST(close(csv_field(out, std::to_string(r.monitor.node_id[0]), 3), std_h, 1e-8));
}

BOOST_AUTO_TEST_CASE(read_vbi_agrees_with_read_vbi_file) {
  SKIP_WITHOUT_PYTHON();
  const std::string f = stage_outputs().at("crossing");
  const std::string out = run_example("read_vbi", f);
  const auto v = wvbi::vbi::read_vbi_file(f);
  BOOST_REQUIRE(!v.risk.empty());
  BOOST_TEST(close(csv_field(out, "0", 2), v.risk[0].peak_o.value, 1e-8));
  BOOST_TEST(close(csv_field(out, "0", 3), v.risk[0].peak_s.value, 1e-8));
  BOOST_TEST(close(csv_field(out, "0", 4), v.risk[0].peak_y.value, 1e-8));
}

BOOST_AUTO_TEST_CASE(read_modes_prints_what_wvbi_wrote) {
  SKIP_WITHOUT_PYTHON();
  const fs::path h5 = tmp / "wvbi_py_modes.h5", png = tmp / "wvbi_py_modes.png";
  const auto m = wvbi::test::run_wvbi("modal " + (src / "examples/deck/three_span_deck.inp").string() +
                                      " --fmax 5 -q -o " + h5.string());
  BOOST_REQUIRE_MESSAGE(m.status == 0, m.out);
  const auto r = wvbi::test::shell("/usr/bin/python3 " + (src / "examples/python/read_modes.py").string() +
                                   " " + h5.string() + " --set DECK -o " + png.string());
  BOOST_TEST_MESSAGE(r.out);
  BOOST_REQUIRE(r.status == 0);
  const auto basis = wvbi::modal::read_modal_basis(h5.string());
  std::ostringstream f1;
  f1 << "f1 = " << std::fixed;
  f1.precision(6);
  f1 << basis.frequency_hz[0] << " Hz";
  BOOST_TEST(r.out.find(f1.str()) != std::string::npos, "expected '" << f1.str() << "'");
  BOOST_TEST(r.out.find(std::to_string(basis.num_modes_stored()) + " modes, " +
                        std::to_string(basis.num_nodes()) + " nodes") != std::string::npos);
  BOOST_TEST(fs::file_size(png) > 10000u);
  fs::remove(h5);
  fs::remove(png);
}

BOOST_AUTO_TEST_CASE(read_wind_recovers_zero_mean_turbulence) {
  SKIP_WITHOUT_PYTHON();
  const fs::path h5 = tmp / "wvbi_py_wind.h5", png = tmp / "wvbi_py_wind.png";
  const auto w = wvbi::test::run_wvbi("wind " + (src / "examples/wind/four_nodes.yaml").string() +
                                      " -q -o " + h5.string());
  BOOST_REQUIRE_MESSAGE(w.status == 0, w.out);
  const auto r = wvbi::test::shell("/usr/bin/python3 " + (src / "examples/python/read_wind.py").string() +
                                   " " + h5.string() + " -o " + png.string());
  BOOST_TEST_MESSAGE(r.out);
  BOOST_REQUIRE(r.status == 0);
  // Four points; the mean of u = u_tot − Û sin β (Eq. 13a) vanishes (the FFT synthesis has no
  // zero-frequency line), and σ_u is about I_u Û (≈ 0.15 × 20 m/s).
  std::istringstream lines(r.out);
  std::string line;
  int rows = 0;
  while (std::getline(lines, line)) {
    double x, U, u_mean, u_std, w_std;
    int j;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lf,%lf", &j, &x, &U, &u_mean, &u_std, &w_std) != 6) continue;
    ++rows;
    BOOST_TEST(std::abs(u_mean) < 1e-4);
    BOOST_TEST(u_std > 0.08 * U);
    BOOST_TEST(u_std < 0.25 * U);
  }
  BOOST_TEST(rows == 4);
  BOOST_TEST(fs::file_size(png) > 10000u);
  fs::remove(h5);
  fs::remove(png);
}

// The Octave snippet of docs/formats.md, taken from the doc itself, on the test pipeline's wind
// field and buffeting response: it sees the same shapes and numbers as wvbi's readers.
BOOST_AUTO_TEST_CASE(octave_snippet_of_formats_md_reads_wind_and_response) {
  if (wvbi::test::shell("command -v octave-cli").status != 0) {
    BOOST_TEST_MESSAGE("skipped: octave-cli not on PATH (Debian package octave, installed by "
                       "scripts/install-deps.sh)");
    return;
  }
  std::ifstream in(src / "docs/formats.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto open = doc.find("```octave\n");
  BOOST_REQUIRE(open != std::string::npos);
  const auto close_at = doc.find("```", open + 10);
  const std::string snippet = doc.substr(open + 10, close_at - open - 10);
  const StageOutputs& o = stage_outputs();
  const fs::path d = o.dir / "octave";
  fs::create_directories(d);
  fs::create_symlink(o.at("wind"), d / "wind.h5");
  fs::create_symlink(o.at("response"), d / "response.h5");
  std::ofstream(d / "snippet.m") << snippet;
  const auto r = wvbi::test::shell("cd " + d.string() + " && octave-cli --no-gui --quiet snippet.m");
  BOOST_TEST_MESSAGE("octave-cli snippet.m:\n" << r.out);
  BOOST_REQUIRE(r.status == 0);
  const auto w = wvbi::wind::read_wind_file(o.at("wind"));
  BOOST_TEST(r.out.find("u_tot " + std::to_string(w.t.size()) + " x " + std::to_string(w.x.size())) !=
             std::string::npos);
  const auto b = wvbi::buffeting::read_buffeting_file(o.at("response"));
  const Eigen::VectorXd h = b.monitor.displacement.row(1);
  const double std_h = std::sqrt((h.array() - h.mean()).square().mean());
  BOOST_TEST(close(printed(r.out, "std_h_m"), std_h, 1e-8));
}

BOOST_AUTO_TEST_SUITE_END()
