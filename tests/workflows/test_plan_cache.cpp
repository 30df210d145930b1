// The plan cache of no-op runs (plan_cache.hpp): used only while the pipeline's bytes, its
// includes, its input files and the program are unchanged, and never instead of the store's
// checks (a damaged entry or a lost lock file still sends the run down the full path).
#include <boost/test/unit_test.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "echo_journal.hpp"
#include "pipeline_fixture.hpp"
#include "workflows/pipeline/executor.hpp"
#include "workflows/pipeline/plan_cache.hpp"
#include "workflows/pipeline/run.hpp"

using namespace wvbi;
using namespace wvbi::workflows::pipeline;
using wvbi::test::Scratch;
using wvbi::test::journal_lines;
using wvbi::test::slurp;

namespace {

const char* kPipeline = R"(pipeline: cached
seed: 5
include: [frag.yaml]
matrix:
  record: {range: [0, 3]}
steps:
  bridge: {kind: echo, text: deck, file: deck.txt}
  wind: {kind: echo, text: "w-$record", inputs: [{from: bridge}]}
)";
const char* kFragment = "defaults:\n  echo: {value: 1}\n";

int run_quiet(const std::filesystem::path& f) {
  RunRequest req;
  req.pipeline = f;
  req.progress = false;
  return run_pipeline(req, test::echo_registry());
}

struct Setup {
  Scratch s;
  std::filesystem::path file, journal;
  Setup() {
    s.write("deck.txt", "a deck\n");
    s.write("frag.yaml", kFragment);
    file = s.write("p.yaml", kPipeline);
    journal = s.dir / "journal";
    setenv("WVBI_TEST_JOURNAL", journal.c_str(), 1);
  }
  ~Setup() { unsetenv("WVBI_TEST_JOURNAL"); }
  std::optional<CachedPlan> cached() const {
    const Store store(s.dir / ".wvbi");
    return load_plan_cache(file, store, test::echo_registry());
  }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(plan_cache)

BOOST_AUTO_TEST_CASE(a_run_records_its_plan_and_any_change_invalidates_it) {
  Setup t;
  BOOST_TEST(!t.cached().has_value());
  BOOST_TEST(run_quiet(t.file) == 0);
  const auto c = t.cached();
  BOOST_TEST_REQUIRE(c.has_value());
  // The same ids and keys as a full plan.
  const Pipeline p = load_pipeline_or_throw(t.file, test::echo_registry());
  const Store store(p.store_dir);
  const Plan plan = make_plan(p, store, read_lock(p.lock_file), {});
  BOOST_TEST_REQUIRE(c->tasks.size() == 5u);
  for (std::size_t i = 0; i < p.tasks.size(); ++i) {
    BOOST_TEST(c->tasks[i].first == p.tasks[i].id);
    BOOST_TEST(c->tasks[i].second == plan.tasks[i].key);
  }
  BOOST_TEST(c->name == "cached");
  BOOST_TEST(c->lock_file == p.lock_file);
  BOOST_TEST_REQUIRE(c->steps.size() == 2u);
  BOOST_TEST(c->steps[1].name == "wind");
  BOOST_TEST(c->steps[1].tasks == 4u);
  BOOST_TEST(std::filesystem::is_regular_file(p.sources.back().first));

  // The included fragment, the pipeline file, an input file, the code version: each makes the
  // cached plan unusable; a run then plans in full and records the new plan.
  t.s.write("frag.yaml", "defaults:\n  echo: {value: 2}\n");
  BOOST_TEST(!t.cached().has_value());
  t.s.write("frag.yaml", kFragment);
  BOOST_TEST(t.cached().has_value());  // the same bytes again
  std::string text = kPipeline;
  text.replace(text.find("seed: 5"), 7, "seed: 6");
  t.s.write("p.yaml", text);
  BOOST_TEST(!t.cached().has_value());
  t.s.write("p.yaml", kPipeline);
  BOOST_TEST(t.cached().has_value());
  t.s.write("deck.txt", "another deck\n");
  BOOST_TEST(!t.cached().has_value());
  t.s.write("deck.txt", "a deck\n");
  BOOST_TEST(t.cached().has_value());
  setenv("WVBI_TEST_ECHO_VERSION", "7", 1);
  BOOST_TEST(!t.cached().has_value());
  unsetenv("WVBI_TEST_ECHO_VERSION");
  BOOST_TEST(t.cached().has_value());

  // A damaged cache file is ignored, never trusted.
  const std::filesystem::path dir = t.s.dir / ".wvbi" / "plans";
  BOOST_TEST_REQUIRE(std::distance(std::filesystem::directory_iterator(dir),
                                   std::filesystem::directory_iterator()) == 1);
  const auto cache_file = std::filesystem::directory_iterator(dir)->path();
  std::string body = slurp(cache_file);
  const auto at = body.find("task ") + 5;
  body[at] = body[at] == 'a' ? 'b' : 'a';  // one character of a key
  std::ofstream(cache_file, std::ios::binary | std::ios::trunc) << body;
  BOOST_TEST(!t.cached().has_value());
  BOOST_TEST(run_quiet(t.file) == 0);  // the full path rewrites it
  BOOST_TEST(t.cached().has_value());
}

BOOST_AUTO_TEST_CASE(a_cached_plan_never_skips_the_store_checks) {
  Setup t;
  BOOST_TEST(run_quiet(t.file) == 0);
  BOOST_TEST(run_quiet(t.file) == 0);  // a no-op from the cache
  const auto c = t.cached();
  BOOST_TEST_REQUIRE(c.has_value());
  BOOST_TEST(journal_lines(t.journal).size() == 5u);  // each task ran once

  // A damaged entry: the no-op path finds it, the full run replaces it.
  const Store store(t.s.dir / ".wvbi");
  const std::string key = c->tasks[2].second;  // wind[record=1]
  const auto out = store.verified_output(key);
  std::ofstream(out, std::ios::app) << "tampered";
  std::filesystem::remove(t.journal);
  BOOST_TEST(run_quiet(t.file) == 0);
  const auto reran = journal_lines(t.journal);
  BOOST_TEST(reran.size() == 1u);
  BOOST_TEST(reran.count("w-1") == 1u);
  BOOST_TEST(store.check(key).good());

  // A lost lock file: rewritten by the full path.
  std::filesystem::remove(c->lock_file);
  BOOST_TEST(run_quiet(t.file) == 0);
  BOOST_TEST(std::filesystem::exists(c->lock_file));
  BOOST_TEST(read_lock(c->lock_file).tasks().size() == 5u);

  // --locked is satisfied from the cache only because the lock matches; a lock that lists
  // another key makes it fail as before.
  RunRequest locked;
  locked.pipeline = t.file;
  locked.progress = false;
  locked.locked = true;
  BOOST_TEST(run_pipeline(locked, test::echo_registry()) == 0);
  std::string lock_text = slurp(c->lock_file);
  auto k = lock_text.find("key: " + c->tasks[0].second);
  BOOST_TEST_REQUIRE(k != std::string::npos, lock_text);
  k += 5;
  lock_text[k] = lock_text[k] == 'a' ? 'b' : 'a';
  std::ofstream(c->lock_file, std::ios::binary | std::ios::trunc) << lock_text;
  std::filesystem::remove(t.journal);
  BOOST_CHECK_THROW(run_pipeline(locked, test::echo_registry()), std::runtime_error);
  BOOST_TEST(!std::filesystem::exists(t.journal));  // nothing ran
}

BOOST_AUTO_TEST_SUITE_END()
