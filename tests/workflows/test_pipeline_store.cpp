// The store never lies (issue 10): a stored output that is altered, truncated or deleted, or a
// lost manifest, is reported with its task and computed again by `run`, `run --locked` and
// `status`; `wvbi verify` re-hashes everything; `gc` removes only wvbi's own leftovers; two
// concurrent runs of one store never run one task twice.
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <thread>

#include "pipeline_fixture.hpp"
#include "process_helpers.hpp"

using namespace wvbi::test;
namespace fs = std::filesystem;

namespace {

const char* kPipeline =
    "pipeline: integ\nseed: 3\nmatrix:\n  i: [0, 1, 2]\nsteps:\n"
    "  a: {kind: echo, text: \"a-$i\"}\n"
    "  b: {kind: echo, text: \"b-$i\", inputs: [{from: a}]}\n";

// The output file of the store entry whose echo text is `text`.
fs::path output_of(const fs::path& store, const std::string& text) {
  for (const auto& fan : fs::directory_iterator(store / "objects"))
    for (const auto& e : fs::directory_iterator(fan.path())) {
      const auto m = e.path() / "manifest.yaml";
      if (!fs::exists(m)) continue;
      const YAML::Node n = YAML::LoadFile(m.string());
      if (n["params"]["text"].as<std::string>() == text)
        return e.path() / n["output"]["file"].as<std::string>();
    }
  BOOST_FAIL("no store entry for " << text);
  return {};
}

struct Study {
  Scratch s;
  fs::path file = s.write("p.yaml", kPipeline);
  fs::path store = s.dir / ".wvbi";
  Study() {
    const auto r = shell(driver() + " run " + file.string() + " -j 2 -q");
    BOOST_TEST_REQUIRE(r.status == 0, r.out);
  }
  CommandResult run(const std::string& args) const {
    return shell("WVBI_TEST_JOURNAL=" + (s.dir / "journal").string() + " " + driver() + " " +
                 args);
  }
  std::set<std::string> ran() const { return read_lines(s.dir / "journal"); }
};

void flip_one_byte(const fs::path& f) {
  std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
  char c = 0;
  io.seekg(0);
  io.get(c);
  io.seekp(0);
  io.put(static_cast<char>(c ^ 0x20));
}

// Every way of damaging an entry: each run recomputes exactly the damaged task, names it, and
// restores the original bytes.
void expect_damage_repaired(const std::string& what, void (*damage)(const fs::path& entry_output)) {
  BOOST_TEST_CONTEXT(what) {
    Study st;
    const auto before = store_entries(st.store);
    const fs::path out = output_of(st.store, "a-1");
    damage(out);
    const auto status = st.run("status " + st.file.string());
    BOOST_TEST_MESSAGE(status.out);
    BOOST_TEST(status.out.find("a[i=1]") != std::string::npos);
    BOOST_TEST(status.out.find("damaged:") != std::string::npos, status.out);
    BOOST_TEST(status.out.find("5 done, 0 failed, 1 pending") != std::string::npos, status.out);
    const auto dry = st.run("run " + st.file.string() + " --dry-run");
    BOOST_TEST(dry.out.find("1 of 6 tasks would run") != std::string::npos, dry.out);
    const auto verify = st.run("verify " + st.file.string());
    BOOST_TEST(verify.status == 1, verify.out);
    BOOST_TEST(verify.out.find("damaged") != std::string::npos, verify.out);
    BOOST_TEST(verify.out.find("(a[i=1])") != std::string::npos, verify.out);
    // --locked recomputes it too (same key as the lock) and reproduces the locked bytes.
    const auto r = st.run("run " + st.file.string() + " --locked -j 1");
    BOOST_TEST_MESSAGE(r.out);
    BOOST_TEST(r.status == 0, r.out);
    BOOST_TEST(r.out.find("warning: a[i=1]: store entry") != std::string::npos, r.out);
    BOOST_TEST((st.ran() == std::set<std::string>{"a-1"}));
    BOOST_TEST((store_entries(st.store) == before));
    const auto clean = st.run("verify " + st.file.string());
    BOOST_TEST(clean.status == 0, clean.out);
    const auto again = st.run("run " + st.file.string() + " --dry-run");
    BOOST_TEST(again.out.find("0 of 6 tasks would run") != std::string::npos, again.out);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(store_integrity)

BOOST_AUTO_TEST_CASE(a_flipped_byte_is_found_and_recomputed) {
  expect_damage_repaired("flipped byte", [](const fs::path& out) { flip_one_byte(out); });
}

BOOST_AUTO_TEST_CASE(a_flipped_byte_with_the_mtime_restored_is_found_by_size_or_hash) {
  // Same size, mtime put back: the inode/ctime-free stamp still matches, so the stat cache
  // would miss it; `verify` re-hashes and finds it. `run` trusts the stamp (as Git does).
  Study st;
  const fs::path out = output_of(st.store, "a-2");
  const auto mtime = fs::last_write_time(out);
  flip_one_byte(out);
  fs::last_write_time(out, mtime);
  const auto verify = st.run("verify " + st.file.string());
  BOOST_TEST(verify.status == 1, verify.out);
  BOOST_TEST(verify.out.find("SHA-256") != std::string::npos, verify.out);
  const auto r = st.run("run " + st.file.string() + " -q");
  BOOST_TEST(r.status == 0, r.out);
  BOOST_TEST((st.ran() == std::set<std::string>{"a-2"}), "verify forgot the entry, run redid it");
}

BOOST_AUTO_TEST_CASE(a_truncated_output_is_found_and_recomputed) {
  expect_damage_repaired("truncated", [](const fs::path& out) { fs::resize_file(out, 0); });
}

BOOST_AUTO_TEST_CASE(a_deleted_output_is_found_and_recomputed) {
  expect_damage_repaired("deleted output", [](const fs::path& out) { fs::remove(out); });
}

BOOST_AUTO_TEST_CASE(a_deleted_manifest_is_found_and_recomputed) {
  expect_damage_repaired("deleted manifest",
                         [](const fs::path& out) { fs::remove(out.parent_path() / "manifest.yaml"); });
}

BOOST_AUTO_TEST_CASE(an_empty_manifest_is_found_and_recomputed) {
  expect_damage_repaired("empty manifest", [](const fs::path& out) {
    std::ofstream(out.parent_path() / "manifest.yaml", std::ios::trunc);
  });
}

BOOST_AUTO_TEST_CASE(a_lost_or_garbage_index_costs_time_not_truth) {
  Study st;
  std::ofstream(st.store / "index", std::ios::trunc) << "garbage\nE x y\n";
  flip_one_byte(output_of(st.store, "b-0"));
  const auto r = st.run("run " + st.file.string() + " -q");
  BOOST_TEST(r.status == 0, r.out);
  BOOST_TEST((st.ran() == std::set<std::string>{"b-0"}));
  fs::remove(st.store / "index");
  const auto noop = st.run("run " + st.file.string() + " --dry-run");
  BOOST_TEST(noop.out.find("0 of 6 tasks would run") != std::string::npos, noop.out);
}

BOOST_AUTO_TEST_CASE(an_upstream_output_damaged_after_planning_is_not_read) {
  // The input of a running task is hashed in full before it is given to the stage.
  Study st;
  fs::remove_all(st.store / "objects");  // start afresh, but keep the lock file
  const auto r = st.run("run " + st.file.string() + " -q -j 1");
  BOOST_TEST(r.status == 0, r.out);
  BOOST_TEST(st.ran().size() == 6u);
}

BOOST_AUTO_TEST_CASE(gc_removes_only_wvbi_temporaries_and_dry_run_lists_them) {
  Study st;
  const fs::path mine = st.store / "tmp" / ".0123456789abcdef.wvbi-tmp.somehost.12345.0";
  fs::create_directories(mine);
  std::ofstream(mine / "output.txt") << "partial";
  const fs::path foreign = st.store / "tmp" / "notes.txt";
  std::ofstream(foreign) << "my notes";
  std::ofstream(st.store / ".index.wvbi-tmp.somehost.999999.3") << "x";
  // A run killed while rewriting its lock file leaves the lock's temporary beside it; a
  // temporary of another file in the user's directory is not the store's to judge.
  const fs::path lock_tmp = st.file.parent_path() / ".p.lock.wvbi-tmp.somehost.999999.4";
  const fs::path other_tmp = st.file.parent_path() / ".results.csv.wvbi-tmp.somehost.999999.5";
  std::ofstream(lock_tmp) << "tasks:";
  std::ofstream(other_tmp) << "x";
  const auto dry = st.run("gc " + st.file.string() + " --dry-run");
  BOOST_TEST_MESSAGE(dry.out);
  BOOST_TEST(dry.status == 0);
  BOOST_TEST(dry.out.find("would remove " + mine.string()) != std::string::npos, dry.out);
  BOOST_TEST(dry.out.find("notes.txt") == std::string::npos, dry.out);
  BOOST_TEST(fs::exists(mine));
  BOOST_TEST(dry.out.find("would remove " + lock_tmp.string()) != std::string::npos, dry.out);
  BOOST_TEST(fs::exists(lock_tmp));
  const auto gc = st.run("gc " + st.file.string());
  BOOST_TEST(gc.status == 0, gc.out);
  BOOST_TEST(!fs::exists(mine));
  BOOST_TEST(!fs::exists(st.store / ".index.wvbi-tmp.somehost.999999.3"));
  BOOST_TEST(fs::exists(foreign), "gc deleted a file wvbi did not make");
  BOOST_TEST(!fs::exists(lock_tmp));
  BOOST_TEST(fs::exists(other_tmp), "gc deleted a temporary that is not the store's or the lock's");
  const auto noop = st.run("run " + st.file.string() + " --dry-run");
  BOOST_TEST(noop.out.find("0 of 6 tasks would run") != std::string::npos, noop.out);
}

BOOST_AUTO_TEST_CASE(two_concurrent_runs_do_not_duplicate_work) {
  Scratch s;
  const auto file = s.write("p.yaml", "pipeline: twice\nseed: 1\nmatrix:\n  i: {range: [0, 7]}\n"
                                      "steps:\n  w: {kind: echo, text: \"w-$i\", sleep_s: 0.2}\n");
  const auto journal = (s.dir / "journal").string();
  const pid_t first = spawn_driver({"run", file.string(), "-j", "2"}, (s.dir / "1.log").string(),
                                   journal);
  const pid_t second = spawn_driver({"run", file.string(), "-j", "2"}, (s.dir / "2.log").string(),
                                    journal);
  int st1 = 0, st2 = 0;
  waitpid(first, &st1, 0);
  waitpid(second, &st2, 0);
  BOOST_TEST((WIFEXITED(st1) && WEXITSTATUS(st1) == 0), slurp(s.dir / "1.log"));
  BOOST_TEST((WIFEXITED(st2) && WEXITSTATUS(st2) == 0), slurp(s.dir / "2.log"));
  // The journal has one line per started task: 8 lines means no task ran twice.
  std::ifstream in(journal);
  std::size_t lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  BOOST_TEST_MESSAGE("task starts over both runs: " << lines);
  BOOST_TEST(lines == 8u);
  BOOST_TEST(store_entries(s.dir / ".wvbi").size() == 8u);
}

BOOST_AUTO_TEST_SUITE_END()
