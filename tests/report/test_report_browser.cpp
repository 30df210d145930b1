// The report as a user gets it: a small study (examples/report/small-study.yaml) through the real
// `wvbi run`, then the page opened offline in headless Chromium. Chromium's DOM must hold every
// expected figure as an <svg> that was laid out with drawn data paths, the page must carry no
// script and fetch nothing, and a screenshot must not be blank (decoded with /usr/bin/python3's
// zlib). Skipped with a message where Chromium or gnuplot is missing.
#include <unistd.h>

#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "external_tools.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using wvbi::test::shell;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Scratch {
  fs::path dir;
  Scratch() {
    dir = fs::temp_directory_path() / ("wvbi-report-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

// Chromium headless, offline: every host name resolves to nothing, a private profile.
std::string chromium(const Scratch& s, const std::string& args) {
  return "timeout 240 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
         "--user-data-dir=" + (s.dir / "profile").string() +
         " --host-resolver-rules=\"MAP * ~NOTFOUND\" " + args;
}

fs::path find_output(const fs::path& store, const std::string& name) {
  for (const auto& e : fs::recursive_directory_iterator(store))
    if (e.is_regular_file() && e.path().filename() == name) return e.path();
  return {};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(report_browser)

BOOST_AUTO_TEST_CASE(small_study_page_renders_every_figure_offline,
                     *boost::unit_test::precondition(wvbi::test::needs_tools({"chromium"}, "chromium")) *
                         boost::unit_test::precondition(wvbi::test::needs_tools({"gnuplot"}, "gnuplot-nox"))) {
  Scratch s;
  for (const char* d : {"pipeline", "deck", "report"})
    fs::copy(fs::path(WVBI_SOURCE_DIR) / "examples" / d, s.dir / d, fs::copy_options::recursive);
  const fs::path pipeline = s.dir / "report" / "small-study.yaml";
  const auto run = shell(std::string(WVBI_EXE) + " -q run " + pipeline.string() + " -j 2");
  BOOST_TEST_REQUIRE(run.status == 0, run.out);
  const fs::path page = find_output(s.dir / "report" / ".wvbi", "output.html");
  BOOST_TEST_REQUIRE(!page.empty(), "no output.html in the store");
  const std::string html = slurp(page);
  BOOST_TEST_MESSAGE("report page: " << html.size() << " bytes");
  // Self-contained: no script, nothing loaded (the only URLs are the SVG namespace names).
  BOOST_TEST(html.find("<script") == std::string::npos);
  const std::string without_ns = std::regex_replace(html, std::regex("xmlns(:xlink)?=\"http://www.w3.org/[0-9]+/(svg|xlink)\""), "");
  BOOST_TEST(without_ns.find("http") == std::string::npos);
  // The parameters and the provenance of every step are tabled.
  for (const char* text : {"Parameters of every step", "Provenance", "sample_crossing", "truck", "road",
                           "response", "risk", "wvbi-risk-aggregate", "task key", "speed_kmh", "beta_deg",
                           "Critical wind incidence angles found", "The paper finds 40 to 70 deg"})
    BOOST_TEST(html.find(text) != std::string::npos, text);

  // Chromium's DOM of the page, inspected from a test-only frame (the page has no script).
  std::string probe = slurp(fs::path(WVBI_SOURCE_DIR) / "tests" / "report" / "probe.html.in");
  probe.replace(probe.find("@REPORT@"), 8, "file://" + page.string());
  std::ofstream(s.dir / "probe.html") << probe;
  const auto dom = shell(chromium(s, "--allow-file-access-from-files --virtual-time-budget=20000 --dump-dom file://" +
                                         (s.dir / "probe.html").string()) + " 2>/dev/null");
  BOOST_TEST_REQUIRE(dom.out.find("DONE") != std::string::npos, dom.out);
  BOOST_TEST(dom.out.find("SCRIPTS 0") != std::string::npos);
  BOOST_TEST(dom.out.find("EXTERNAL 0") != std::string::npos);
  const std::regex fig("FIGURE ([a-z-]+) svg ([01]) width ([0-9]+) height ([0-9]+) paths ([0-9]+) drawn ([0-9]+)");
  std::map<std::string, int> drawn;
  for (auto it = std::sregex_iterator(dom.out.begin(), dom.out.end(), fig); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    BOOST_TEST_MESSAGE(m.str());
    BOOST_TEST(m[2] == "1", m.str());
    BOOST_TEST(std::stoi(m[3]) > 300, m.str());
    BOOST_TEST(std::stoi(m[4]) > 150, m.str());
    drawn[m[1]] = std::stoi(m[6]);
  }
  // Every figure of the page, each with its data drawn: at least as many drawn paths as the
  // figure has series, plus the axes' frame and grid.
  const std::map<std::string, int> expected = {
      {"fig-risk-beta", 6},
      {"fig-crossing-psi", 1}, {"fig-crossing-ur", 1},        {"fig-crossing-fy", 6},
      {"fig-crossing-fz", 4},  {"fig-crossing-eta", 3},       {"fig-deck-peak-lateral", 2},
      {"fig-deck-peak-vertical", 2}, {"fig-wind-spectra", 6}, {"fig-wind-coherence", 4}};
  for (const auto& [id, series] : expected) {
    BOOST_TEST(drawn.count(id), id << " is not in the rendered page");
    if (drawn.count(id)) BOOST_TEST(drawn[id] >= series + 1, id << ": " << drawn[id] << " drawn paths");
  }
  BOOST_TEST(drawn.size() == expected.size());

  // A screenshot is not blank: many colours (lines, bands, text), a real share of ink.
  const fs::path shot = s.dir / "shot.png";
  const auto sc = shell(chromium(s, "--window-size=1000,3000 --screenshot=" + shot.string() + " file://" +
                                        page.string()) + " 2>/dev/null");
  BOOST_TEST_REQUIRE(fs::exists(shot), sc.out);
  const auto st = shell("/usr/bin/python3 " + (fs::path(WVBI_SOURCE_DIR) / "tests/report/png_stats.py").string() +
                        " " + shot.string());
  BOOST_TEST_REQUIRE(st.status == 0, st.out);
  std::istringstream in(st.out);
  int w = 0, h = 0, colours = 0;
  double ink = 0;
  in >> w >> h >> colours >> ink;
  BOOST_TEST_MESSAGE("screenshot " << w << " x " << h << ": " << colours << " distinct colours, "
                                   << ink * 100 << " % non-white pixels");
  BOOST_TEST(w == 1000);
  BOOST_TEST(colours > 50);
  BOOST_TEST(ink > 0.02);
}

// `wvbi report` alone, on the same outputs (--input STEP=FILE), and its errors: a wind node that
// is not in the field, a vehicle that is not in the run, each named with its file.
BOOST_AUTO_TEST_CASE(stand_alone_run_and_its_errors,
                     *boost::unit_test::precondition(wvbi::test::needs_tools({"gnuplot"}, "gnuplot-nox"))) {
  Scratch s;
  for (const char* d : {"pipeline", "deck", "report"})
    fs::copy(fs::path(WVBI_SOURCE_DIR) / "examples" / d, s.dir / d, fs::copy_options::recursive);
  const fs::path pipeline = s.dir / "report" / "small-study.yaml";
  const auto run = shell(std::string(WVBI_EXE) + " -q run " + pipeline.string() + " -j 2");
  BOOST_TEST_REQUIRE(run.status == 0, run.out);
  const YAML::Node lock = YAML::LoadFile((s.dir / "report" / "small-study.lock").string());
  auto output = [&](const std::string& task) {
    const std::string key = lock["tasks"][task]["key"].as<std::string>();
    return (s.dir / "report" / ".wvbi" / "objects" / key.substr(0, 2) / key / "output.h5").string();
  };
  const std::string inputs = " --input bridge=" + output("bridge") + " --input w=" + output("sample_wind") +
                             " --input run=" + output("sample_crossing");
  std::ofstream(s.dir / "alone.yaml") << "report:\n  title: alone\n  modal: {from: bridge}\n  wind: {from: w}\n"
                                         "  vbi: {from: run}\n";
  const fs::path page = s.dir / "alone.html";
  const auto ok = shell(std::string(WVBI_EXE) + " report " + (s.dir / "alone.yaml").string() + " -o " +
                        page.string() + inputs);
  BOOST_TEST_REQUIRE(ok.status == 0, ok.out);
  const std::string html = slurp(page);
  for (const char* id : {"fig-wind-spectra", "fig-wind-coherence", "fig-crossing-eta"})
    BOOST_TEST(html.find(std::string("<figure id=\"") + id + "\">") != std::string::npos, id);
  BOOST_TEST(html.find("(run alone)") != std::string::npos);

  std::ofstream(s.dir / "bad.yaml") << "wind: {from: w}\nspectra: {node: 999999}\n";
  const auto bad = shell(std::string(WVBI_EXE) + " report " + (s.dir / "bad.yaml").string() + " -o " +
                         (s.dir / "bad.html").string() + inputs);
  BOOST_TEST(bad.status != 0);
  BOOST_TEST(bad.out.find("node 999999 is not a point of the wind field") != std::string::npos, bad.out);
  BOOST_TEST(!fs::exists(s.dir / "bad.html"));  // nothing published on failure
  std::ofstream(s.dir / "bad2.yaml") << "vbi: {from: run}\nvehicle: bus\n";
  const auto bad2 = shell(std::string(WVBI_EXE) + " report " + (s.dir / "bad2.yaml").string() + " -o " +
                          (s.dir / "bad2.html").string() + inputs);
  BOOST_TEST(bad2.status != 0);
  BOOST_TEST(bad2.out.find("has no vehicle 'bus'") != std::string::npos, bad2.out);
  std::ofstream(s.dir / "bad3.yaml") << "vbi: {from: run}\nvehicel: bus\n";
  const auto bad3 = shell(std::string(WVBI_EXE) + " report " + (s.dir / "bad3.yaml").string() + " -o " +
                          (s.dir / "bad3.html").string() + inputs);
  BOOST_TEST(bad3.out.find("bad3.yaml:2:1: error:") != std::string::npos, bad3.out);
  BOOST_TEST(bad3.out.find("did you mean 'vehicle'") != std::string::npos, bad3.out);
}

BOOST_AUTO_TEST_SUITE_END()
