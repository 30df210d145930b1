// The report's risk section (paper Sect. 6, Fig. 16) from an aggregate written by the `aggregate`
// stage's own writer and read back through its reader: the findings state the critical range,
// the changes against beta = 90 deg and the accident counts as computed from the data.
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "external_tools.hpp"
#include "wvbi/report/report_page.hpp"
#include "wvbi/report/report_risk.hpp"

using namespace wvbi;
namespace fs = std::filesystem;

namespace {

// Five angles, two records each; eta_y governs and peaks at 45 deg (mean 1.1),
// 90 deg has eta_y 0.88, eta_s 0.5, eta_o 0.4.
study::Aggregate known_aggregate() {
  study::Aggregate a;
  a.vehicle = "truck";
  a.vehicle_speed_kmh = -64.4;
  a.mu_c = 0.7;
  a.critical_fraction = 0.9;
  const double beta[] = {20, 45, 60, 90, 135};
  const double y[] = {0.7, 1.1, 1.0, 0.88, 0.3};
  const double s[] = {0.4, 0.6, 0.65, 0.5, 0.2};
  const double o[] = {0.3, 0.5, 0.52, 0.4, 0.1};
  for (int i = 0; i < 5; ++i)
    for (long r = 0; r < 2; ++r) {
      study::CrossingPeaks c;
      c.beta_deg = beta[i];
      c.record = r;
      const double d = r == 0 ? 0.05 : -0.05;  // records differ, means stay as above
      c.peak = {o[i] + d, s[i] + d, y[i] + d};
      c.accident = c.peak[2] >= 1;
      c.lift_off = i == 1 && r == 0;
      a.crossings.push_back(c);
    }
  a.by_angle = study::statistics_by_angle(a.crossings);
  a.critical = study::critical_range(a.by_angle, a.critical_fraction);
  return a;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(report_risk)

BOOST_AUTO_TEST_CASE(findings_state_what_the_aggregate_holds) {
  const std::string f = joined(report::risk_findings(known_aggregate()));
  BOOST_TEST_MESSAGE(f);
  // governing mean >= 0.9 * 1.1 = 0.99: 45 and 60 deg (1.0); 20 deg (0.7) and 90 deg (0.88) not.
  BOOST_TEST(f.find("beta = 45 to 60 deg") != std::string::npos);
  BOOST_TEST(f.find("1.1 (eta_y (yaw)), is at beta = 45 deg") != std::string::npos);
  // largest means over 45..60 against 90 deg: eta_y 1.1/0.88 = +25 %, eta_s 0.65/0.5 = +30 %,
  // eta_o 0.52/0.4 = +30 %.
  BOOST_TEST(f.find("eta_y (yaw) +25 %") != std::string::npos);
  BOOST_TEST(f.find("eta_s (side-slip) +30 % (largest mean 0.65 at beta = 60 deg") != std::string::npos);
  BOOST_TEST(f.find("eta_o (overturning) +30 %") != std::string::npos);
  // accidents (eta_y >= 1): 1.15 and 1.05 at 45 deg, 1.05 at 60 deg; none at >= 90 deg.
  BOOST_TEST(f.find("3 of 10, 0 of them at beta >= 90 deg; with a wheel lift-off: 1") != std::string::npos);

  study::Aggregate no90 = known_aggregate();
  std::erase_if(no90.crossings, [](const study::CrossingPeaks& c) { return c.beta_deg == 90; });
  no90.by_angle = study::statistics_by_angle(no90.crossings);
  no90.critical = study::critical_range(no90.by_angle, 0.9);
  BOOST_TEST(joined(report::risk_findings(no90)).find("was not computed: no comparison") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(page_reads_the_aggregate_through_its_reader,
                     *boost::unit_test::precondition(test::needs_tools({"gnuplot"}, "gnuplot-nox"))) {
  const fs::path dir = fs::temp_directory_path() / ("wvbi_report_risk_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "aggregate.h5";
  study::write_aggregate_file(file.string(), known_aggregate(), {"test", "none", {}});
  report::ReportConfig c;
  c.aggregate.from = file.string();
  c.aggregate.file = file;
  report::ReportInputs in;
  in.aggregate = report::ResolvedInput{"aggregate", "aggregate.h5", {file}};
  const std::string html = report::build_report(c, in, {"test", "none", "", YAML::Node()});
  BOOST_TEST(html.find("<figure id=\"fig-risk-beta\">") != std::string::npos);
  BOOST_TEST(html.find("beta = 45 to 60 deg") != std::string::npos);
  BOOST_TEST(html.find("wvbi-risk-aggregate") != std::string::npos);  // provenance: its schema

  // Not an aggregate: refused by the reader, naming the file.
  const fs::path wrong = dir / "not_an_aggregate.h5";
  fs::copy_file(file, wrong);
  { std::ofstream(wrong, std::ios::trunc) << "plain text"; }
  in.aggregate = report::ResolvedInput{"aggregate", "x", {wrong}};
  try {
    report::build_report(c, in, {"test", "none", "", YAML::Node()});
    BOOST_TEST(false, "a text file was read as an aggregate");
  } catch (const std::exception& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("not_an_aggregate.h5") != std::string::npos);
  }
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()
