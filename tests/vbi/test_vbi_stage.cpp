// The `vbi` stage's plumbing (docs/vbi.md): a configuration with files written here (modal
// basis, the bundled 13-DOF truck preset through wvbi_vehicle) gives exactly the run of the
// solver on the same scenario built by hand; run.h5 round-trips; bad configurations get located
// errors.
#include <boost/test/unit_test.hpp>

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "vbi_test_models.hpp"
#include "wvbi/vbi/coupled_solver.hpp"
#include "wvbi/vbi/vbi_config.hpp"
#include "wvbi/vbi/vbi_h5.hpp"
#include "wvbi/vbi/vbi_run.hpp"
#include "wvbi/vehicle/assembly.hpp"
#include "wvbi/vehicle/vehicle_config.hpp"
#include "wvbi/vehicle/vehicle_h5.hpp"
#include "wvbi/vehicle/vehicle_modes.hpp"

using namespace wvbi;
namespace fs = std::filesystem;

namespace {

struct Files {
  fs::path dir;
  modal::ModalBasis basis;
  vehicle::VehicleFile truck;
  Files() : dir(fs::temp_directory_path() / fmt::format("wvbi_vbi_stage_{}", ::getpid())) {
    fs::create_directories(dir);
    vbi::test::BeamSpec s;
    s.L = 60;
    s.elements = 60;
    s.mass_per_m = 8000;
    s.EI = 4e10;
    s.vertical_modes = 3, s.lateral_modes = 2, s.torsion_modes = 2;
    s.EI_lateral = 2e11, s.GJ = 3e10, s.polar_mass_per_m = 32000;
    basis = vbi::test::ss_beam_basis(s);
    modal::write_modal_basis(basis, (dir / "modes.h5").string(), {});
    Diagnostics diag;
    const YAML::Node preset = YAML::Load(vehicle::preset_text("truck-13dof"));
    const vehicle::VehicleSpec spec = vehicle::parse_vehicle(preset, "truck-13dof.yaml", diag);
    truck.model = vehicle::assemble_vehicle(spec, diag);
    diag.throw_if_errors();
    truck.aero = spec.aero;
    truck.modes = vehicle::vehicle_modes(truck.model);
    truck.source = spec.source;
    vehicle::write_vehicle_file((dir / "truck.h5").string(), truck, {});
  }
  ~Files() { fs::remove_all(dir); }
};

const char* kConfig = R"(
modes: {from: modes.h5}
dt_s: 0.01
damping_ratio: 0.01
approach_length_m: 10
lanes:
  - {name: upwind, deck_set: DECK, eccentricity_m: 0.73}
vehicles:
  - {vehicle: {from: truck.h5}, lane: upwind, speed_kmh: -64.4}
  - {vehicle: {from: truck.h5}, lane: upwind, speed_kmh: 50, entry_time_s: 1.5}
monitor_nodes: [31]
)";

// The stage's path: kConfig parsed as the stage parses it, run on the fixture's files.
vbi::VbiOutput run_stage_config(const Files& f) {
  Diagnostics diag;
  const vbi::VbiConfig c = vbi::parse_vbi_config(YAML::Load(kConfig), "vbi.yaml", f.dir, diag);
  BOOST_TEST_REQUIRE(!diag.has_errors());
  vbi::VbiFiles files;
  files.modes = f.dir / "modes.h5";
  files.lane_roads = {fs::path()};
  files.vehicles = {f.dir / "truck.h5", f.dir / "truck.h5"};
  return vbi::run_vbi(c, files);
}

}  // namespace

