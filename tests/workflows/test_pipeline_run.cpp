// Planning and running pipelines in-process with the test `echo` stage: caching, reasons,
// lock file, --locked, determinism across worker counts, failures and --keep-going.
#include <boost/test/unit_test.hpp>

#include <memory>
#include <set>
#include <sstream>

#include "echo_journal.hpp"
#include "pipeline_fixture.hpp"
#include "workflows/pipeline/canonical.hpp"
#include "workflows/pipeline/executor.hpp"
#include "workflows/pipeline/run.hpp"

using namespace wvbi;
using namespace wvbi::workflows::pipeline;
using wvbi::test::Scratch;
using wvbi::test::slurp;

namespace {

const char* kSweep = R"(pipeline: sweep
seed: 2021
store: STORE
matrix:
  beta_deg: {range: [20, 60, 20]}
  record: [0, 1]
steps:
  bridge: {kind: echo, text: deck, file: deck.txt}
  wind: {kind: echo, text: "w-${beta_deg}-${record}", value: $beta_deg, inputs: [{from: bridge}]}
  stats: {kind: echo, text: "s-${beta_deg}", inputs: [{from: bridge}]}
)";

std::filesystem::path write_sweep(const Scratch& s, const std::string& store,
                                  const std::string& name = "p.yaml") {
  std::string text = kSweep;
  text.replace(text.find("STORE"), 5, store);
  s.write("deck.txt", "a deck\n");
  return s.write(name, text);
}

struct Loaded {
  Pipeline p;
  Store store;
  LockFile lock;
  Plan plan;
  explicit Loaded(const std::filesystem::path& f, std::set<std::string> force = {})
      : Loaded(load_pipeline_or_throw(f, test::echo_registry()), std::move(force)) {}
  explicit Loaded(Pipeline loaded, std::set<std::string> force = {})
      : p(std::move(loaded)), store(p.store_dir), lock(read_lock(p.lock_file)),
        plan(make_plan(p, store, lock, force)) {}
};

