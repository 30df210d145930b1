// `wvbi road` as a user runs it, and a pipeline step `kind: road` beside a wind step.
#include <unistd.h>

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"
#include "wvbi/road/road_h5.hpp"

namespace fs = std::filesystem;

namespace {
using Result = wvbi::test::CommandResult;
Result run(const std::string& args) { return wvbi::test::run_wvbi(args); }
fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("wvbi_road_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}
void write_text(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }
}  // namespace

BOOST_AUTO_TEST_SUITE(road_cli)

BOOST_AUTO_TEST_CASE(the_paper_example_writes_hdf5_and_csv) {
  const fs::path d = temp_dir();
  // The shipped example as it is (1,400 m at 0.01 m, 6.3e-4 to 20 cycles/m).
  const std::string example = std::string(WVBI_SOURCE_DIR) + "/examples/road/paper_class_a.yaml";
  const auto r = run("road " + example + " -o " + (d / "road.h5").string() + " --csv " +
                     (d / "road.csv").string());
  BOOST_TEST_MESSAGE(r.out);
  BOOST_TEST_REQUIRE(r.status == 0);
  BOOST_TEST(r.out.find("line 1 (y = 1.83 m): rms") != std::string::npos);
  const auto f = wvbi::road::read_road_file((d / "road.h5").string());
  BOOST_TEST(f.profile.samples() == 140001);
  BOOST_TEST(f.profile.x0_m == -50.0);
  BOOST_TEST(f.seed == 2024u);
  BOOST_TEST(f.config.iso_class == "A");
  BOOST_TEST(fs::file_size(d / "road.csv") > 140001u * 40u);
  BOOST_TEST(!fs::exists(d / "road.h5.partial"));
  const auto h = run("road --help");
  BOOST_TEST(h.out.find("Example") != std::string::npos);
  fs::remove_all(d);
}

BOOST_AUTO_TEST_CASE(bad_config_fails_with_file_line_col) {
  const fs::path d = temp_dir();
  write_text(d / "bad.yaml",
             "road:\n  class: A\n  deck_x_m: [0, 100]\n  approach_m: [5, 5]\n"
             "  wheel_lines: {half_spacing_m: 1.1}\n  dn_cpm: 0.001\n  seed: 1\n  slpoe: true\n");
  const auto r = run("road " + (d / "bad.yaml").string() + " -o " + (d / "x.h5").string());
  BOOST_TEST_MESSAGE(r.out);
  BOOST_TEST(r.status == 1);
  BOOST_TEST(r.out.find("bad.yaml:8:3: error") != std::string::npos);
  BOOST_TEST(r.out.find("did you mean 'slope'") != std::string::npos);
  BOOST_TEST(!fs::exists(d / "x.h5"));
  write_text(d / "noseed.yaml",
             "class: A\ndeck_x_m: [0, 100]\napproach_m: [5, 5]\n"
             "wheel_lines: {half_spacing_m: 1.1}\ndn_cpm: 0.001\n");
  const auto s = run("road " + (d / "noseed.yaml").string() + " -o " + (d / "x.h5").string());
  BOOST_TEST(s.status == 1);
  BOOST_TEST(s.out.find("no seed") != std::string::npos);
  const auto t = run("-q road " + (d / "noseed.yaml").string() + " -o " + (d / "x.h5").string() +
                     " --seed 5");
  BOOST_TEST(t.status == 0);
  fs::remove_all(d);
}

BOOST_AUTO_TEST_CASE(pipeline_road_step_per_record) {
  const fs::path d = temp_dir();
  write_text(d / "p.yaml",
             "pipeline: roads\nseed: 77\nmatrix:\n  record: {range: [0, 1]}\nsteps:\n"
             "  road:\n    kind: road\n    class: B\n    deck_x_m: [0, 200]\n"
             "    approach_m: [20, 20]\n    dn_cpm: 0.001\n    dx_m: 0.02\n"
             "    wheel_lines: {half_spacing_m: 1.0}\n    record: $record\n");
  const auto v = run("validate " + (d / "p.yaml").string());
  BOOST_TEST_MESSAGE(v.out);
  BOOST_TEST_REQUIRE(v.status == 0);
  const auto r = run("-q run " + (d / "p.yaml").string());
  BOOST_TEST_MESSAGE(r.out);
  BOOST_TEST_REQUIRE(r.status == 0);
  // Two records: two different road files, each with the pipeline's seed.
  std::vector<fs::path> outs;
  for (const auto& e : fs::recursive_directory_iterator(d / ".wvbi"))
    if (e.path().extension() == ".h5") outs.push_back(e.path());
  BOOST_TEST_REQUIRE(outs.size() == 2u);
  const auto a = wvbi::road::read_road_file(outs[0].string());
  const auto b = wvbi::road::read_road_file(outs[1].string());
  BOOST_TEST(a.seed == 77u);
  BOOST_TEST(a.config.record != b.config.record);
  BOOST_TEST(a.profile.r[0] != b.profile.r[0]);
  // The same record from `wvbi road` with the same seed is the same profile.
  const auto& rec0 = a.config.record == 0 ? a : b;
  write_text(d / "one.yaml",
             "class: B\ndeck_x_m: [0, 200]\napproach_m: [20, 20]\ndn_cpm: 0.001\ndx_m: 0.02\n"
             "wheel_lines: {half_spacing_m: 1.0}\nrecord: 0\n");
  const auto s = run("-q road " + (d / "one.yaml").string() + " -o " + (d / "one.h5").string() +
                     " --seed 77");
  BOOST_TEST_REQUIRE(s.status == 0);
  const auto one = wvbi::road::read_road_file((d / "one.h5").string());
  BOOST_TEST(one.profile.r[1] == rec0.profile.r[1]);
  fs::remove_all(d);
}

BOOST_AUTO_TEST_SUITE_END()
