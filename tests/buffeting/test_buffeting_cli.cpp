// `wvbi buffeting` as a user runs it: modal basis and wind field written by wvbi, the response
// file read back with the library's reader, the quasi-static option, and located errors.
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "modal/modal_basis.hpp"
#include "run_command.hpp"
#include "wvbi/aero/aero_file.hpp"
#include "wvbi/buffeting/buffeting_h5.hpp"
#include "wvbi/buffeting/deck_wind_loads.hpp"
#include "wvbi/wind/wind_h5.hpp"

namespace fs = std::filesystem;
using namespace wvbi;

namespace {
using wvbi::test::run_wvbi;
void write_text(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

const fs::path& inputs() {
  static const fs::path d = [] {
    const fs::path dir = fs::temp_directory_path() / ("wvbi_buffeting_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const auto m = run_wvbi("-q modal " + std::string(WVBI_SOURCE_DIR) +
                            "/examples/deck/three_span_deck.inp --modes 20 --set DECK -o " + (dir / "modes.h5").string());
    BOOST_TEST_REQUIRE(m.status == 0, m.out);
    write_text(dir / "wind.yaml",
               "points: {from: modes.h5, set: DECK}\nbeta_deg: 60\n"
               "profile: {model: log, z0_m: 0.05, reference_speed_mps: 25, reference_height_m: lowest}\n"
               "dt_s: 0.02\nduration_s: 60\nseed: 5\n");
    const auto w = run_wvbi("-q wind " + (dir / "wind.yaml").string() + " -o " + (dir / "wind.h5").string());
    BOOST_TEST_REQUIRE(w.status == 0, w.out);
    return dir;
  }();
  return d;
}

const std::string kCoefficients =
    "coefficients: {B_m: 12, D_m: 2.2, CD: 1.1, CL: -0.25, CM: 0.04, dCD_per_rad: 0.3, "
    "dCL_per_rad: 4.5, dCM_per_rad: 1.1}\n";
}  // namespace

BOOST_AUTO_TEST_SUITE(buffeting_cli)

BOOST_AUTO_TEST_CASE(response_file_summary_and_csv) {
  const fs::path d = inputs();
  write_text(d / "b.yaml", "modes: {from: modes.h5}\nwind: {from: wind.h5}\n" + kCoefficients +
                               "deck_set: DECK\nramp_s: 5\nmonitor: {nodes: [21, 11]}\n");
  const auto r = run_wvbi("buffeting " + (d / "b.yaml").string() + " -o " + (d / "r.h5").string() +
                          " --csv " + (d / "r").string());
  BOOST_TEST_MESSAGE(r.out);
  BOOST_TEST_REQUIRE(r.status == 0);
  BOOST_TEST(r.out.find("Response at the monitor nodes from t = 5 s") != std::string::npos);
  BOOST_TEST(!fs::exists(d / "r.h5.partial"));
  const buffeting::BuffetingResult res = buffeting::read_buffeting_file((d / "r.h5").string());
  BOOST_TEST(res.modal.q.rows() == 20);
  BOOST_TEST(res.modal.q.cols() == 3000);
  BOOST_TEST(res.t.size() == 3000);
  BOOST_TEST(res.monitor.node_id.size() == 2u);
  BOOST_TEST(res.monitor.displacement.rows() == 6);
  BOOST_TEST(res.envelope_node_id.size() == 41u);
  BOOST_TEST(res.C_ae.rows() == 20);
  BOOST_TEST((res.envelope.peak.array() >= res.envelope.mean.array().abs() - 1e-15).all());
  BOOST_TEST(res.statistics_from_s == 5.0);
  // The mean response after the ramp is close to the static deflection at midspan (p).
  const auto k = static_cast<Eigen::Index>(20);  // node 21 is the 21st of DECK sorted by x
  BOOST_TEST(res.envelope_node_id[static_cast<std::size_t>(k)] == 21);
  const double p_static = res.static_deflection(3 * k), p_mean = res.envelope.mean(3 * k);
  BOOST_TEST(res.monitor.node_id[1] == 21);  // monitor nodes sorted by x: 11, 21
  BOOST_TEST(res.monitor_static(3) == p_static);
  BOOST_TEST_MESSAGE("midspan p: static " << p_static << ", mean of the record " << p_mean);
  BOOST_TEST(std::abs(p_mean / p_static - 1) < 0.2);
  std::ifstream csv(d / "r_envelope.csv");
  std::string header;
  std::getline(csv, header);
  BOOST_TEST(header.find("node_id,x_m,p_m_static,p_m_mean,p_m_std") == 0u);
}

BOOST_AUTO_TEST_CASE(coefficients_from_an_aero_file_per_section) {
  // Two sections written with the aero library (linear tables, so the fitted C and C' at α_s are
  // exact): C on 0 <= x <= 30 m, A elsewhere. The stage must give each deck node its section:
  // C_ae and K_ae in the file equal those computed with the per-node coefficients.
  const fs::path d = inputs();
  aero::AeroModel model;
  auto section = [](const std::string& name, double D, double cd) {
    aero::Section s;
    s.name = name;
    s.B_m = 12;
    s.D_m = D;
    for (int a = -10; a <= 10; ++a) {
      const double r = a * M_PI / 180;
      s.table.alpha_deg.push_back(a);
      s.table.CD.push_back(cd + 0.3 * r);
      s.table.CL.push_back(-0.25 + 4.5 * r);
      s.table.CM.push_back(0.04 + 1.1 * r);
    }
    s.table.source = "test";
    return s;
  };
  model.sections = {section("A", 2.2, 1.1), section("C", 4.0, 1.6)};
  aero::DeckRule rc;
  rc.has_x_range = true, rc.x_min_m = 0, rc.x_max_m = 30, rc.section = "C";
  aero::DeckRule ra;
  ra.has_x_range = true, ra.x_min_m = -1e9, ra.x_max_m = 1e9, ra.section = "A";
  model.deck = {rc, ra};
  aero::fit_sections(model);
  aero::write_aero_file(model, (d / "aero.h5").string(), {"test", "test", {}});
  write_text(d / "a.yaml", "modes: {from: modes.h5}\nwind: {from: wind.h5}\naero: {from: aero.h5}\n"
                           "deck_set: DECK\nramp_s: 5\n");
  const auto r = run_wvbi("-q buffeting " + (d / "a.yaml").string() + " -o " + (d / "a.h5").string());
  BOOST_TEST_REQUIRE(r.status == 0, r.out);
  const auto res = buffeting::read_buffeting_file((d / "a.h5").string());

  const modal::ModalBasis basis = modal::read_modal_basis((d / "modes.h5").string());
  const wind::WindFile wind = wind::read_wind_file((d / "wind.h5").string());
  const auto ids = basis.node_sets.at("DECK");
  std::vector<aero::DeckCoefficients> coeff;
  for (auto id : ids) {
    double x = 0;
    for (std::size_t i = 0; i < basis.node_ids.size(); ++i)
      if (basis.node_ids[i] == id) x = basis.coords(static_cast<Eigen::Index>(i), 0);
    coeff.push_back(model.sections[x <= 30 ? 1 : 0].at_alpha_s);
  }
  BOOST_TEST(std::abs(model.sections[1].at_alpha_s.dCL - 4.5) < 1e-9);
  const auto L = buffeting::compute_modal_wind_loads(basis, buffeting::make_deck_line(basis, ids, coeff), wind, {});
  const double e = (res.C_ae - L.C_ae).cwiseAbs().maxCoeff() / L.C_ae.cwiseAbs().maxCoeff();
  const double ek = (res.K_ae - L.K_ae).cwiseAbs().maxCoeff() / L.K_ae.cwiseAbs().maxCoeff();
  BOOST_TEST_MESSAGE("aero file, two sections: C_ae rel. error " << e << ", K_ae " << ek);
  BOOST_TEST(e < 1e-12);
  BOOST_TEST(ek < 1e-12);
}

BOOST_AUTO_TEST_CASE(quasi_static_response) {
  const fs::path d = inputs();
  write_text(d / "q.yaml", "modes: {from: modes.h5}\nwind: {from: wind.h5}\n" + kCoefficients +
                               "deck_set: DECK\nresponse: quasi-static\n");
  const auto r = run_wvbi("buffeting " + (d / "q.yaml").string() + " -o " + (d / "q.h5").string());
  BOOST_TEST_MESSAGE(r.out);
  BOOST_TEST_REQUIRE(r.status == 0);
  BOOST_TEST(r.out.find("Quasi-static deflection") != std::string::npos);
  const auto res = buffeting::read_buffeting_file((d / "q.h5").string());
  BOOST_TEST(res.response == "quasi-static");
  BOOST_TEST(res.t.size() == 0);
  BOOST_TEST(res.static_deflection.cwiseAbs().maxCoeff() > 0);
}

BOOST_AUTO_TEST_CASE(errors_are_located) {
  const fs::path d = inputs();
  write_text(d / "e1.yaml", "modes: {from: modes.h5}\nwind: {from: wind.h5}\n" + kCoefficients +
                                "deck_set: DECK\nself_exited: false\n");
  const auto r1 = run_wvbi("buffeting " + (d / "e1.yaml").string() + " -o " + (d / "e.h5").string());
  BOOST_TEST_MESSAGE(r1.out);
  BOOST_TEST(r1.status == 1);
  BOOST_TEST(r1.out.find("e1.yaml:") != std::string::npos);
  BOOST_TEST(r1.out.find("e1.yaml:5:1: error") != std::string::npos);
  BOOST_TEST(r1.out.find("did you mean 'self_excited'") != std::string::npos);

  write_text(d / "e2.yaml", "modes: {from: modes.h5}\nwind: {from: wind.h5}\ndeck_set: DECK\n");
  const auto r2 = run_wvbi("buffeting " + (d / "e2.yaml").string() + " -o " + (d / "e.h5").string());
  BOOST_TEST_MESSAGE(r2.out);
  BOOST_TEST(r2.status == 1);
  BOOST_TEST(r2.out.find("missing deck coefficients") != std::string::npos);

  write_text(d / "e3.yaml", "modes: {from: modes.h5}\nwind: {from: wind.h5}\n" + kCoefficients +
                                "deck_set: NO_SUCH_SET\n");
  const auto r3 = run_wvbi("buffeting " + (d / "e3.yaml").string() + " -o " + (d / "e.h5").string());
  BOOST_TEST_MESSAGE(r3.out);
  BOOST_TEST(r3.status == 1);
  BOOST_TEST(r3.out.find("e3.yaml:4:11: error: deck_set: node set 'NO_SUCH_SET'") != std::string::npos);
  BOOST_TEST(!fs::exists(d / "e.h5"));
  BOOST_TEST(!fs::exists(d / "e.h5.partial"));

  write_text(d / "e4.yaml", "modes: {from: modes.h5}\nwind: {from: wind.h5}\n" + kCoefficients +
                                "deck_set: DECK\ndamping_ratio: [0.01, 0.02]\n");
  const auto r4 = run_wvbi("buffeting " + (d / "e4.yaml").string() + " -o " + (d / "e.h5").string());
  BOOST_TEST_MESSAGE(r4.out);
  BOOST_TEST(r4.status == 1);
  BOOST_TEST(r4.out.find("e4.yaml:5:16: error: damping_ratio has 2 values but the modal basis has 20 modes") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(buffeting_pipeline)

BOOST_AUTO_TEST_CASE(example_pipeline_runs_buffeting_per_beta) {
  // examples/pipeline/buffeting-study.yaml in a scratch copy (with the deck it references).
  const fs::path d = fs::temp_directory_path() / ("wvbi_buffeting_pipe_" + std::to_string(::getpid()));
  fs::create_directories(d / "pipeline");
  fs::create_directories(d / "deck");
  fs::copy_file(std::string(WVBI_SOURCE_DIR) + "/examples/pipeline/buffeting-study.yaml", d / "pipeline/study.yaml");
  fs::copy_file(std::string(WVBI_SOURCE_DIR) + "/examples/deck/three_span_deck.inp", d / "deck/three_span_deck.inp");
  const auto r = run_wvbi("-q run " + (d / "pipeline/study.yaml").string());
  BOOST_TEST_REQUIRE(r.status == 0, r.out);
  const auto s = run_wvbi("status " + (d / "pipeline/study.yaml").string() + " --paths");
  BOOST_TEST_REQUIRE(s.status == 0, s.out);
  auto path_of = [&](const std::string& task) {
    const auto at = s.out.find(task);
    BOOST_TEST_REQUIRE(at != std::string::npos, s.out);
    const auto p0 = s.out.find('/', at), p1 = s.out.find('\n', at);
    return s.out.substr(p0, p1 - p0);
  };
  const auto r45 = buffeting::read_buffeting_file(path_of("response[beta_deg=45]"));
  const auto r90 = buffeting::read_buffeting_file(path_of("response[beta_deg=90]"));
  BOOST_TEST(r45.beta_deg == 45.0);
  BOOST_TEST(r90.beta_deg == 90.0);
  // Mean forces scale with sin²β (Eq. 14a, 18); K_ae too, so the static ratio is close to 1/2.
  const Eigen::Index mid = 3 * 20;  // node 21, p
  const double ratio = r45.static_deflection(mid) / r90.static_deflection(mid);
  const double qratio = r45.Q_mean.norm() / r90.Q_mean.norm();
  BOOST_TEST_MESSAGE("pipeline: static p at midspan, beta 45 / beta 90 = " << ratio << ", |Q_mean| ratio " << qratio);
  BOOST_TEST(std::abs(qratio - 0.5) < 1e-12);
  BOOST_TEST(std::abs(ratio - 0.5) < 0.02);
  fs::remove_all(d);
}

BOOST_AUTO_TEST_SUITE_END()