RunReport run(const Loaded& l, int jobs, bool keep_going = false) {
  ExecOptions opt;
  opt.jobs = jobs;
  opt.keep_going = keep_going;
  opt.progress = false;
  RunReport r = execute_local(l.p, l.plan, l.store, opt);
  update_lock(l.p, l.plan, l.store, l.lock);
  return r;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(pipeline_run)

BOOST_AUTO_TEST_CASE(runs_once_then_everything_is_cached) {
  Scratch s;
  const auto f = write_sweep(s, ".wvbi");
  {
    Loaded l(f);
    BOOST_TEST(l.plan.to_run() == 10u);  // 1 + 6 + 3
    for (const auto& t : l.plan.tasks) BOOST_TEST(reason_name(t.reason) == std::string("new"));
    const RunReport r = run(l, 2);
    BOOST_TEST(r.ok());
    BOOST_TEST(r.count(Outcome::Ran) == 10u);
  }
  Loaded again(f);
  BOOST_TEST(again.plan.to_run() == 0u);
  BOOST_TEST(again.lock.tasks().size() == 10u);
  const YAML::Node& e = again.lock.tasks().at("wind[beta_deg=40,record=1]");
  BOOST_TEST(e["key"].as<std::string>() == again.plan.tasks[again.p.steps[1].tasks[3]].key);
  BOOST_TEST(e["seed"].as<int>() == 2021);
  BOOST_TEST(e["params"]["text"].as<std::string>() == "w-40-1");
  BOOST_TEST(e["output"]["sha256"].as<std::string>().size() == 64u);
  BOOST_TEST(e["wall_time_s"].IsDefined());
  BOOST_TEST(e["tool_version"].IsDefined());
  // The output is verified against its manifest when read.
  const std::string key = e["key"].as<std::string>();
  const auto out = again.store.verified_output(key);
  BOOST_TEST(slurp(out).find("text w-40-1") != std::string::npos);
  std::ofstream(out, std::ios::app) << "tampered";
  BOOST_CHECK_THROW(again.store.verified_output(key), std::runtime_error);
}

BOOST_AUTO_TEST_CASE(dry_run_reasons_follow_what_changed) {
  Scratch s;
  const auto f = write_sweep(s, ".wvbi");
  { Loaded l(f); run(l, 1); }
  // Change one step's parameter, an input file and the code version: each shows its reason.
  std::string text = slurp(f);
  text.replace(text.find("text: \"s-${beta_deg}\""), 21, "text: \"t-${beta_deg}\"");
  std::ofstream(f) << text;
  {
    Loaded l(f);
    BOOST_TEST(l.plan.to_run() == 3u);
    const TaskPlan& tp = l.plan.tasks[l.p.steps[l.p.step_index.at("stats")].tasks[0]];
    BOOST_TEST(reason_name(tp.reason) == std::string("changed parameter"));
    BOOST_TEST(tp.detail == R"(text: "s-20" -> "t-20")");
  }
  s.write("deck.txt", "another deck\n");
  {
    Loaded l(f);
    BOOST_TEST(l.plan.to_run() == 10u);
    BOOST_TEST((l.plan.tasks[0].reason == Reason::ChangedInputs));
    BOOST_TEST(l.plan.tasks[0].detail.find("deck.txt changed") != std::string::npos);
    const TaskPlan& w = l.plan.tasks[l.p.steps[l.p.step_index.at("wind")].tasks[0]];
    BOOST_TEST(w.detail == "upstream step 'bridge' changed");
  }
  s.write("deck.txt", "a deck\n");
  setenv("WVBI_TEST_ECHO_VERSION", "2", 1);
  {
    Loaded l(f);
    BOOST_TEST((l.plan.tasks[0].reason == Reason::ChangedCode));
  }
  unsetenv("WVBI_TEST_ECHO_VERSION");
  Loaded forced(f, {"bridge"});
  BOOST_TEST((forced.plan.tasks[0].reason == Reason::Forced));
  BOOST_TEST(forced.plan.to_run() == 4u);  // bridge forced + the 3 changed stats
}

BOOST_AUTO_TEST_CASE(outputs_are_identical_for_any_number_of_workers) {
  Scratch s;
  const auto f1 = write_sweep(s, "store-j1", "one.yaml");
  const auto f2 = write_sweep(s, "store-j3", "three.yaml");
  Loaded one(f1), three(f2);
  BOOST_TEST(run(one, 1).ok());
  BOOST_TEST(run(three, 3).ok());
  for (std::size_t i = 0; i < one.p.tasks.size(); ++i) {
    BOOST_TEST(one.plan.tasks[i].key == three.plan.tasks[i].key);
    const std::string a = slurp(one.store.verified_output(one.plan.tasks[i].key));
    const std::string b = slurp(three.store.verified_output(three.plan.tasks[i].key));
    BOOST_TEST(a == b, one.p.tasks[i].id);
  }
}

BOOST_AUTO_TEST_CASE(locked_mode_lists_every_difference) {
  Scratch s;
  const auto f = write_sweep(s, ".wvbi");
  { Loaded l(f); run(l, 2); }
  Loaded same(f);
  BOOST_TEST(lock_mismatches(same.p, same.plan, same.lock).empty());
  std::string text = slurp(f);
  text.replace(text.find("seed: 2021"), 10, "seed: 2022");
  std::ofstream(f) << text;
  Loaded changed(f);
  const auto bad = lock_mismatches(changed.p, changed.plan, changed.lock);
  BOOST_TEST(bad.size() == 10u);  // the echo stage uses the seed
  BOOST_TEST(bad[0].find("changed seed") != std::string::npos, bad[0]);
  // Run with seed 2022 (the lock now records it), then go back to 2021: every task is cached in
  // the store again, yet differs from the lock, and the reason is still named (a cached task's
  // plan carries no record, lock_mismatches builds it).
  { Loaded l(f); run(l, 2); }
  text.replace(text.find("seed: 2022"), 10, "seed: 2021");
  std::ofstream(f) << text;
  Loaded back(f);
  BOOST_TEST(back.plan.to_run() == 0u);
  const auto back_bad = lock_mismatches(back.p, back.plan, back.lock);
  BOOST_TEST_REQUIRE(back_bad.size() == 10u);
  BOOST_TEST(back_bad[0].find("changed seed (seed 2022 -> 2021)") != std::string::npos, back_bad[0]);
}

BOOST_AUTO_TEST_CASE(a_failure_stops_dependents_and_keep_going_runs_the_rest) {
  Scratch s;
  const auto f = s.write("p.yaml", R"(pipeline: fails
seed: 1
matrix: {i: [0, 1, 2]}
steps:
  bad: {kind: echo, text: bad, fail: true}
  after: {kind: echo, text: "after-$i", inputs: [{from: bad}]}
  free: {kind: echo, text: "free-$i"}
)");
  {
    Loaded l(f);
    const RunReport r = run(l, 1, /*keep_going=*/true);
    BOOST_TEST(!r.ok());
    BOOST_TEST(r.count(Outcome::Failed) == 1u);
    BOOST_TEST(r.count(Outcome::Skipped) == 3u);
    BOOST_TEST(r.count(Outcome::Ran) == 3u);
    BOOST_TEST(r.tasks[0].error == "echo 'bad' was asked to fail");
    const std::string log = slurp(l.store.log_file(l.plan.tasks[0].key));
    BOOST_TEST(log.find("error: echo 'bad' was asked to fail") != std::string::npos, log);
    BOOST_TEST(!l.store.has(l.plan.tasks[0].key));
  }
  Scratch s2;
  const auto g = s2.write("p.yaml", slurp(f));
  Loaded l(g);
  const RunReport r = run(l, 1, /*keep_going=*/false);
  BOOST_TEST(r.count(Outcome::Failed) == 1u);
  BOOST_TEST(r.count(Outcome::Ran) == 0u);  // stopped at the first failure (task order)
  BOOST_TEST(r.count(Outcome::NotRun) == 3u);
}

BOOST_AUTO_TEST_CASE(force_reruns_one_step_and_gc_keeps_only_referenced_entries) {
  Scratch s;
  const auto f = write_sweep(s, ".wvbi");
  { Loaded l(f); run(l, 2); }
  {
    Loaded forced(f, {"stats"});
    const RunReport r = run(forced, 2);
    BOOST_TEST(r.count(Outcome::Ran) == 3u);     // the forced step only
    BOOST_TEST(r.count(Outcome::Cached) == 7u);  // its dependents' keys did not change
    BOOST_TEST(forced.store.keys().size() == 10u);
  }
  // Change a parameter and run: the old entries stay until gc, and the lock still names them
  // until it is rewritten by that run.
  std::string text = slurp(f);
  text.replace(text.find("text: \"s-${beta_deg}\""), 21, "text: \"u-${beta_deg}\"");
  std::ofstream(f) << text;
  { Loaded l(f); run(l, 2); }
  Loaded now(f);
  BOOST_TEST(now.store.keys().size() == 13u);
  // --force left no staging directory behind
  BOOST_TEST(std::filesystem::is_empty(now.store.root() / "tmp"));
  BOOST_TEST(collect_garbage(f, /*dry_run=*/false, test::echo_registry()) == 0);
  BOOST_TEST(now.store.keys().size() == 10u);
  for (const auto& t : now.plan.tasks) BOOST_TEST(now.store.has(t.key));
}

BOOST_AUTO_TEST_CASE(fan_in_gathers_every_record) {
  Scratch s;
  const auto f = s.write("p.yaml", R"(pipeline: fan
seed: 3
matrix: {beta_deg: [30, 60], record: [0, 1, 2]}
steps:
  wind: {kind: echo, text: "w-${beta_deg}-${record}"}
  risk: {kind: echo, text: "risk-$beta_deg", inputs: [{from: wind, over: record}]}
  total: {kind: echo, text: all, inputs: [{from: wind, over: [beta_deg, record]}, {from: risk, over: beta_deg}]}
)");
  Loaded l(f);
  const auto& risk = l.p.steps[l.p.step_index.at("risk")];
  const auto& total = l.p.steps[l.p.step_index.at("total")];
  BOOST_TEST(risk.tasks.size() == 2u);  // once per angle: the records are gathered
  BOOST_TEST(total.tasks.size() == 1u);
  const Task& r60 = l.p.tasks[risk.tasks[1]];
  BOOST_TEST(r60.id == "risk[beta_deg=60]");
  BOOST_TEST_REQUIRE(r60.input_sets.at("wind").size() == 3u);
  BOOST_TEST(l.p.tasks[r60.input_sets.at("wind")[2]].id == "wind[beta_deg=60,record=2]");
  BOOST_TEST(l.p.tasks[total.tasks[0]].input_sets.at("wind").size() == 6u);
  BOOST_TEST(run(l, 2).ok());
  const std::string out = slurp(l.store.verified_output(l.plan.tasks[risk.tasks[1]].key));
  std::size_t gathered = 0;
  for (std::size_t pos = 0; (pos = out.find("gathered wind", pos)) != std::string::npos; ++pos)
    ++gathered;
  BOOST_TEST(gathered == 3u, out);

  const auto bad = s.write("bad.yaml", R"(pipeline: fan
seed: 3
matrix: {beta_deg: [30, 60], record: [0, 1, 2]}
steps:
  base: {kind: echo, text: base}
  wind: {kind: echo, text: "w-${beta_deg}-${record}"}
  a: {kind: echo, text: a, inputs: [{from: wind, over: recrd}]}
  b: {kind: echo, text: b, inputs: [{from: base, over: record}]}
  c: {kind: echo, text: "c-$record", inputs: [{from: wind, over: record}]}
)");
  Diagnostics d;
  load_pipeline(bad, test::echo_registry(), d);
  std::string m;
  for (const auto& x : d.all()) m += x.str() + "\n";
  BOOST_TEST_MESSAGE(m);
  BOOST_TEST(m.find("over: 'recrd' is not a matrix variable (did you mean 'record'?)") != std::string::npos);
  BOOST_TEST(m.find("over: step 'base' does not vary over 'record'") != std::string::npos);
  BOOST_TEST(m.find("step 'c' uses $record and gathers step 'wind' over it") != std::string::npos);
}

// Two tasks of one run with the same key (the same work under another step name) are computed
// once, whether the twin would start after the first finished (-j 1) or beside it (-j 2), and
// also when forced; the twin's dependents read the first's entry.
BOOST_AUTO_TEST_CASE(tasks_with_the_same_key_are_computed_once) {
  const char* text = R"(pipeline: twins
seed: 1
matrix: {record: [0, 1]}
steps:
  wind: {kind: echo, text: "w-$record", sleep_s: 0.05}
  sample: {kind: echo, text: w-0, sleep_s: 0.05}
  copy: {kind: echo, text: w-1, sleep_s: 0.05}
  use: {kind: echo, text: use, inputs: [{from: sample}]}
)";
  for (int jobs : {1, 2}) {
    Scratch s;
    const auto journal = s.dir / "journal";
    setenv("WVBI_TEST_JOURNAL", journal.c_str(), 1);
    const auto f = s.write("p.yaml", text);
    Loaded l(f);
    BOOST_TEST(l.plan.tasks[2].key == l.plan.tasks[0].key);  // sample = wind[record=0]
    BOOST_TEST(l.plan.tasks[3].key == l.plan.tasks[1].key);  // copy = wind[record=1]
    BOOST_TEST(l.plan.to_run() == 5u);
    const RunReport r = run(l, jobs);
    BOOST_TEST(r.ok());
    BOOST_TEST(r.count(Outcome::Ran) == 3u, "jobs " << jobs);     // wind x 2, use
    BOOST_TEST(r.count(Outcome::Cached) == 2u, "jobs " << jobs);  // sample, copy
    BOOST_TEST((r.tasks[2].status == Outcome::Cached));
    const auto ran = test::journal_lines(journal);
    BOOST_TEST(ran.count("w-0") == 1u, "jobs " << jobs);
    BOOST_TEST(ran.count("w-1") == 1u, "jobs " << jobs);
    BOOST_TEST(ran.count("use") == 1u);
    Loaded again(f);
    BOOST_TEST(again.plan.to_run() == 0u);
    BOOST_TEST(again.lock.tasks().size() == 5u);  // the twins have their own lock entries
    BOOST_TEST(again.lock.tasks().at("sample")["step"].as<std::string>() == "sample");
    // Forced: the first twin runs again, its twin still reuses it.
    std::filesystem::remove(journal);
    Loaded forced(f, {"wind", "sample"});
    const RunReport fr = run(forced, jobs);
    BOOST_TEST(fr.ok());
    BOOST_TEST(fr.count(Outcome::Ran) == 2u, "jobs " << jobs);  // wind x 2
    const auto reran = test::journal_lines(journal);
    BOOST_TEST(reran.count("w-0") == 1u, "jobs " << jobs);
    BOOST_TEST(reran.count("w-1") == 1u, "jobs " << jobs);
    unsetenv("WVBI_TEST_JOURNAL");
  }
}

