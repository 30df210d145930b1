// The buffeting response file (one writer, one reader, schema version checked, nothing
// non-finite written) and the configuration parser (defaults, canonical form, located errors).
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>

#include "wvbi/buffeting/buffeting_config.hpp"
#include "wvbi/buffeting/buffeting_h5.hpp"

namespace fs = std::filesystem;
using namespace wvbi;
using namespace wvbi::buffeting;

namespace {

BuffetingResult small_result() {
  BuffetingResult r;
  const Eigen::Index m = 3, nt = 5000;  // more than one write block of columns
  r.config_yaml = "deck_set: DECK\n";
  r.beta_deg = 45;
  r.statistics_from_s = 1;
  r.t = Eigen::VectorXd::LinSpaced(nt, 0, 0.01 * (nt - 1));
  r.frequency_hz = Eigen::VectorXd::LinSpaced(m, 0.5, 1.5);
  r.damping_ratio = Eigen::VectorXd::Constant(m, 0.01);
  r.modal.dt_s = 0.01;
  r.modal.q = Eigen::MatrixXd::Random(m, nt);
  r.modal.qd = Eigen::MatrixXd::Random(m, nt);
  r.modal.qdd = Eigen::MatrixXd::Random(m, nt);
  r.C_ae = Eigen::MatrixXd::Random(m, m);
  r.K_ae = Eigen::MatrixXd::Random(m, m);
  r.Q_mean = Eigen::VectorXd::Random(m);
  r.q_static = Eigen::VectorXd::Random(m);
  r.deck_node_id = {1, 2};
  // Dynamic sizes: GCC 12 warns falsely on AVX-512 loads of fixed-size 2-vectors.
  r.deck_x = Eigen::VectorXd::LinSpaced(2, 0, 1);
  r.deck_tributary = Eigen::VectorXd::Constant(2, 0.5);
  r.deck_U_y = Eigen::VectorXd::LinSpaced(2, 20, 21);
  r.monitor.node_id = {2};
  r.monitor_x = Eigen::VectorXd::Constant(1, 1.0);
  r.monitor_static = Eigen::VectorXd::Random(3);
  r.monitor.displacement = Eigen::MatrixXd::Random(3, nt);
  r.monitor.velocity = Eigen::MatrixXd::Random(3, nt);
  r.monitor.acceleration = Eigen::MatrixXd::Random(3, nt);
  r.envelope_node_id = {1, 2};
  r.envelope_x = Eigen::VectorXd::LinSpaced(2, 0, 1);
  for (auto* v : {&r.envelope.mean, &r.envelope.std, &r.envelope.rms, &r.envelope.max, &r.envelope.min,
                  &r.envelope.peak, &r.static_deflection})
    *v = Eigen::VectorXd::Random(6);
  return r;
}

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("wvbi_buffeting_io_" + std::to_string(::getpid()) + "_" + name);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(buffeting_io)

BOOST_AUTO_TEST_CASE(file_round_trip_is_exact) {
  const BuffetingResult r = small_result();
  const fs::path p = temp("rt.h5");
  write_buffeting_file(r, p.string(), {"0.0.test", "rev", {}});
  const BuffetingResult b = read_buffeting_file(p.string());
  BOOST_TEST((b.modal.q.array() == r.modal.q.array()).all());
  BOOST_TEST((b.modal.qdd.array() == r.modal.qdd.array()).all());
  BOOST_TEST((b.C_ae.array() == r.C_ae.array()).all());
  BOOST_TEST((b.monitor.acceleration.array() == r.monitor.acceleration.array()).all());
  BOOST_TEST((b.envelope.peak.array() == r.envelope.peak.array()).all());
  BOOST_TEST((b.static_deflection.array() == r.static_deflection.array()).all());
  BOOST_TEST((b.monitor_static.array() == r.monitor_static.array()).all());
  BOOST_TEST(b.beta_deg == 45.0);
  BOOST_TEST(b.deck_node_id == r.deck_node_id);
  BOOST_TEST(format_envelope_csv(b) == format_envelope_csv(r));
  fs::remove(p);
}

BOOST_AUTO_TEST_CASE(non_finite_results_are_refused) {
  BuffetingResult r = small_result();
  r.modal.q(1, 4000) = std::nan("");
  const fs::path p = temp("nan.h5");
  try {
    write_buffeting_file(r, p.string(), {"0.0.test", "rev", {}});
    BOOST_FAIL("a non-finite response was written");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("non-finite") != std::string::npos);
  }
  fs::remove(p);
}

BOOST_AUTO_TEST_CASE(other_files_and_versions_are_refused) {
  const fs::path p = temp("v.h5");
  write_buffeting_file(small_result(), p.string(), {"0.0.test", "rev", {}});
  {
    auto lock = h5::lock();
    H5::H5File f(p.string(), H5F_ACC_RDWR);
    h5::set_attr(f, "schema_version", std::int64_t{99});
  }
  try {
    (void)read_buffeting_file(p.string());
    BOOST_FAIL("version 99 was read");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("schema version 99") != std::string::npos);
  }
  fs::remove(p);
}

BOOST_AUTO_TEST_CASE(config_defaults_and_errors) {
  Diagnostics diag;
  const auto c = parse_buffeting_config(
      YAML::Load("modes: {from: bridge}\nwind: {from: wind}\naero: {from: aero}\ndeck_set: DECK_UP\n"),
      "b.yaml", ".", diag);
  BOOST_TEST(!diag.has_errors());
  BOOST_TEST(c.modes.from_step);
  BOOST_TEST(c.damping_ratio.size() == 1u);
  BOOST_TEST(c.damping_ratio[0] == 0.01);
  BOOST_TEST(c.forces.air_density_kg_m3 == 1.225);
  BOOST_TEST(c.forces.ramp_s == 10.0);
  BOOST_TEST(c.forces.self_excited);
  BOOST_TEST(c.envelope_set == "DECK_UP");
  BOOST_TEST(YAML::Dump(canonical_yaml(c)).find("ramp_s: 10") != std::string::npos);

  Diagnostics bad;
  (void)parse_buffeting_config(
      YAML::Load("modes: {from: missing.h5}\nwind: {from: w}\naero: {from: a}\n"
                 "coefficients: {B_m: 1, D_m: 1, CD: 1, CL: 0, CM: 0, dCD_per_rad: 0, dCL_per_rad: 0, dCM_per_rad: 0}\n"
                 "deck_set: D\ndamping_ratio: 1.5\nresponse: static\nforce_scale: -1\n"),
      "b.yaml", ".", bad);
  std::string all;
  for (const auto& dgn : bad.all()) all += dgn.message + "\n";
  BOOST_TEST_MESSAGE(all);
  BOOST_TEST(all.find("does not exist") != std::string::npos);
  BOOST_TEST(all.find("not both") != std::string::npos);
  BOOST_TEST(all.find("critical") != std::string::npos);
  BOOST_TEST(all.find("quasi-static") != std::string::npos);
  BOOST_TEST(all.find("force_scale") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
