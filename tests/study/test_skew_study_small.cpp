// CI's regression check of the whole study (docs/study.md): `wvbi run` of
// examples/skew-study/small.yaml in a fresh store, then `wvbi regress` against the committed
// baseline; the report page of the study holds every figure; a doctored baseline (one figure
// moved beyond its tolerance, one figure that the results do not have) must fail with a table
// naming them.
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iterator>
#include <string>

#include <yaml-cpp/yaml.h>

#include "external_tools.hpp"
#include "run_command.hpp"
#include "wvbi/study/regression.hpp"

namespace fs = std::filesystem;
using namespace wvbi;

namespace {
const fs::path kSource = WVBI_SOURCE_DIR;

// The study's files in a temporary tree beside links to the bridge and aero tables it reads
// (../long-bridge, ../aero), so the relative paths hold and the store is new.
struct StudyCopy {
  fs::path root = fs::temp_directory_path() / ("wvbi_skew_study_" + std::to_string(::getpid()));
  fs::path dir = root / "skew-study";
  StudyCopy() {
    fs::create_directories(dir);
    for (const char* f : {"small.yaml", "study-steps.yaml"})
      fs::copy_file(kSource / "examples/skew-study" / f, dir / f);
    fs::create_directory_symlink(kSource / "examples/long-bridge", root / "long-bridge");
    fs::create_directory_symlink(kSource / "examples/aero", root / "aero");
  }
  ~StudyCopy() { fs::remove_all(root); }
};
}  // namespace

// The study ends with its report page, drawn by gnuplot (installed by scripts/install-deps.sh).
BOOST_AUTO_TEST_CASE(small_study_runs_and_matches_its_baseline,
                     *boost::unit_test::precondition(test::needs_tools({"gnuplot"}, "gnuplot-nox"))) {
  StudyCopy s;
  const std::string pipeline = (s.dir / "small.yaml").string();
  const auto run = test::run_wvbi("-q run " + pipeline + " -j 2");
  BOOST_TEST_MESSAGE(run.out);
  BOOST_TEST_REQUIRE(run.status == 0);

  const fs::path baseline = kSource / "examples/skew-study/small-baseline.yaml";
  const auto reg = test::run_wvbi("regress " + pipeline + " --baseline " + baseline.string() + " --csv " +
                                  (s.root / "results").string());
  BOOST_TEST_MESSAGE(reg.out);
  BOOST_TEST(reg.status == 0);
  BOOST_TEST(reg.out.find("0 failing") != std::string::npos);
  std::ifstream csv(s.root / "results" / "risk_speed_kmh=-64.4.csv");
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  BOOST_TEST(rows == 4);  // header + 45, 90, 135 deg

  // Those twins are computed once in the run (issue 15): their steps ran nothing, each task took
  // the entry of its first copy.
  for (const char* step : {"sample_wind", "sample_road", "wind45", "wind90", "wind135"}) {
    std::istringstream rows(run.out);
    bool found = false;
    for (std::string row; std::getline(rows, row);) {
      std::istringstream f(row);
      std::string name, kind;
      std::size_t tasks = 0, ran = 1, cached = 0;
      if (!(f >> name >> kind >> tasks >> ran >> cached) || name != step) continue;
      found = true;
      BOOST_TEST(ran == 0u, step);
      BOOST_TEST(cached == tasks, step);
    }
    BOOST_TEST(found, step);
  }

  // The report's sample wind and road and the Fig. 14 winds are the study's own tasks written
  // out (same keys); the sample crossing names other steps in its parameters, so its key differs
  // (its figures are in the baseline beside crossing[beta_deg=45,...]). The page holds every
  // figure of the paper's set.
  const YAML::Node lock = YAML::LoadFile((s.dir / "small.lock").string());
  auto key = [&](const std::string& task) {
    const YAML::Node n = lock["tasks"][task]["key"];
    BOOST_TEST_REQUIRE(n.IsDefined(), task << " is not in the lock file");
    return n.as<std::string>();
  };
  BOOST_TEST(key("sample_wind") == key("wind[beta_deg=45,record=0]"));
  BOOST_TEST(key("sample_road") == key("road[record=0]"));
  BOOST_TEST(key("wind135[record=1]") == key("wind[beta_deg=135,record=1]"));
  const std::string page_key = key("page[speed_kmh=-64.4]");
  std::ifstream page_file(s.dir / ".wvbi" / "objects" / page_key.substr(0, 2) / page_key / "output.html");
  const std::string page((std::istreambuf_iterator<char>(page_file)), std::istreambuf_iterator<char>());
  BOOST_TEST_MESSAGE("report page: " << page.size() << " bytes");
  for (const char* id : {"fig-risk-beta", "fig-crossing-psi", "fig-crossing-ur", "fig-crossing-fy", "fig-crossing-fz",
                         "fig-crossing-eta", "fig-deck-peak-lateral", "fig-deck-peak-vertical", "fig-wind-spectra",
                         "fig-wind-coherence"})
    BOOST_TEST(page.find(std::string("<figure id=\"") + id + "\">") != std::string::npos, id);
  BOOST_TEST(page.find("Critical wind incidence angles found") != std::string::npos);
  BOOST_TEST(page.find("<script") == std::string::npos);

  // A doctored baseline: one risk mean moved by 1 %, one figure the results do not have.
  std::vector<study::KeyFigure> figures = study::read_baseline(baseline.string());
  BOOST_TEST_REQUIRE(figures.size() > 10u);
  std::string moved;
  for (auto& f : figures)
    if (f.name.ends_with("[beta_deg=45]/eta_y_mean")) {
      f.value *= 1.01;
      moved = f.name;
    }
  BOOST_TEST_REQUIRE(!moved.empty());
  figures.push_back({"bridge/f999_hz", 1.0, "Hz", 1e-9, 0});
  const fs::path doctored = s.root / "doctored.yaml";
  study::write_baseline(doctored.string(), figures, {});
  const auto bad = test::run_wvbi("regress " + pipeline + " --baseline " + doctored.string());
  BOOST_TEST_MESSAGE(bad.out);
  BOOST_TEST(bad.status == 1);
  BOOST_TEST(bad.out.find(moved) != std::string::npos);
  BOOST_TEST(bad.out.find("DRIFT") != std::string::npos);
  BOOST_TEST(bad.out.find("bridge/f999_hz") != std::string::npos);
  BOOST_TEST(bad.out.find("MISSING") != std::string::npos);
  BOOST_TEST(bad.out.find("REGRESSION") != std::string::npos);
}
