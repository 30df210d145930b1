// The `report` stage's parameters (docs/report.md): located errors, did-you-mean, the canonical
// form, references to steps and files.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>

#include "wvbi/report/report_config.hpp"

using namespace wvbi;
using namespace wvbi::report;
namespace fs = std::filesystem;

namespace {
ReportConfig parse(const std::string& yaml, Diagnostics& diag, const fs::path& base = fs::temp_directory_path()) {
  return parse_report_config(YAML::Load(yaml), "report.yaml", base, diag);
}
std::string errors(const Diagnostics& d) {
  std::string s;
  for (const auto& m : d.all()) s += m.str() + "\n";
  return s;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(report_config)

BOOST_AUTO_TEST_CASE(steps_and_defaults) {
  Diagnostics d;
  const auto c = parse("vbi: {from: crossing}\nwind: {from: w}\nbuffeting: {from: response}\n"
                       "extra_steps: [{from: truck}, {from: road}]\nspectra: {node: 12}\n", d);
  BOOST_TEST_REQUIRE(!d.has_errors(), errors(d));
  BOOST_TEST(c.title == "wvbi study report");
  BOOST_TEST(c.vbi.from_step);
  BOOST_TEST(c.buffeting.size() == 1u);
  BOOST_TEST(c.extra_steps.size() == 2u);
  BOOST_TEST(*c.spectra.node == 12);
  BOOST_TEST(!c.spectra.pair);
  BOOST_TEST(c.spectra.overlap == 0.5);
  const YAML::Node n = canonical_yaml(c);
  BOOST_TEST(n["spectra"]["segment_s"].as<std::string>() == "auto");
  BOOST_TEST(n["extra_steps"].size() == 2u);
  BOOST_TEST(!n["aggregate"]);
}

BOOST_AUTO_TEST_CASE(a_file_is_resolved_and_a_missing_one_is_an_error) {
  const fs::path dir = fs::temp_directory_path() / "wvbi_report_config_test";
  fs::create_directories(dir);
  std::ofstream(dir / "run.h5") << "x";
  Diagnostics d;
  const auto c = parse("vbi: {from: run.h5}\n", d, dir);
  BOOST_TEST(!d.has_errors(), errors(d));
  BOOST_TEST(!c.vbi.from_step);
  BOOST_TEST(c.vbi.file == dir / "run.h5");
  Diagnostics d2;
  parse("vbi: {from: nope.h5}\n", d2, dir);
  BOOST_TEST(errors(d2).find("does not exist") != std::string::npos, errors(d2));
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(bad_input_is_reported_with_its_location) {
  Diagnostics d;
  parse("titel: x\nwind: {from: w}\nspectra: {pair: [3, 3], overlap: 0.95, segment_s: -1}\n", d);
  const std::string e = errors(d);
  BOOST_TEST_MESSAGE(e);
  BOOST_TEST(e.find("report.yaml:1:1: error:") != std::string::npos, e);
  BOOST_TEST(e.find("did you mean 'title'") != std::string::npos, e);
  BOOST_TEST(e.find("must differ") != std::string::npos, e);
  BOOST_TEST(e.find("overlap") != std::string::npos, e);
  BOOST_TEST(e.find("segment_s") != std::string::npos, e);
}

BOOST_AUTO_TEST_CASE(nothing_to_report_and_orphan_keys_are_errors) {
  Diagnostics d;
  parse("title: empty\n", d);
  BOOST_TEST(errors(d).find("nothing to report") != std::string::npos, errors(d));
  Diagnostics d2;
  parse("modal: {from: bridge}\nvehicle: truck\nspectra: {node: 1}\n", d2);
  BOOST_TEST(errors(d2).find("no 'vbi'") != std::string::npos, errors(d2));
  BOOST_TEST(errors(d2).find("no 'wind'") != std::string::npos, errors(d2));
  Diagnostics d3;
  parse("vbi: crossing\n", d3);
  BOOST_TEST(errors(d3).find("expected a mapping {from: FILE_OR_STEP}") != std::string::npos, errors(d3));
}

BOOST_AUTO_TEST_SUITE_END()
