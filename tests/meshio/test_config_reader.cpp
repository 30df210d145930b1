#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cstdio>

#include "meshio/config_reader.hpp"

using namespace wvbi;
using wvbi::config::ConfigReader;

BOOST_AUTO_TEST_SUITE(config_reader)

BOOST_AUTO_TEST_CASE(reads_typed_values_and_defaults) {
  Diagnostics diag;
  ConfigReader r(YAML::Load("dt_s: 0.01\nmodes: 12\nname: deck\nlist: [1, 2.5]\n"), "w.yaml", diag);
  BOOST_TEST(r.number("dt_s", config::positive()) == 0.01);
  BOOST_TEST(r.integer("modes") == 12);
  BOOST_TEST(r.string("name") == "deck");
  BOOST_TEST(r.number("duration_s", 600.0) == 600.0);
  BOOST_TEST(r.numbers("list").size() == 2u);
  r.finish();
  BOOST_TEST(!diag.has_errors());
}

BOOST_AUTO_TEST_CASE(reports_every_error_with_line_and_column) {
  Diagnostics diag;
  ConfigReader r(YAML::Load("dt_s: -1\nspectrum: kaimel\nduraton_s: 600\n"), "w.yaml", diag,
                 "wind");
  r.number("dt_s", config::positive());
  r.choice("spectrum", {"kaimal", "von-karman"});
  r.number("duration_s", 600.0);
  r.number("fmax_hz");
  r.finish();
  BOOST_TEST(diag.error_count() == 4u);
  std::string all;
  for (const auto& d : diag.all()) all += d.str() + "\n";
  BOOST_TEST_MESSAGE(all);
  BOOST_TEST(all.find("w.yaml:1:7: error: wind: 'dt_s': value -1 out of range: expected > 0") !=
             std::string::npos);
  BOOST_TEST(all.find("w.yaml:2:11: error: wind: 'spectrum': unknown value 'kaimel'") !=
             std::string::npos);
  BOOST_TEST(all.find("did you mean 'kaimal'?") != std::string::npos);
  BOOST_TEST(all.find("missing required key 'fmax_hz'") != std::string::npos);
  BOOST_TEST(all.find("w.yaml:3:1: error: wind: unknown key 'duraton_s' (did you mean "
                      "'duration_s'?)") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(integer_lists_refuse_fractions_and_values_a_double_cannot_hold) {
  // Found by the fuzz_pipeline campaign (UBSan, tests/data/fuzz/pipeline/buffeting_monitor_node_1e30.yaml):
  // a monitor node id of 1.06e30 passed the "is it whole" check and its conversion to int64
  // was undefined. Node id lists (buffeting monitor.nodes, vbi monitor_nodes) now use integers().
  Diagnostics diag;
  ConfigReader r(YAML::Load("ok: [1, 10625, -3]\nbad: [1.5, 1.0625e30, 7]\nscalar: 3\n"), "n.yaml", diag);
  const auto ok = r.integers("ok");
  BOOST_TEST((ok == std::vector<long long>{1, 10625, -3}));
  const auto bad = r.integers("bad");
  BOOST_TEST((bad == std::vector<long long>{7}));
  BOOST_TEST(r.integers("scalar").empty());
  r.finish();
  std::string all;
  for (const auto& d : diag.all()) all += d.str() + "\n";
  BOOST_TEST_MESSAGE(all);
  BOOST_TEST(diag.error_count() == 3u);
  BOOST_TEST(all.find("'bad': expected a whole number, got 1.5") != std::string::npos);
  BOOST_TEST(all.find("'bad': whole number 1.0625e30 is beyond ±2^53") != std::string::npos);
  BOOST_TEST(all.find("'scalar': expected a list of whole numbers") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(yaml_syntax_error_points_at_the_problem) {
  const std::string path = "/tmp/wvbi_bad_" + std::to_string(::getpid()) + ".yaml";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("a: [1, 2\nb: 3\n", f);
    std::fclose(f);
  }
  try {
    config::load_yaml_file(path);
    BOOST_FAIL("expected a SourceError");
  } catch (const SourceError& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).rfind(path + ":", 0) == 0);
    BOOST_TEST(std::string(e.what()).find(": error: ") != std::string::npos);
  }
  std::remove(path.c_str());
}

BOOST_AUTO_TEST_SUITE_END()
