// `wvbi export` as a user runs it, on real outputs of every stage (tests/data/interop/
// short_crossing.yaml): the VTU/PVD files read back with VTK's own XML reader (Debian
// python3-vtk9, tests/workflows/vtk_readback.py) equal the HDF5 numbers, and the response
// histories equal wvbi's own monitor histories; the .bts and CSV files read back within the
// format's quantisation (exactly, for CSV); bad requests are clear errors.
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "meshio/mode_set.hpp"
#include "modal/modal_basis.hpp"
#include "run_command.hpp"
#include "wvbi/buffeting/buffeting_h5.hpp"
#include "wvbi/wind/turbsim_bts.hpp"
#include "wvbi/wind/wind_h5.hpp"

namespace {
namespace fs = std::filesystem;
using namespace wvbi;
const fs::path src = WVBI_SOURCE_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The pipeline run once for the whole file; its outputs by step name.
struct Outputs {
  fs::path dir;
  std::map<std::string, fs::path> file;
  Outputs() {
    dir = fs::temp_directory_path() / ("wvbi_export_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::string text = slurp(src / "tests/data/interop/short_crossing.yaml");
    for (std::size_t at; (at = text.find("../../../examples")) != std::string::npos;)
      text.replace(at, 17, (src / "examples").string());
    std::ofstream(dir / "short_crossing.yaml") << text;
    const auto run = test::run_wvbi("run " + (dir / "short_crossing.yaml").string() + " -q");
    BOOST_REQUIRE_MESSAGE(run.status == 0, run.out);
    const auto st = test::run_wvbi("status " + (dir / "short_crossing.yaml").string() + " --paths");
    std::istringstream lines(st.out);
    for (std::string name, path; lines >> name >> path;) {
      if (path.size() > 3 && path.substr(path.size() - 3) == ".h5") file[name] = path;
      lines.ignore(1 << 20, '\n');
    }
    for (const char* step : {"bridge", "wind", "response", "crossing"})
      BOOST_REQUIRE_MESSAGE(file.count(step), "no output for step " << step << ":\n" << st.out);
  }
  ~Outputs() { fs::remove_all(dir); }
};
const Outputs& outputs() {
  static const Outputs o;
  return o;
}

bool vtk_ready() {
  return test::shell("/usr/bin/python3 -c 'import vtk, h5py, numpy'").status == 0;
}
struct needs_vtk {
  boost::test_tools::assertion_result operator()(boost::unit_test::test_unit_id) const {
    boost::test_tools::assertion_result ok(vtk_ready());
    if (!ok) {
      ok.message() << "skipped: /usr/bin/python3 cannot import vtk and h5py (Debian packages "
                      "python3-vtk9 python3-h5py, installed by scripts/install-deps.sh)";
      BOOST_TEST_MESSAGE(ok.message().str());
    }
    return ok;
  }
};

// Runs the VTK read-back and returns its printed `key value` lines.
std::map<std::string, double> readback(const std::string& args) {
  const auto r = test::shell("/usr/bin/python3 " + (src / "tests/workflows/vtk_readback.py").string() + " " + args);
  BOOST_TEST_MESSAGE("vtk_readback.py " << args << ":\n" << r.out);
  BOOST_TEST(r.status == 0, "read-back failed:\n" << r.out);
  std::map<std::string, double> v;
  std::istringstream in(r.out);
  for (std::string k; in >> k;) {
    double x;
    if (in >> x) v[k] = x;
    else in.clear();
  }
  return v;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(export_cli)

BOOST_AUTO_TEST_CASE(modes_vtu_read_back_by_vtk, *boost::unit_test::precondition(needs_vtk())) {
  const Outputs& o = outputs();
  const std::string modes = o.file.at("bridge").string();
  const auto n = modal::read_modal_basis(modes).num_modes_stored();
  for (const char* enc : {"", " --binary"}) {
    const fs::path dir = o.dir / (std::string("modes") + (*enc ? "_bin" : "_ascii"));
    const auto e = test::run_wvbi("export " + modes + " --vtu " + dir.string() + " --pvd" + enc);
    BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
    const auto v = readback("modes " + modes + " " + dir.string());
    BOOST_TEST(v.at("files") == static_cast<double>(n + 1));  // modes.vtu + one per mode
    BOOST_TEST(v.at("max_abs_error") == 0.0);                 // 17 digits or raw doubles: exact
  }
}

BOOST_AUTO_TEST_CASE(buffeting_history_read_back_by_vtk, *boost::unit_test::precondition(needs_vtk())) {
  const Outputs& o = outputs();
  const fs::path dir = o.dir / "response";
  const auto e = test::run_wvbi("export " + o.file.at("response").string() + " --vtu " + dir.string() +
                                " --modes " + o.file.at("bridge").string() + " --set DECK --every 40 --binary");
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  const auto v = readback("buffeting " + o.file.at("response").string() + " " +
                          o.file.at("bridge").string() + " " + dir.string());
  BOOST_TEST(v.at("files") == 10.0);  // 400 steps of 0.05 s, every 40th
  BOOST_TEST(v.at("max_rel_error") <= 1e-12);
  BOOST_TEST(v.at("monitor_rel_error") <= 1e-12);
}

// --monitored: the series at the run's monitored nodes only (buffeting: monitor: {nodes: [21]}).
BOOST_AUTO_TEST_CASE(monitored_nodes_history_read_back_by_vtk, *boost::unit_test::precondition(needs_vtk())) {
  const Outputs& o = outputs();
  const fs::path dir = o.dir / "response_monitored";
  auto e = test::run_wvbi("export " + o.file.at("response").string() + " --vtu " + dir.string() +
                          " --modes " + o.file.at("bridge").string() + " --monitored --every 100");
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  const auto v = readback("buffeting " + o.file.at("response").string() + " " +
                          o.file.at("bridge").string() + " " + dir.string());
  BOOST_TEST(v.at("points") == 1.0);
  BOOST_TEST(v.at("max_rel_error") <= 1e-12);
  BOOST_TEST(v.at("monitor_rel_error") <= 1e-12);
  e = test::run_wvbi("export " + o.file.at("response").string() + " --vtu " + dir.string() +
                     " --modes " + o.file.at("bridge").string() + " --monitored --set DECK");
  BOOST_TEST(e.status != 0);
  BOOST_TEST(e.out.find("not both") != std::string::npos, e.out);
}

BOOST_AUTO_TEST_CASE(vbi_history_read_back_by_vtk, *boost::unit_test::precondition(needs_vtk())) {
  const Outputs& o = outputs();
  const fs::path dir = o.dir / "crossing";
  const auto e = test::run_wvbi("export " + o.file.at("crossing").string() + " --vtu " + dir.string() +
                                " --modes " + o.file.at("bridge").string() + " --every 50");
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  const auto v = readback("vbi " + o.file.at("crossing").string() + " " + o.file.at("bridge").string() +
                          " " + dir.string());
  BOOST_TEST(v.at("files") > 2.0);
  BOOST_TEST(v.at("max_rel_error") <= 1e-12);
  BOOST_TEST(v.at("monitor_rel_error") <= 1e-12);
}

BOOST_AUTO_TEST_CASE(mode_csv_round_trip_is_exact) {
  const Outputs& o = outputs();
  const fs::path csv = o.dir / "modes.csv";
  const auto e = test::run_wvbi("export " + o.file.at("bridge").string() + " --csv " + csv.string());
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  const modal::ModalBasis b = modal::read_modal_basis(o.file.at("bridge").string());
  const meshio::ModeSet s = meshio::read_csv_modes(csv.string());
  BOOST_REQUIRE(s.num_modes() == b.num_modes_stored());
  BOOST_TEST(s.node_ids == b.node_ids);
  double err = (s.frequency_hz - b.frequency_hz).cwiseAbs().maxCoeff();
  for (std::size_t i = 0; i < s.num_modes(); ++i)
    for (Eigen::Index r = 0; r < s.shapes[i].rows(); ++r)
      for (Eigen::Index d = 0; d < 6; ++d)
        err = std::max(err, std::abs(s.shapes[i](r, d) - b.shapes(static_cast<Eigen::Index>(i), 6 * r + d)));
  BOOST_TEST_MESSAGE("modes CSV round trip: " << s.num_modes() << " modes x " << s.num_nodes()
                                              << " nodes, max |csv - h5| = " << err);
  BOOST_TEST(err == 0.0);
}

BOOST_AUTO_TEST_CASE(wind_bts_round_trip_within_quantisation) {
  const Outputs& o = outputs();
  const fs::path bts = o.dir / "wind.bts";
  const auto e = test::run_wvbi("export " + o.file.at("wind").string() + " --bts " + bts.string());
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  BOOST_TEST_MESSAGE(e.out);
  const wind::WindFile w = wind::read_wind_file(o.file.at("wind").string());
  const wind::BtsFile b = wind::read_bts(bts.string());
  wind::BtsPlacement at;
  at.x_center_m = 0.5 * (w.x.minCoeff() + w.x.maxCoeff());
  const wind::WindFile r = wind::bts_to_wind(b, at, bts.string());
  BOOST_REQUIRE(r.x.size() == w.x.size());
  BOOST_TEST((r.x - w.x).cwiseAbs().maxCoeff() < 1e-4);  // float32 spacing in the header
  const h5::RowMatrix* a[3] = {&w.u_tot, &w.v_tot, &w.w_tot};
  const h5::RowMatrix* c[3] = {&r.u_tot, &r.v_tot, &r.w_tot};
  for (int k = 0; k < 3; ++k) {
    const double err = (*a[k] - *c[k]).cwiseAbs().maxCoeff(), bound = b.quantisation_bound(k);
    BOOST_TEST_MESSAGE("wind.h5 -> .bts -> wind: " << "uvw"[k] << "_tot max error " << err
                                                   << " m/s, int16 bound " << bound << " m/s");
    BOOST_TEST(err <= bound);
  }
  BOOST_TEST_MESSAGE("beta: " << w.config.beta_deg << " deg written, " << r.config.beta_deg
                              << " deg from the record's mean flow");
  BOOST_TEST(std::abs(r.config.beta_deg - w.config.beta_deg) < 2.0);
}

// The exported .bts drives `wvbi buffeting` in place of the wind.h5 it came from: the same
// response up to the int16 quantisation and the mean speed (the .bts reader takes U as the
// record's mean, wind.h5 stores the target profile).
BOOST_AUTO_TEST_CASE(bts_drives_buffeting_like_its_wind_h5) {
  const Outputs& o = outputs();
  const fs::path bts = o.dir / "drive.bts";
  auto e = test::run_wvbi("export " + o.file.at("wind").string() + " --bts " + bts.string());
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  const wind::WindFile w = wind::read_wind_file(o.file.at("wind").string());
  const std::string common =
      "modes: {from: " + o.file.at("bridge").string() + "}\n"
      "coefficients: {B_m: 12, D_m: 2.2, CD: 1.1, CL: -0.25, CM: 0.04, dCD_per_rad: 0.3, dCL_per_rad: 4.5, dCM_per_rad: 1.1}\n"
      "deck_set: DECK\ndamping_ratio: 0.01\nramp_s: 5\nmonitor: {nodes: [21]}\n";
  std::ofstream(o.dir / "b_h5.yaml") << common << "wind: {from: " << o.file.at("wind").string() << "}\n";
  std::ofstream(o.dir / "b_bts.yaml") << common << "wind: {from: " << bts.string() << "}\n"
                                      << "bts: {x_center_m: " << 0.5 * (w.x.minCoeff() + w.x.maxCoeff())
                                      << ", beta_deg: " << w.config.beta_deg << "}\n";
  e = test::run_wvbi("buffeting " + (o.dir / "b_h5.yaml").string() + " -q -o " + (o.dir / "b_h5.h5").string());
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  e = test::run_wvbi("buffeting " + (o.dir / "b_bts.yaml").string() + " -q -o " + (o.dir / "b_bts.h5").string());
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  const auto a = buffeting::read_buffeting_file((o.dir / "b_h5.h5").string());
  const auto b = buffeting::read_buffeting_file((o.dir / "b_bts.h5").string());
  BOOST_REQUIRE(a.monitor.displacement.cols() == b.monitor.displacement.cols());
  for (int d = 0; d < 3; ++d) {
    const Eigen::VectorXd x = a.monitor.displacement.row(d), y = b.monitor.displacement.row(d);
    const double sx = std::sqrt((x.array() - x.mean()).square().mean());
    const double sy = std::sqrt((y.array() - y.mean()).square().mean());
    const double diff = (x - y).cwiseAbs().maxCoeff() / x.cwiseAbs().maxCoeff();
    BOOST_TEST_MESSAGE("monitor " << (d == 0 ? "p" : d == 1 ? "h" : "alpha") << ": std " << sx << " (wind.h5) vs " << sy
                                  << " (.bts), max |difference| / max |x| = " << diff);
    BOOST_TEST(std::abs(sy / sx - 1) < 0.02);
    BOOST_TEST(diff < 0.1);
  }
  // Without its placement a .bts is refused, saying what to add.
  std::ofstream(o.dir / "b_bad.yaml") << common << "wind: {from: " << bts.string() << "}\n";
  e = test::run_wvbi("buffeting " + (o.dir / "b_bad.yaml").string() + " -q -o " + (o.dir / "b_bad.h5").string());
  BOOST_TEST(e.status == 1);
  BOOST_TEST(e.out.find("bts: {x_center_m") != std::string::npos, e.out);
}

// A file written by TurbSim itself (tests/data/turbsim/deck_line.bts: 11 x 3 grid, 100 m wide,
// 60 s) drives buffeting and vbi on the 100-m test deck: its hub-height row is the deck line.
BOOST_AUTO_TEST_CASE(turbsim_file_drives_buffeting_and_vbi) {
  const Outputs& o = outputs();
  const fs::path bts = src / "tests/data/turbsim/deck_line.bts";
  const std::string modes = o.file.at("bridge").string();
  std::ofstream(o.dir / "ts_buffeting.yaml")
      << "modes: {from: " << modes << "}\nwind: {from: " << bts.string() << "}\n"
      << "bts: {x_center_m: 50}\n"
      << "coefficients: {B_m: 12, D_m: 2.2, CD: 1.1, CL: -0.25, CM: 0.04, dCD_per_rad: 0.3, dCL_per_rad: 4.5, dCM_per_rad: 1.1}\n"
      << "deck_set: DECK\ndamping_ratio: 0.01\nramp_s: 5\nmonitor: {nodes: [21]}\n";
  auto e = test::run_wvbi("buffeting " + (o.dir / "ts_buffeting.yaml").string() + " -o " +
                          (o.dir / "ts_buffeting.h5").string());
  BOOST_TEST_MESSAGE(e.out);
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  BOOST_TEST(e.out.find("deck wind line: 11 points at z = 20 m") != std::string::npos, e.out);
  const auto r = buffeting::read_buffeting_file((o.dir / "ts_buffeting.h5").string());
  BOOST_TEST(std::abs(r.beta_deg - 90.0) < 1.0);
  BOOST_TEST(r.t.size() == 600);  // the TurbSim record: 60 s of 0.1 s
  for (int d = 0; d < 2; ++d) {
    const Eigen::VectorXd x = r.monitor.displacement.row(d);
    const double sd = std::sqrt((x.array() - x.mean()).square().mean());
    BOOST_TEST_MESSAGE("TurbSim wind, monitor node 21: std of " << (d == 0 ? "p" : "h") << " = " << sd << " m");
    BOOST_TEST(x.allFinite());
    BOOST_TEST(sd > 0.0);
  }
  std::ofstream(o.dir / "ts_vbi.yaml")
      << "modes: {from: " << modes << "}\nwind: {from: " << bts.string() << "}\n"
      << "bts: {x_center_m: 50, z_m: 20}\n"
      << "coefficients: {B_m: 12, D_m: 2.2, CD: 1.2, CL: -0.2, CM: 0.05, dCD_per_rad: 0, dCL_per_rad: 4.0, dCM_per_rad: 1.0}\n"
      << "deck_set: DECK\ndamping_ratio: 0.01\ndt_s: 0.01\napproach_length_m: 20\n"
      << "lanes:\n  - {name: upwind, deck_set: DECK, eccentricity_m: 0.73}\n"
      << "vehicles:\n  - {vehicle: {from: " << o.file.at("truck").string() << "}, lane: upwind, speed_kmh: 64.4}\n";
  e = test::run_wvbi("vbi " + (o.dir / "ts_vbi.yaml").string() + " -q -o " + (o.dir / "ts_vbi.h5").string());
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  // A bts: block with a wind.h5 is an error at the block.
  std::ofstream(o.dir / "ts_bad.yaml")
      << "modes: {from: " << modes << "}\nwind: {from: " << o.file.at("wind").string() << "}\n"
      << "bts: {x_center_m: 50}\n"
      << "coefficients: {B_m: 12, D_m: 2.2, CD: 1.1, CL: -0.25, CM: 0.04, dCD_per_rad: 0.3, dCL_per_rad: 4.5, dCM_per_rad: 1.1}\n"
      << "deck_set: DECK\n";
  e = test::run_wvbi("buffeting " + (o.dir / "ts_bad.yaml").string() + " -q -o " + (o.dir / "ts_bad.h5").string());
  BOOST_TEST(e.status != 0);
  BOOST_TEST(e.out.find("ts_bad.yaml:3:") != std::string::npos, e.out);
  BOOST_TEST(e.out.find("is not a .bts file") != std::string::npos, e.out);
}

BOOST_AUTO_TEST_CASE(bad_requests_are_clear_errors) {
  const Outputs& o = outputs();
  const std::string resp = o.file.at("response").string(), modes = o.file.at("bridge").string();
  auto e = test::run_wvbi("export " + resp + " --vtu " + (o.dir / "x").string());
  BOOST_TEST(e.status == 1);
  BOOST_TEST(e.out.find("needs --modes") != std::string::npos, e.out);
  e = test::run_wvbi("export " + modes + " --bts " + (o.dir / "x.bts").string());
  BOOST_TEST(e.status == 1);
  BOOST_TEST(e.out.find("does not apply to a modal basis") != std::string::npos, e.out);
  e = test::run_wvbi("export " + modes + " --vtu " + (o.dir / "x").string() + " --set DEKC");
  BOOST_TEST(e.status == 1);
  BOOST_TEST(e.out.find("node set 'DEKC'") != std::string::npos, e.out);
  // The four wind points of the example are not evenly spaced: no .bts, and why.
  const fs::path w4 = o.dir / "four.h5";
  e = test::run_wvbi("wind " + (src / "examples/wind/four_nodes.yaml").string() + " -q -o " + w4.string());
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  e = test::run_wvbi("export " + w4.string() + " --bts " + (o.dir / "four.bts").string());
  BOOST_TEST_MESSAGE(e.out);
  BOOST_TEST(e.status == 1);
  BOOST_TEST(e.out.find("not a rectangular grid") != std::string::npos, e.out);
  BOOST_TEST(!fs::exists(o.dir / "four.bts"));
  // A response exported with the shapes of another basis is refused, naming the mismatch.
  const fs::path other = o.dir / "other_modes.h5";
  e = test::run_wvbi("modal " + (src / "examples/deck/three_span_deck.inp").string() + " --modes 2 -q -o " + other.string());
  BOOST_REQUIRE_MESSAGE(e.status == 0, e.out);
  e = test::run_wvbi("export " + resp + " --vtu " + (o.dir / "x").string() + " --modes " + other.string());
  BOOST_TEST(e.status == 1);
  BOOST_TEST(e.out.find("give the modes file") != std::string::npos, e.out);
}

BOOST_AUTO_TEST_SUITE_END()
