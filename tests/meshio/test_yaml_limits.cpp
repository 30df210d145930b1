// Hostile YAML (issue 10): every bound of meshio/yaml_guard.hpp and meshio/input_limits.hpp is
// refused with `file:line:col: error:` saying what is wrong, quickly and without recursion,
// while ordinary files (anchors and merge keys included) still load.
#include <boost/test/unit_test.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "meshio/config_reader.hpp"
#include "meshio/input_limits.hpp"
#include "meshio/yaml_guard.hpp"

using namespace wvbi;
namespace fs = std::filesystem;

namespace {

// The message of the SourceError that loading `text` throws ("" if none).
std::string refusal(const std::string& text) {
  try {
    (void)config::load_yaml_text(text, "hostile.yaml");
  } catch (const SourceError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& hay, const std::string& needle) {
  return hay.find(needle) != std::string::npos;
}

struct TempDir {
  fs::path dir;
  TempDir() {
    std::random_device rd;
    dir = fs::temp_directory_path() / ("wvbi-yaml-limits-" + std::to_string(rd()));
    fs::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(yaml_limits)

BOOST_AUTO_TEST_CASE(ordinary_yaml_with_anchors_merge_keys_and_block_scalars_loads) {
  const std::string text =
      "defaults: &d {dt_s: 0.1, duration_s: 60}\n"
      "steps:\n"
      "  a:\n    base: *d\n    points: [[0, 30], [40, 32]]\n"
      "  b: {kind: wind, note: \"a: b # not a comment\", other: 'it''s'}\n"
      "text: |\n  free text\n      indented deeper: [{\n  with tabs\there\n"
      "list:\n  - - 1\n    - 2\n  - x\n";
  YAML::Node n;
  BOOST_REQUIRE_NO_THROW(n = config::load_yaml_text(text, "ok.yaml"));
  BOOST_TEST(n["steps"]["a"]["base"]["dt_s"].as<double>() == 0.1);
  BOOST_TEST(n["list"][0][1].as<int>() == 2);
}

BOOST_AUTO_TEST_CASE(alias_bomb_is_refused_with_the_bound) {
  // The "billion laughs" of the issue, 9 levels of 9 aliases: 9^9 = 387,420,489 nodes.
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 9; ++k) text += (k ? ", *a" : "*a") + std::to_string(i - 1);
    text += "]\n";
  }
  const std::string why = refusal(text);
  BOOST_TEST_MESSAGE(why);
  BOOST_TEST(has(why, "hostile.yaml:"));
  BOOST_TEST(has(why, "more than 1000000 nodes through its aliases"));
}

BOOST_AUTO_TEST_CASE(deep_nesting_is_refused_before_the_parser_recurses) {
  const std::string flow = "a: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  std::string why = refusal(flow);
  BOOST_TEST_MESSAGE(why);
  BOOST_TEST(has(why, "hostile.yaml:1:"));
  BOOST_TEST(has(why, "nesting deeper than 64 levels"));
  std::string block;
  for (int i = 0; i < 100; ++i) block += std::string(2 * i, ' ') + "k" + std::to_string(i) + ":\n";
  why = refusal(block);
  BOOST_TEST(has(why, "nesting deeper than 64 levels"), why);
  std::string seq = "x:\n";
  for (int i = 0; i < 80; ++i) seq += "- ";
  seq += "1\n";
  why = refusal(seq);
  BOOST_TEST(has(why, "nesting deeper than 64 levels"), why);
  // 30 levels are fine.
  std::string ok;
  for (int i = 0; i < 30; ++i) ok += std::string(2 * i, ' ') + "k" + std::to_string(i) + ":\n";
  BOOST_TEST(refusal(ok) == "");
}

BOOST_AUTO_TEST_CASE(long_keys_and_long_values_are_refused_and_quoted_short) {
  std::string why = refusal(std::string(40000, 'k') + ": 1\n");
  BOOST_TEST_MESSAGE(why);
  BOOST_TEST(has(why, "hostile.yaml:1:1: error: a key of 40000 characters"));
  BOOST_TEST(why.size() < 300u);
  why = refusal("{" + std::string(40000, 'k') + ": 1}\n");  // flow keys too
  BOOST_TEST(has(why, "a key of 40000 characters"), why.substr(0, 200));
  why = refusal("name: " + std::string(2u << 20, 'v') + "\n");
  BOOST_TEST(has(why, "hostile.yaml:1:7: error: a value of 2097152 characters"), why.substr(0, 200));
  BOOST_TEST(why.size() < 300u);
  BOOST_TEST(limits::quote(std::string(50u << 20, 'v')).size() < 100u);
}

BOOST_AUTO_TEST_CASE(duplicate_keys_are_errors_at_the_second) {
  std::string why = refusal("dt_s: 0.1\nseed: 1\ndt_s: 0.2\n");
  BOOST_TEST_MESSAGE(why);
  BOOST_TEST(has(why, "hostile.yaml:3:1: error: duplicate key 'dt_s' (first at line 1)"));
  why = refusal("steps:\n  w:\n    seed: 1\n    kind: wind\n    seed: 2\n");
  BOOST_TEST(has(why, "hostile.yaml:5:5: error: duplicate key 'seed' (first at line 3)"), why);
  why = refusal("a: {x: 1, y: 2, x: 3}\n");
  BOOST_TEST(has(why, "duplicate key 'x'"), why);
}

BOOST_AUTO_TEST_CASE(nul_bytes_and_tab_indentation_say_what_is_wrong) {
  std::string nul = "a: 1\nb: x";
  nul += '\0';
  nul += "y\n";
  std::string why = refusal(nul);
  BOOST_TEST_MESSAGE(why);
  BOOST_TEST(has(why, "hostile.yaml:2:5: error: NUL byte"));
  why = refusal("steps:\n\twind: {kind: wind}\n");
  BOOST_TEST_MESSAGE(why);
  BOOST_TEST(has(why, "hostile.yaml:2:1: error: tab character in the indentation"));
  why = refusal("steps:\n  \twind: {kind: wind}\n");
  BOOST_TEST(has(why, "hostile.yaml:2:3: error: tab character in the indentation"), why);
}

BOOST_AUTO_TEST_CASE(only_regular_files_of_bounded_size_are_read) {
  TempDir t;
  // A FIFO with no writer: refused at once (opening it plainly would block forever).
  const fs::path fifo = t.dir / "fifo.yaml";
  BOOST_TEST_REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  std::string why;
  try {
    (void)config::load_yaml_file(fifo.string());
  } catch (const SourceError& e) {
    why = e.what();
  }
  BOOST_TEST(has(why, "is a FIFO (named pipe): wvbi reads regular files only"), why);
  why.clear();
  try {
    (void)config::load_yaml_file("/dev/zero");
  } catch (const SourceError& e) {
    why = e.what();
  }
  BOOST_TEST(has(why, "/dev/zero: error: the YAML file is a character device"), why);
  why.clear();
  try {
    (void)config::load_yaml_file(t.dir.string());
  } catch (const SourceError& e) {
    why = e.what();
  }
  BOOST_TEST(has(why, "is a directory"), why);
  // Larger than the cap: refused from its size, before reading.
  const fs::path big = t.dir / "big.yaml";
  {
    std::ofstream out(big);
    const std::string line = "# " + std::string(1000, 'c') + "\n";
    for (std::size_t n = 0; n <= limits::config_file_bytes / line.size(); ++n) out << line;
  }
  why.clear();
  try {
    (void)config::load_yaml_file(big.string());
  } catch (const SourceError& e) {
    why = e.what();
  }
  BOOST_TEST_MESSAGE(why);
  BOOST_TEST(has(why, "more than the 16 MiB (16777216 bytes) a YAML file may have"), why);
  // The same cap for files whose size stat cannot tell (/proc reports 0 bytes).
  BOOST_CHECK_THROW((void)meshio::read_input_file("/proc/self/status", 64, "status file"),
                    SourceError);
  BOOST_TEST(meshio::read_input_file("/proc/self/status", 1u << 20, "status file").size() > 64u);
}

BOOST_AUTO_TEST_CASE(whole_numbers_beyond_two_to_the_53_are_refused) {
  Diagnostics d;
  const YAML::Node n = config::load_yaml_text("seed: 9223372036854775807\nok: 42\n", "n.yaml");
  config::ConfigReader r(n, "n.yaml", d);
  BOOST_TEST(r.integer("seed") == 0);
  BOOST_TEST(r.integer("ok") == 42);
  BOOST_TEST_REQUIRE(d.error_count() == 1u);
  BOOST_TEST(has(d.all().front().str(), "beyond ±2^53"), d.all().front().str());
  Diagnostics d2;
  config::ConfigReader r2(config::load_yaml_text("x: .inf\ny: 1e400\nz: .nan\n", "n.yaml"),
                          "n.yaml", d2);
  (void)r2.number("x");
  (void)r2.number("y");
  (void)r2.number("z");
  BOOST_TEST(d2.error_count() == 3u);
}

BOOST_AUTO_TEST_SUITE_END()
