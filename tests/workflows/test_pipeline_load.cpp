// Reading, validating and expanding pipeline files (no task runs here).
#include <boost/test/unit_test.hpp>

#include "pipeline_fixture.hpp"
#include "workflows/pipeline/canonical.hpp"
#include "workflows/pipeline/pipeline.hpp"

using namespace wvbi;
using namespace wvbi::workflows::pipeline;
using wvbi::test::Scratch;

namespace {
std::string all_messages(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d.all()) s += x.str() + "\n";
  return s;
}
bool has(const std::string& hay, const std::string& needle) {
  return hay.find(needle) != std::string::npos;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(pipeline_load)

BOOST_AUTO_TEST_CASE(canonical_text_normalises_numbers_and_sorts_keys) {
  BOOST_TEST(canonical_text(YAML::Load("{b: 1.0, a: [1e0, +1, 0.50]}")) ==
             R"({"a":[1,1,0.5],"b":1})");
  BOOST_TEST(canonical_text(YAML::Load("{a: '1'}")) == R"({"a":"1"})");  // quoted: a string
  BOOST_TEST(canonical_text(YAML::Load("{x: 0.1, y: true, z: ~}")) ==
             R"({"x":0.1,"y":true,"z":null})");
  BOOST_TEST(sha256_hex("abc") ==
             "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

BOOST_AUTO_TEST_CASE(ranges_are_inclusive_with_tolerance) {
  Diagnostics d;
  auto v = expand_range(YAML::Load("[20, 160, 7.78]"), "f", d);
  BOOST_TEST(!d.has_errors());
  BOOST_TEST_REQUIRE(v.size() == 19u);  // the paper's 19 angles
  BOOST_TEST(v.front().Scalar() == "20");
  BOOST_TEST(v.back().Scalar() == "160");
  auto r = expand_range(YAML::Load("[0, 9]"), "f", d);
  BOOST_TEST_REQUIRE(r.size() == 10u);
  BOOST_TEST(r[3].Scalar() == "3");
  auto h = expand_range(YAML::Load("[0, 1, 0.25]"), "f", d);
  BOOST_TEST_REQUIRE(h.size() == 5u);
  BOOST_TEST(h[1].Scalar() == "0.25");
  auto open = expand_range(YAML::Load("[0, 10, 3]"), "f", d);
  BOOST_TEST(open.size() == 4u);  // 0 3 6 9: 10 is not near a grid point
  expand_range(YAML::Load("[0, 10, -1]"), "f", d);
  BOOST_TEST(d.has_errors());
}

BOOST_AUTO_TEST_CASE(matrix_variables_propagate_through_references) {
  Scratch s;
  const auto f = s.write("p.yaml", R"(pipeline: prop
seed: 7
matrix:
  beta_deg: {range: [30, 90, 30]}
  record: [0, 1]
  speed_kmh: [40, 80]
  wind_mps: [15, 25]
  zip: [[speed_kmh, wind_mps]]
steps:
  bridge: {kind: echo, text: deck}
  wind: {kind: echo, text: "w-${beta_deg}-${record}", value: $beta_deg, inputs: [{from: bridge}]}
  run: {kind: echo, text: "r-$speed_kmh-$wind_mps", inputs: [{from: wind}, {from: bridge}]}
)");
  Diagnostics d;
  const Pipeline p = load_pipeline(f, test::echo_registry(), d);
  BOOST_TEST_MESSAGE(all_messages(d));
  BOOST_TEST_REQUIRE(!d.has_errors());
  BOOST_TEST(p.steps.at(p.step_index.at("bridge")).tasks.size() == 1u);
  BOOST_TEST(p.steps.at(p.step_index.at("wind")).tasks.size() == 6u);   // 3 beta x 2 records
  BOOST_TEST(p.steps.at(p.step_index.at("run")).tasks.size() == 12u);   // x 2 zipped pairs
  BOOST_TEST(p.tasks.size() == 19u);
  const Task& w = p.tasks[p.steps[p.step_index.at("wind")].tasks[5]];
  BOOST_TEST(w.id == "wind[beta_deg=90,record=1]");
  BOOST_TEST(w.params["text"].Scalar() == "w-90-1");
  BOOST_TEST(w.params["value"].Scalar() == "90");
  BOOST_TEST(w.params["value"].Tag() != "!");  // whole-value substitution keeps the number
  const Task& r = p.tasks[p.steps[p.step_index.at("run")].tasks.back()];
  BOOST_TEST(r.id == "run[beta_deg=90,record=1,speed_kmh=80,wind_mps=25]");
  BOOST_TEST(p.tasks[r.inputs.at("wind")].id == "wind[beta_deg=90,record=1]");
  BOOST_TEST(p.tasks[r.inputs.at("bridge")].id == "bridge");
  BOOST_TEST(p.store_dir == s.dir / ".wvbi");
  BOOST_TEST(p.lock_file == s.dir / "p.lock");
}

BOOST_AUTO_TEST_CASE(every_error_at_once_with_line_and_column) {
  Scratch s;
  const auto f = s.write("bad.yaml", R"(pipeline: bad
seed: 1
stor: here
matrix:
  beta_deg: [10, 20]
  unused: [1, 2]
steps:
  a: {kind: ecko, text: x}
  b: {kind: echo, text: y, inputs: [{from: nowhere}]}
  c: {kind: echo, text: "$beta_dg", sleep_s: -1, colour: red}
  d: {kind: echo, text: d, inputs: [{from: e}]}
  e: {kind: echo, text: e, inputs: [{from: d}]}
)");
  Diagnostics d;
  load_pipeline(f, test::echo_registry(), d);
  const std::string m = all_messages(d);
  BOOST_TEST_MESSAGE(m);
  const std::string file = f.string();
  BOOST_TEST(has(m, file + ":3:1: error: unknown key 'stor' (did you mean 'store'?)"));
  BOOST_TEST(has(m, file + ":8:13: error: step 'a': unknown kind 'ecko' (did you mean 'echo'?)"));
  BOOST_TEST(has(m, file + ":9:44: error: step 'b': no step named 'nowhere'"));
  BOOST_TEST(has(m, file + ":10:25: error: step 'c': '$beta_dg' is not a matrix variable (did you mean "
                        "'beta_deg'?)"));
  BOOST_TEST(has(m, "steps form a cycle"));
  BOOST_TEST(has(m, file + ":6:3: warning: matrix variable 'unused' is defined but no step uses it"));
}

BOOST_AUTO_TEST_CASE(stage_errors_point_at_the_step_even_for_substituted_values) {
  Scratch s;
  const auto f = s.write("p.yaml", R"(pipeline: marks
seed: 1
matrix:
  delay: [fast, 2]
steps:
  a: {kind: echo, text: a, sleep_s: $delay, colour: red}
)");
  Diagnostics d;
  load_pipeline(f, test::echo_registry(), d);
  const std::string m = all_messages(d);
  BOOST_TEST_MESSAGE(m);
  BOOST_TEST(d.error_count() == 2u);  // 'fast' once, 'colour' once (not once per task)
  BOOST_TEST(has(m, f.string() + ":6:37: error: step: 'sleep_s': expected a number, got 'fast'"));
  BOOST_TEST(has(m, f.string() + ":6:45: error: step: unknown key 'colour'"));
}

BOOST_AUTO_TEST_CASE(includes_and_defaults) {
  Scratch s;
  s.write("shared/common.yaml", R"(defaults:
  echo: {sleep_s: 0, value: 3}
steps:
  base: {kind: echo, text: base}
)");
  const auto f = s.write("p.yaml", R"(pipeline: inc
seed: 1
include: [shared/common.yaml]
defaults:
  echo: {value: 5}
steps:
  top: {kind: echo, text: top, inputs: [{from: base}]}
  own: {kind: echo, text: own, value: 9}
)");
  Diagnostics d;
  const Pipeline p = load_pipeline(f, test::echo_registry(), d);
  BOOST_TEST_MESSAGE(all_messages(d));
  BOOST_TEST_REQUIRE(!d.has_errors());
  BOOST_TEST(p.steps.size() == 3u);
  auto task = [&](const std::string& step) { return p.tasks[p.steps[p.step_index.at(step)].tasks[0]]; };
  BOOST_TEST(task("top").params["value"].Scalar() == "5");  // the includer's default wins
  BOOST_TEST(task("own").params["value"].Scalar() == "9");  // the step's own value wins
  BOOST_TEST(task("base").params["value"].Scalar() == "5");
}

// Defaults from a fragment are written in the fragment: every diagnostic about them, from the
// engine (references, variables) or from the stage (values, nested unknown keys), names it.
BOOST_AUTO_TEST_CASE(errors_in_fragment_defaults_name_the_fragment) {
  Scratch s;
  const auto frag = s.write("shared/frag.yaml", R"(defaults:
  echo:
    sleep_s: -1
    inputs: [{from: nowhere, colour: red}]
    fail: $nope
)");
  const auto f = s.write("p.yaml", R"(pipeline: frag
seed: 1
include: [shared/frag.yaml]
steps:
  top: {kind: echo, text: top}
)");
  Diagnostics d;
  load_pipeline(f, test::echo_registry(), d);
  const std::string m = all_messages(d);
  BOOST_TEST_MESSAGE(m);
  const std::string fr = frag.string();
  BOOST_TEST(has(m, fr + ":3:14: error: step: 'sleep_s': value -1 out of range: expected >= 0"));
  BOOST_TEST(has(m, fr + ":4:21: error: step 'top': no step named 'nowhere'"));
  BOOST_TEST(has(m, fr + ":4:30: error: step.inputs: unknown key 'colour'"));
  BOOST_TEST(has(m, fr + ":5:11: error: step 'top': '$nope' is not a matrix variable"));
  // None of them is attributed to the step's file.
  for (const char* at : {":3:14:", ":4:21:", ":4:30:", ":5:11:"})
    BOOST_TEST(!has(m, f.string() + at));
}

// A matrix variable defined in a fragment is substituted where it is used: an error about the
// value points at the `$var` text, in whichever file that text is.
BOOST_AUTO_TEST_CASE(matrix_variables_from_fragments_point_at_their_use) {
  Scratch s;
  const auto frag = s.write("frag.yaml", R"(matrix:
  d: [fast, 1]
defaults:
  echo: {value: $d}
)");
  const auto f = s.write("p.yaml", R"(pipeline: m
seed: 1
include: [frag.yaml]
steps:
  a: {kind: echo, text: a, sleep_s: $d}
)");
  Diagnostics d;
  load_pipeline(f, test::echo_registry(), d);
  const std::string m = all_messages(d);
  BOOST_TEST_MESSAGE(m);
  BOOST_TEST(d.error_count() == 2u);
  BOOST_TEST(has(m, frag.string() + ":4:17: error: step: 'value': expected a number, got 'fast'"));
  BOOST_TEST(has(m, f.string() + ":5:37: error: step: 'sleep_s': expected a number, got 'fast'"));
}

// The other way round: a step written in a fragment that takes a default from the main file.
BOOST_AUTO_TEST_CASE(errors_in_main_defaults_of_a_fragment_step_name_the_main_file) {
  Scratch s;
  const auto frag = s.write("frag.yaml", R"(steps:
  a: {kind: echo, text: a}
)");
  const auto f = s.write("p.yaml", R"(pipeline: m
seed: 1
include: [frag.yaml]
defaults:
  echo: {sleep_s: slow}
)");
  Diagnostics d;
  load_pipeline(f, test::echo_registry(), d);
  const std::string m = all_messages(d);
  BOOST_TEST_MESSAGE(m);
  BOOST_TEST(d.error_count() == 1u);
  BOOST_TEST(has(m, f.string() + ":5:19: error: step: 'sleep_s': expected a number, got 'slow'"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_CASE(a_task_count_that_would_wrap_64_bits_is_refused) {
  // 4 axes of 2^16 values: the product is 2^64, which wraps to 0 in a size_t.
  Scratch s;
  const auto f = s.write("p.yaml", R"(pipeline: wrap
seed: 1
matrix:
  a: {range: [1, 65536]}
  b: {range: [1, 65536]}
  c: {range: [1, 65536]}
  d: {range: [1, 65536]}
steps:
  w: {kind: echo, text: "$a-$b-$c-$d"}
)");
  Diagnostics d;
  const Pipeline p = load_pipeline(f, test::echo_registry(), d);
  const std::string m = all_messages(d);
  BOOST_TEST_MESSAGE(m);
  BOOST_TEST(has(m, f.string() + ":9:3: error: step 'w' expands to 1.84e+19 tasks: the pipeline would exceed 1000000 tasks"));
  BOOST_TEST(p.tasks.empty());
}

BOOST_AUTO_TEST_CASE(a_lower_task_limit_is_honoured) {
  Scratch s;
  const auto f = s.write("p.yaml", R"(pipeline: cap
seed: 1
matrix:
  a: {range: [1, 30]}
steps:
  w: {kind: echo, text: "$a"}
)");
  Diagnostics d;
  (void)load_pipeline(f, test::echo_registry(), d, 20);
  const std::string m = all_messages(d);
  BOOST_TEST_MESSAGE(m);
  BOOST_TEST(has(m, "step 'w' expands to 30 tasks: the pipeline would exceed 20 tasks"));
  Diagnostics ok;
  BOOST_TEST(load_pipeline(f, test::echo_registry(), ok).tasks.size() == 30u);
  BOOST_TEST(!ok.has_errors());
}