BOOST_AUTO_TEST_CASE(stage_run_equals_the_solver_on_the_same_scenario) {
  Files f;
  const vbi::VbiOutput out = run_stage_config(f);

  vbi::Scenario sc = vbi::test::one_lane(f.basis, 0.73);
  sc.approach_length_m = 10;
  sc.damping_ratio = {0.01};
  sc.vehicles.push_back({f.truck.model, 0, -64.4 / 3.6, 0});
  sc.vehicles.push_back({f.truck.model, 0, 50 / 3.6, 1.5});
  sc.monitor_nodes = {30};
  const vbi::RunResult direct = vbi::run_coupled(sc, {});
  BOOST_TEST(out.run.steps == direct.steps);
  BOOST_TEST((out.run.q_b - direct.q_b).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST((out.run.vehicles[1].Fz_n - direct.vehicles[1].Fz_n).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST(out.run.monitor.cols() == 6);

  const fs::path run = f.dir / "run.h5";
  vbi::write_vbi_file(run.string(), out, {});
  const vbi::VbiOutput back = vbi::read_vbi_file(run.string());
  BOOST_TEST(back.vehicles.size() == 2u);
  BOOST_TEST(back.vehicles[0].wheel_names == out.vehicles[0].wheel_names);
  BOOST_TEST(back.run.q_b.isApprox(out.run.q_b, 0.0));
  BOOST_TEST(back.run.vehicles[1].Fy_n.isApprox(out.run.vehicles[1].Fy_n, 0.0));
  BOOST_TEST(back.risk[0].peak_o.value == out.risk[0].peak_o.value);
  BOOST_TEST(back.monitor_node_ids == std::vector<std::int64_t>{31});
  const std::string csv = vbi::format_vbi_summary_csv(back);
  BOOST_TEST(std::count(csv.begin(), csv.end(), '\n') == 3);
  BOOST_TEST_MESSAGE("stage run: " << out.run.steps << " steps, peak eta_o of the first truck " << out.risk[0].peak_o.value
                                   << " at x = " << out.risk[0].peak_o.x_ref_m << " m");
}

namespace {
std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

// run.h5 records the wind it ran under (a study groups its runs by them) and no wall-clock
// time: two identical runs are byte-identical files.
BOOST_AUTO_TEST_CASE(run_file_records_the_wind_and_is_reproducible_byte_for_byte) {
  Files f;
  vbi::VbiOutput a = run_stage_config(f);
  BOOST_TEST(!a.wind_beta_deg.has_value());  // no wind, nothing recorded
  vbi::write_vbi_file((f.dir / "nowind.h5").string(), a, {});
  BOOST_TEST(!vbi::read_vbi_file((f.dir / "nowind.h5").string()).wind_record.has_value());

  a.wind_beta_deg = 55.0;
  a.wind_record = 7;
  vbi::write_vbi_file((f.dir / "a.h5").string(), a, {});
  vbi::VbiOutput b = run_stage_config(f);
  b.wind_beta_deg = 55.0;
  b.wind_record = 7;
  vbi::write_vbi_file((f.dir / "b.h5").string(), b, {});
  const vbi::VbiOutput back = vbi::read_vbi_file((f.dir / "a.h5").string());
  BOOST_TEST_REQUIRE(back.wind_beta_deg.has_value());
  BOOST_TEST(*back.wind_beta_deg == 55.0);
  BOOST_TEST_REQUIRE(back.wind_record.has_value());
  BOOST_TEST(*back.wind_record == 7);
  const std::string ba = file_bytes(f.dir / "a.h5"), bb = file_bytes(f.dir / "b.h5");
  BOOST_TEST(ba.size() > 0u);
  BOOST_TEST((ba == bb), "two identical runs differ in their bytes");
}

BOOST_AUTO_TEST_CASE(bad_configurations_are_located_errors) {
  Files f;
  Diagnostics diag;
  const char* bad = R"(
modes: {from: modes.h5}
dt_s: -1
sheme: coupled
lanes:
  - {name: a, deck_set: DECK}
vehicles:
  - {vehicle: {from: truck.h5}, lane: b, speed_kmh: 0}
)";
  (void)vbi::parse_vbi_config(YAML::Load(bad), "vbi.yaml", f.dir, diag);
  BOOST_TEST(diag.has_errors());
  std::string all;
  for (const auto& d : diag.all()) all += d.str() + "\n";
  BOOST_TEST_MESSAGE(all);
  BOOST_TEST(all.find("vbi.yaml:3:") != std::string::npos);       // dt_s
  BOOST_TEST(all.find("sheme") != std::string::npos);             // unknown key, did you mean
  BOOST_TEST(all.find("no lane named 'b'") != std::string::npos);
  BOOST_TEST(all.find("non-zero speed") != std::string::npos);
}