// make_plan writes each key's canonical text directly (no YAML node per task); it must be
// byte-identical to the canonical text of the YAML mapping that keys were first defined by, or
// every existing store would silently be invalidated. Oracle: that mapping, built from the
// task's record, through canonical_text.
BOOST_AUTO_TEST_CASE(task_keys_are_the_canonical_yaml_mapping) {
  Scratch s;
  const auto f = s.write("p.yaml", R"(pipeline: keys
seed: 9007199254740991
matrix: {beta_deg: [30, 60.0], record: [0, 1]}
steps:
  deck: {kind: echo, text: "1e5", value: 0.1, file: deck.txt}
  wind: {kind: echo, text: "w-${beta_deg}-${record}", value: $beta_deg, inputs: [{from: deck}]}
  risk: {kind: echo, text: "null", inputs: [{from: wind, over: record}, {from: deck}]}
  field:
    kind: wind
    points: [[0, 10], [20.5, 12]]
    beta_deg: $beta_deg
    record: $record
    profile: {model: log, z0_m: 0.05, reference_speed_mps: 20, reference_height_m: lowest}
    dt_s: 0.25
    duration_s: 16
)");
  s.write("deck.txt", "a deck\n");
  static StageRegistry stages = [] {
    StageRegistry r = StageRegistry::extending(StageRegistry::builtin());
    r.add(test::make_echo_stage());
    return r;
  }();
  const auto load = [&] {
    auto l = std::make_unique<Loaded>(load_pipeline_or_throw(f, stages));
    return l;
  };
  auto lp = load();
  Loaded& l = *lp;
  BOOST_TEST_REQUIRE(l.p.tasks.size() == 11u);  // 1 + 4 + 2 (gathered over record) + 4
  for (std::size_t i = 0; i < l.p.tasks.size(); ++i) {
    const YAML::Node rec = task_record(l.p, l.plan, i);
    YAML::Node keyed(YAML::NodeType::Map);
    keyed["kind"] = rec["kind"];
    keyed["code_version"] = rec["code_version"];
    keyed["params"] = rec["params"];
    if (rec["seed"]) keyed["seed"] = rec["seed"];
    YAML::Node hashes(YAML::NodeType::Sequence);
    for (const auto& e : rec["input_files"]) hashes.push_back(e["sha256"]);
    keyed["input_files"] = hashes;
    keyed["inputs"] = rec["inputs"];
    BOOST_TEST(l.plan.tasks[i].key == sha256_hex(canonical_text(keyed)), l.p.tasks[i].id);
    BOOST_TEST(rec["key"].as<std::string>() == l.plan.tasks[i].key);
  }
  // A first plan builds every record (the tasks run); a no-op plan builds none.
  for (const auto& tp : l.plan.tasks) BOOST_TEST(tp.record.IsMap());
  BOOST_TEST_REQUIRE(run(l, 2).ok());
  const auto again = load();
  BOOST_TEST(again->plan.to_run() == 0u);
  for (const auto& tp : again->plan.tasks) BOOST_TEST(tp.record.IsNull());
}

BOOST_AUTO_TEST_SUITE_END()
