// road.h5 written and read back, the schema-version check, the CSV, and located config errors.
#include <unistd.h>

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "meshio/h5io.hpp"
#include "road_test_util.hpp"
#include "wvbi/road/road_config.hpp"
#include "wvbi/road/road_h5.hpp"

namespace fs = std::filesystem;
using namespace wvbi::road;
using wvbi::Diagnostics;

namespace {
fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("wvbi_road_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// All error messages of parsing `text` as the road block of file "road.yaml".
std::string errors_of(const std::string& text) {
  Diagnostics diag;
  const YAML::Node n = YAML::Load(text);
  parse_road_config(n, "road.yaml", diag);
  std::string out;
  for (const auto& d : diag.all()) out += d.str() + "\n";
  return out;
}

const std::string kGood =
    "class: A\n"
    "deck_x_m: [0, 100]\n"
    "approach_m: [10, 20]\n"
    "wheel_lines: {half_spacing_m: 1.1, centre_y_m: 0.73}\n"
    "dn_cpm: 0.001\n"
    "seed: 3\n";
}  // namespace

BOOST_AUTO_TEST_SUITE(road_io)

BOOST_AUTO_TEST_CASE(good_config_parses_with_documented_defaults) {
  Diagnostics diag;
  const RoadConfig c = parse_road_config(YAML::Load(kGood), "road.yaml", diag);
  BOOST_TEST(!diag.has_errors());
  BOOST_TEST(c.gd_n0_m3 == 16e-6);
  BOOST_TEST(c.n_min_cpm == 6.3e-4);
  BOOST_TEST(c.n_max_cpm == 20.0);
  BOOST_TEST(c.dx_m == 0.01);
  BOOST_TEST(c.waviness == 2.0);
  BOOST_TEST(c.x_first_m() == -10.0);
  BOOST_TEST(c.samples() == 13001);
  BOOST_TEST(c.fft_length() == 100000);
  BOOST_TEST(c.bins() == 20000);  // 6.3e-4 + 19999e-3 <= 20
  BOOST_TEST(c.has_seed);
  // Canonical YAML parses back to the same configuration.
  Diagnostics d2;
  const RoadConfig back = parse_road_config(canonical_yaml(c), "canon", d2);
  BOOST_TEST(!d2.has_errors());
  BOOST_TEST(YAML::Dump(canonical_yaml(back)) == YAML::Dump(canonical_yaml(c)));
}

BOOST_AUTO_TEST_CASE(bad_configs_are_located_errors) {
  const std::string typo = errors_of(kGood + "wavines: 2\n");
  BOOST_TEST_MESSAGE(typo);
  BOOST_TEST(typo.find("road.yaml:7:1: error") != std::string::npos);
  BOOST_TEST(typo.find("waviness") != std::string::npos);  // did you mean
  const std::string both = errors_of(kGood + "gd_n0_m3: 1e-6\n");
  BOOST_TEST(both.find("not both") != std::string::npos);
  BOOST_TEST(errors_of("deck_x_m: [0, 1]\napproach_m: [0, 0]\nwheel_lines: {half_spacing_m: 1}\n")
                 .find("ISO 8608 class") != std::string::npos);
  const std::string cls = errors_of("class: J\n" + kGood.substr(9));
  BOOST_TEST(cls.find("road.yaml:1:8: error") != std::string::npos);
  const std::string deck = errors_of("class: A\ndeck_x_m: [100, 0]\napproach_m: [0, 0]\n"
                                     "wheel_lines: {half_spacing_m: 1}\n");
  BOOST_TEST(deck.find("road.yaml:2:11: error") != std::string::npos);
  BOOST_TEST(errors_of(kGood + "dx_m: 0.03\n").find("Nyquist") != std::string::npos);
  BOOST_TEST(errors_of(kGood + "dx_m: 0.013\n").find("whole number") != std::string::npos);
  const std::string longp = errors_of(kGood + "n_min_cpm: 0.01\n");  // dn = 1e-3: 1000 m record
  BOOST_TEST(longp.empty());
  BOOST_TEST(errors_of("class: A\ndeck_x_m: [0, 990]\napproach_m: [10, 10]\ndn_cpm: 0.001\n"
                       "wheel_lines: {half_spacing_m: 1}\n")
                 .find("repeats itself") != std::string::npos);
  BOOST_TEST(errors_of(kGood + "waviness: 0\n").find("out of range") != std::string::npos);
  const std::string wl = errors_of("class: A\ndeck_x_m: [0, 1]\napproach_m: [0, 0]\n"
                                   "wheel_lines: {half_spacing: 1, correlation: isotropc}\n");
  BOOST_TEST_MESSAGE(wl);
  BOOST_TEST(wl.find("half_spacing_m") != std::string::npos);
  BOOST_TEST(wl.find("isotropic") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(hdf5_round_trip_and_schema_version) {
  const fs::path d = temp_dir();
  const RoadConfig c = test::small_config();
  const RoadProfile p = generate_road(c, 9, 2);
  const std::string path = (d / "road.h5").string();
  write_road_file(path, p, c, 9, {"test", "abc", {}});
  BOOST_TEST(!fs::exists(path + ".tmp-road"));
  const RoadFile f = read_road_file(path);
  BOOST_TEST(f.seed == 9u);
  BOOST_TEST(f.profile.r[0] == p.r[0]);
  BOOST_TEST(f.profile.r[1] == p.r[1]);
  BOOST_TEST(f.profile.slope[1] == p.slope[1]);
  BOOST_TEST(f.profile.x0_m == p.x0_m);
  BOOST_TEST(f.profile.dx_m == p.dx_m);
  BOOST_TEST(f.profile.y_m[0] == -1.1);
  BOOST_TEST(f.profile.deck_x_end_m == 60.0);
  BOOST_TEST(f.config.bins() == c.bins());
  BOOST_TEST(f.profile.elevation(1, 12.345) == p.elevation(1, 12.345));
  // Identical inputs, identical bytes.
  const std::string again = (d / "again.h5").string();
  write_road_file(again, p, c, 9, {"test", "abc", {}});
  std::ifstream a(path, std::ios::binary), b(again, std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(a)), {}),
      sb((std::istreambuf_iterator<char>(b)), {});
  BOOST_TEST((sa == sb));

  {  // A file of another schema version is refused with a clear message.
    const auto lock = wvbi::h5::lock();
    H5::H5File h(again, H5F_ACC_RDWR);
    H5::Group root = h.openGroup("/");
    wvbi::h5::set_attr(root, "schema_version", std::int64_t{99});
  }
  try {
    read_road_file(again);
    BOOST_FAIL("a version-99 file was read");
  } catch (const std::runtime_error& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("schema version 99") != std::string::npos);
  }
  {  // ... and a file that is not a road file at all.
    const auto lock = wvbi::h5::lock();
    H5::H5File h = wvbi::h5::create_file((d / "other.h5").string());
  }
  BOOST_CHECK_THROW(read_road_file((d / "other.h5").string()), std::runtime_error);

  RoadProfile bad = p;
  bad.r[1][3] = std::nan("");
  BOOST_CHECK_THROW(write_road_file((d / "bad.h5").string(), bad, c, 9, {}), std::runtime_error);
  BOOST_TEST(!fs::exists(d / "bad.h5"));

  write_road_csv((d / "road.csv").string(), p);
  std::ifstream csv(d / "road.csv");
  std::string header, cols, first;
  std::getline(csv, header);
  std::getline(csv, cols);
  std::getline(csv, first);
  BOOST_TEST(cols == "x_m,r0_m,r1_m,slope0,slope1");
  BOOST_TEST(first.rfind("-5,", 0) == 0u);
  fs::remove_all(d);
}

BOOST_AUTO_TEST_SUITE_END()
