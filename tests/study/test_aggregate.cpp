// The `aggregate` stage's core (wvbi/study/aggregate.hpp): vbi runs written with the vbi
// writer, gathered per beta; the statistics against hand-computed values, the file round trip,
// and the errors a study can make (a run without its wind's beta/record, a record given twice,
// two vehicle cases mixed, a bad configuration).
#include <boost/test/unit_test.hpp>

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "wvbi/study/aggregate.hpp"
#include "wvbi/vbi/vbi_h5.hpp"

using namespace wvbi;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path dir = fs::temp_directory_path() / fmt::format("wvbi_aggregate_{}", ::getpid());
  TempDir() { fs::create_directories(dir); }
  ~TempDir() { fs::remove_all(dir); }
};

// A minimal but complete run.h5: two steps, one vehicle with the given peaks.
fs::path write_run(const fs::path& dir, std::optional<double> beta, std::optional<long> record, double eta_o,
                   double eta_s, double eta_y, double speed_kmh = -64.4, bool lift_off = false) {
  vbi::VbiOutput out;
  vbi::RunResult& r = out.run;
  r.dt_s = 0.01;
  r.steps = 2;
  r.t_s = Eigen::VectorXd::LinSpaced(2, 0, 0.01);
  r.q_b = Eigen::MatrixXd::Zero(2, 1);
  r.monitor = Eigen::MatrixXd::Zero(2, 6);
  vbi::VehicleHistory h;
  h.steps = 2;
  h.t_s = r.t_s;
  h.x_ref_m = Eigen::Vector2d(100, 99.8);
  h.q = Eigen::MatrixXd::Zero(2, 1);
  h.Fz_n = Eigen::MatrixXd::Constant(2, 4, 1e4);
  h.Fy_n = Eigen::MatrixXd::Zero(2, 4);
  h.U_r_mps = h.psi_rad = h.side_force_n = h.across_wind_local_mps = Eigen::VectorXd::Zero(2);
  h.wind_load = Eigen::MatrixXd::Zero(2, 6);
  h.on_deck = {1, 1};
  r.vehicles.push_back(h);
  vbi::RiskHistory k;
  k.eta_o = Eigen::Vector2d(0, eta_o);
  k.eta_s = Eigen::Vector2d(0, eta_s);
  k.eta_y = Eigen::Vector2d(0, eta_y);
  k.peak_o = {eta_o, 0.01, 99.8, true};
  k.peak_s = {eta_s, 0.01, 99.8, true};
  k.peak_y = {eta_y, 0.01, 99.8, true};
  k.accident_o = eta_o >= 1, k.accident_s = eta_s >= 1, k.accident_y = eta_y >= 1;
  k.lift_off = lift_off;
  out.risk.push_back(k);
  vbi::VehicleInfo info;
  info.name = "truck";
  info.lane = "upwind";
  info.speed_mps = speed_kmh / 3.6;
  info.dof_names = {"heave"};
  info.wheel_names = {"fl", "rl", "fr", "rr"};
  out.vehicles.push_back(info);
  out.monitor_node_ids = {1};
  out.wind_beta_deg = beta;
  if (record) out.wind_record = *record;
  const fs::path file = dir / fmt::format("run_{}_{}_{}.h5", beta.value_or(-1), record.value_or(-1), speed_kmh);
  vbi::write_vbi_file(file.string(), out, {});
  return file;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(aggregate)

BOOST_AUTO_TEST_CASE(statistics_per_beta_from_run_files_and_round_trip) {
  TempDir t;
  // Given in scrambled order: the aggregate sorts by (beta, record).
  const std::vector<fs::path> runs = {
      write_run(t.dir, 90, 1, 0.40, 0.50, 0.60, -64.4, true), write_run(t.dir, 45, 0, 0.30, 0.50, 0.70),
      write_run(t.dir, 90, 0, 0.20, 0.30, 0.40), write_run(t.dir, 45, 1, 0.50, 0.90, 1.10),
      write_run(t.dir, 135, 0, 0.10, 0.10, 0.20)};
  study::AggregateConfig c;
  c.critical_fraction = 0.7;
  const study::Aggregate a = study::aggregate_runs(runs, c);
  BOOST_TEST_REQUIRE(a.by_angle.size() == 3u);
  BOOST_TEST(a.vehicle == "truck");
  BOOST_TEST(a.vehicle_speed_kmh == -64.4, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(a.crossings[0].beta_deg == 45.0);
  BOOST_TEST(a.crossings[0].record == 0);
  BOOST_TEST(a.crossings[1].record == 1);
  const auto& b45 = a.by_angle[0];
  // eta_y at 45: 0.7 and 1.1 -> mean 0.9, sample std sqrt(0.08) (n - 1), max 1.1, one accident.
  const double err_mean = std::abs(b45.mean[2] - 0.9), err_std = std::abs(b45.stddev[2] - std::sqrt(0.08));
  BOOST_TEST_MESSAGE("aggregate: |mean - 0.9| = " << err_mean << ", |std - sqrt(0.08)| = " << err_std);
  BOOST_TEST(err_mean < 1e-15);
  BOOST_TEST(err_std < 1e-15);
  BOOST_TEST(b45.max[2] == 1.1);
  BOOST_TEST(b45.accidents == 1);
  BOOST_TEST(a.by_angle[1].lift_offs == 1);
  BOOST_TEST(a.by_angle[2].stddev[0] == 0.0);  // one record
  // Governing means 0.9 (45), 0.5 (90), 0.2 (135): peak at 45, range [45, 45] at 0.7 of it;
  // the cross-wind ratio 0.9 / 0.5.
  BOOST_TEST(a.critical.beta_peak_deg == 45.0);
  BOOST_TEST(a.critical.beta_min_deg == 45.0);
  BOOST_TEST(a.critical.beta_max_deg == 45.0);
  BOOST_TEST(study::kRatioNames[static_cast<std::size_t>(a.critical.peak_ratio)] == std::string("eta_y"));  // Ratio has no operator<<
  BOOST_TEST_REQUIRE(a.critical.peak_over_crosswind.has_value());
  BOOST_TEST(*a.critical.peak_over_crosswind == 1.8, boost::test_tools::tolerance(1e-14));

  const fs::path file = t.dir / "aggregate.h5";
  study::write_aggregate_file(file.string(), a, {});
  const study::Aggregate back = study::read_aggregate_file(file.string());
  BOOST_TEST(back.crossings.size() == 5u);
  BOOST_TEST(back.by_angle[0].mean[2] == a.by_angle[0].mean[2]);
  BOOST_TEST(back.crossings[3].peak_x_m[1] == 99.8);
  BOOST_TEST(back.critical.beta_max_deg == a.critical.beta_max_deg);
  const std::string csv = study::format_aggregate_csv(back);
  BOOST_TEST(std::count(csv.begin(), csv.end(), '\n') == 4);
  BOOST_TEST(csv.find("45,2,0.40000000000000002") != std::string::npos);
  BOOST_TEST(csv.substr(0, csv.find('\n')).ends_with(",accidents,lift_offs,critical"));
}

BOOST_AUTO_TEST_CASE(mistakes_of_a_study_are_errors_naming_the_files) {
  TempDir t;
  study::AggregateConfig c;
  const fs::path a = write_run(t.dir, 45, 0, 0.3, 0.5, 0.7);
  const fs::path no_wind = write_run(t.dir, std::nullopt, std::nullopt, 0.3, 0.5, 0.7);
  const fs::path other_speed = write_run(t.dir, 90, 0, 0.3, 0.5, 0.8, -80);
  auto message = [&](const std::vector<fs::path>& runs) {
    try {
      study::aggregate_runs(runs, c);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string m1 = message({a, no_wind});
  BOOST_TEST(m1.find(no_wind.string()) != std::string::npos);
  BOOST_TEST(m1.find("beta and record") != std::string::npos);
  const std::string m2 = message({a, other_speed});
  BOOST_TEST(m2.find("different vehicle cases") != std::string::npos);
  BOOST_TEST(m2.find(other_speed.string()) != std::string::npos);
  c.vehicle = "van";
  BOOST_TEST(message({a}).find("no vehicle named 'van'") != std::string::npos);
  c.vehicle.reset();
  BOOST_TEST(message({}).find("no run") != std::string::npos);
  // The same (beta, record) twice.
  fs::create_directories(t.dir / "b");
  const fs::path dup = write_run(t.dir / "b", 45, 0, 0.3, 0.5, 0.9);
  const std::string m3 = message({a, dup});
  BOOST_TEST(m3.find("both ran record 0 at beta = 45 deg") != std::string::npos);
  BOOST_TEST(m3.find(dup.string()) != std::string::npos);
}

BOOST_AUTO_TEST_CASE(configuration_errors_are_located) {
  auto errors = [](const char* text) {
    Diagnostics diag;
    study::parse_aggregate_config(YAML::Load(text), "risk.yaml", fs::temp_directory_path(), diag);
    std::string all;
    for (const auto& d : diag.all()) all += d.str() + "\n";
    return all;
  };
  BOOST_TEST(errors("runs: {from: crossing}\n").empty());
  BOOST_TEST(errors("vehicle: truck\n").find("missing required key 'runs'") != std::string::npos);
  const std::string typo = errors("runs: {from: crossing}\ncritical_fractoin: 0.8\n");
  BOOST_TEST(typo.find("risk.yaml:2:1: error:") != std::string::npos);
  BOOST_TEST(typo.find("critical_fraction") != std::string::npos);
  BOOST_TEST(errors("runs: {from: crossing}\ncritical_fraction: 0\n").find("risk.yaml:2:") != std::string::npos);
  BOOST_TEST(errors("runs: [no_such_run.h5]\n").find("no such file") != std::string::npos);
  BOOST_TEST(errors("runs: 3\n").find("expected") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
