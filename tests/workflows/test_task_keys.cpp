// The task key cannot go stale (issue 9): for every built-in stage kind and every key of its
// documented key tables (docs/*.md, the page titled with `kind: <kind>`), changing the key's
// value in a valid configuration changes what the task key hashes (the canonical parameters,
// the referenced steps and the input files' contents). A key the parser reads but the canonical
// form forgets would serve a stale cached result; this test finds it from the docs alone, so a
// new key or a new stage kind is covered as soon as its docs table exists.
//
// Valid base configurations: tests/data/stage_params/<kind>/*.yaml (one step's parameters each,
// relative paths against that folder). A key that no base sets is added with candidate values
// (from its table row, then generic ones); a key that can be exercised in neither way fails the
// test, naming the key, so that a base configuration using it gets added.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "doc_key_tables.hpp"
#include "meshio/diagnostics.hpp"
#include "workflows/pipeline/canonical.hpp"
#include "workflows/pipeline/stage_registry.hpp"

namespace fs = std::filesystem;
using wvbi::workflows::Stage;
using namespace wvbi::workflows::pipeline;

namespace {

const fs::path kSource = WVBI_SOURCE_DIR;

struct Base {
  fs::path file;
  YAML::Node params;
  std::string fingerprint;
  YAML::Node canonical;
};

// What the task key hashes of a parse result, besides kind, code version and seed.
std::string fingerprint(const wvbi::workflows::ParsedParams& p) {
  std::string s = canonical_text(p.canonical) + "\nrefs:";
  auto refs = p.references;
  std::sort(refs.begin(), refs.end());
  for (const auto& r : refs) s += " " + r;
  s += "\nfiles:";
  for (const auto& f : p.input_files)
    s += " " + (fs::is_regular_file(f) ? sha256_file(f) : "missing:" + f.string());
  return s;
}

// Parses; the fingerprint, or nothing if the parameters have errors.
std::optional<std::string> try_parse(const Stage& stage, const YAML::Node& params,
                                     const fs::path& file) {
  wvbi::Diagnostics diag;
  const auto parsed = stage.parse(params, file.string(), file.parent_path(), diag);
  if (diag.has_errors()) return std::nullopt;
  return fingerprint(parsed);
}

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  return parts;
}

// The node at a dotted path of a mapping tree (read-only: never creates entries). Handles are
// moved with reset(): yaml-cpp's Node::operator= would overwrite the node referred to.
YAML::Node find(const YAML::Node& root, const std::vector<std::string>& path) {
  YAML::Node n = root;
  for (const auto& segment : path) {
    // `name[]`: the first element of the list `name` (docs write list-element keys so).
    const bool element = segment.size() > 2 && segment.ends_with("[]");
    const std::string p = element ? segment.substr(0, segment.size() - 2) : segment;
    if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    bool found = false;
    for (const auto& kv : n)
      if (kv.first.as<std::string>() == p) {
        n.reset(kv.second);
        found = true;
        break;
      }
    if (!found) return YAML::Node(YAML::NodeType::Undefined);
    if (element) {
      if (!n.IsSequence() || n.size() == 0) return YAML::Node(YAML::NodeType::Undefined);
      YAML::Node first = n[0];
      n.reset(first);
    }
  }
  return n;
}

// Sets the value at `path`, creating missing mappings; a `name[]` segment enters the first
// element of an existing list (returns false where there is none).
bool set_path(YAML::Node root, const std::vector<std::string>& path, const YAML::Node& value) {
  YAML::Node n = root;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const std::string& segment = path[i];
    if (segment.size() > 2 && segment.ends_with("[]")) {
      const std::string name = segment.substr(0, segment.size() - 2);
      if (!n[name] || !n[name].IsSequence() || n[name].size() == 0) return false;
      YAML::Node first = n[name][0];
      n.reset(first);
      continue;
    }
    if (!n[segment] || !n[segment].IsMap()) n[segment] = YAML::Node(YAML::NodeType::Map);
    YAML::Node child = n[segment];
    n.reset(child);
  }
  n[path.back()] = value;
  return true;
}

void leaves(YAML::Node n, std::vector<YAML::Node>& out) {
  if (n.IsScalar()) {
    out.push_back(n);
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) leaves(n[i], out);
  } else if (n.IsMap()) {
    for (auto kv : n) leaves(kv.second, out);
  }
}

bool is_number(const std::string& s, double& v) {
  try {
    std::size_t used = 0;
    v = std::stod(s, &used);
    return used == s.size() && std::isfinite(v);
  } catch (...) {
    return false;
  }
}

// Values to try instead of `value` (a scalar of the base), most plausible first.
std::vector<std::string> candidates(const std::string& value, const wvbi::test::DocKey& key,
                                    const fs::path& base_dir) {
  std::vector<std::string> c;
  double v = 0;
  if (value == "true" || value == "false") {
    c.push_back(value == "true" ? "false" : "true");
  } else if (is_number(value, v)) {
    const bool integral = value.find_first_of(".eE") == std::string::npos;
    if (integral) {
      for (double d : {1.0, 2.0, -1.0}) c.push_back(std::to_string(static_cast<long long>(v + d)));
    } else {
      for (double x : {v * 1.37 + 0.1, v * 0.5, v * 2.0, v + 1.0}) {
        std::ostringstream os;
        os.precision(17);
        os << x;
        c.push_back(os.str());
      }
    }
  } else {
    for (const auto& t : key.tokens)
      if (t != value && t != key.key) c.push_back(t);
    // A path: the other files of the same extension beside it.
    const fs::path p = base_dir / value;
    std::error_code not_a_path;  // a long text (a `source:` paragraph) is no file name
    if (fs::is_regular_file(p, not_a_path))
      for (const auto& e : fs::directory_iterator(p.parent_path()))
        if (e.path().extension() == p.extension() && e.path().filename() != p.filename())
          c.push_back((fs::path(value).parent_path() / e.path().filename()).string());
    // A directory (e.g. an OpenFOAM case): the other directories beside it.
    if (fs::is_directory(p, not_a_path))
      for (const auto& e : fs::directory_iterator(p.parent_path()))
        if (e.is_directory() && e.path().filename() != p.filename())
          c.push_back((fs::path(value).parent_path() / e.path().filename()).string());
    c.push_back(value + "_changed");
  }
  return c;
}

// Values to try for a key the base does not set: its default perturbed, its tokens, generic.
std::vector<std::string> candidates_for_absent(const wvbi::test::DocKey& key, const fs::path& dir) {
  std::vector<std::string> c;
  std::string def = key.default_cell;
  def.erase(std::remove(def.begin(), def.end(), '`'), def.end());
  double v = 0;
  if (is_number(def, v) || def == "true" || def == "false") c = candidates(def, key, dir);
  for (const auto& t : key.tokens)
    if (t != key.key && t != def) c.push_back(t);
  for (const char* g : {"1", "2", "0.5", "true", "x"}) c.push_back(g);
  return c;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(task_keys)

BOOST_AUTO_TEST_CASE(every_documented_key_changes_the_task_key) {
  const auto& registry = StageRegistry::builtin();
  for (const Stage* stage : registry.stages()) {
    const std::string kind = stage->kind();
    BOOST_TEST_CONTEXT("stage kind '" << kind << "'") {
      const auto doc = wvbi::test::doc_of_kind(kSource / "docs", kind);
      if (!doc) {
        // Covered as soon as its page exists (docs/architecture.md, "Adding a stage", step 4).
        BOOST_TEST_MESSAGE("NOT COVERED: stage kind '" << kind << "' has no docs/*.md titled with "
                           "`kind: " << kind << "` holding its | key | ... | default | table");
        continue;
      }
      const auto keys = wvbi::test::documented_keys(*doc);
      BOOST_TEST_REQUIRE(!keys.empty(), doc->string() << ": no | key | ... | default | table");

      std::vector<Base> bases;
      const fs::path dir = kSource / "tests/data/stage_params" / kind;
      if (!fs::is_directory(dir)) {
        BOOST_TEST_MESSAGE("NOT COVERED: stage kind '" << kind << "' is documented in "
                           << doc->filename() << " but has no base configurations in " << dir);
        continue;
      }
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".yaml") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) {
        YAML::Node params = YAML::LoadFile(f.string());
        wvbi::Diagnostics diag;
        const auto parsed = stage->parse(params, f.string(), f.parent_path(), diag);
        BOOST_TEST_REQUIRE(!diag.has_errors(), f << " is not a valid '" << kind << "' configuration");
        bases.push_back({f, params, fingerprint(parsed), parsed.canonical});
      }
      BOOST_TEST_REQUIRE(!bases.empty());

      std::size_t exercised = 0;
      for (const auto& key : keys) {
        const auto path = split_path(key.key);
        bool done = false, parsed_any = false;
        for (const auto& base : bases) {
          const YAML::Node at = find(base.params, path);
          if (!at.IsDefined()) continue;
          std::vector<YAML::Node> base_leaves;
          leaves(at, base_leaves);
          for (std::size_t i = 0; i < base_leaves.size(); ++i) {
            for (const auto& value : candidates(base_leaves[i].Scalar(), key, base.file.parent_path())) {
              YAML::Node changed = YAML::Clone(base.params);
              std::vector<YAML::Node> changed_leaves;
              leaves(find(changed, path), changed_leaves);
              changed_leaves[i] = value;
              const auto fp = try_parse(*stage, changed, base.file);
              if (!fp) continue;
              parsed_any = true;
              BOOST_TEST(*fp != base.fingerprint,
                         key.where << ": '" << key.key << "' changed from '"
                                   << base_leaves[i].Scalar() << "' to '" << value << "' in "
                                   << base.file.filename() << " leaves the task key unchanged");
              done = true;
              break;
            }
          }
        }
        if (!parsed_any) {
          // No base sets it (or no change of it parses): add it to each base.
          for (const auto& base : bases) {
            for (const auto& value : candidates_for_absent(key, base.file.parent_path())) {
              YAML::Node changed = YAML::Clone(base.params);
              if (find(changed, path).IsDefined()) break;
              if (!set_path(changed, path, YAML::Node(value))) break;
              const auto fp = try_parse(*stage, changed, base.file);
              if (fp && *fp != base.fingerprint) {
                done = true;
                break;
              }
            }
            if (done) break;
          }
        }
        if (!done && !parsed_any) {
          // A choice that no single change can make valid (e.g. a model whose other keys must
          // change with it): the canonical form must at least record the value it was given.
          for (const auto& base : bases) {
            const YAML::Node given = find(base.params, path), recorded = find(base.canonical, path);
            // The same leaves in the same order (numbers compared as numbers, e.g. 0.86 and
            // 0.85999999999999999; lists such as `dofs: [heave, pitch]` leaf by leaf).
            bool same = given.IsDefined() && recorded.IsDefined();
            if (same) {
              std::vector<YAML::Node> a, b;
              leaves(given, a);
              leaves(recorded, b);
              same = !a.empty() && a.size() == b.size();
              for (std::size_t j = 0; same && j < a.size(); ++j) {
                double x = 0, y = 0;
                same = a[j].Scalar() == b[j].Scalar() ||
                       (is_number(a[j].Scalar(), x) && is_number(b[j].Scalar(), y) && x == y);
              }
            }
            if (same) {
              BOOST_TEST_MESSAGE(key.where << ": '" << key.key
                                           << "' cannot change alone; it is in the canonical form");
              done = true;
              break;
            }
          }
        }
        if (done) ++exercised;
        BOOST_TEST(done, key.where << ": '" << key.key
                                   << "' could not be exercised: add a configuration that sets it "
                                      "to tests/data/stage_params/"
                                   << kind << "/");
      }
      BOOST_TEST_MESSAGE(kind << ": " << exercised << " of " << keys.size()
                              << " documented keys change the task key (" << doc->filename()
                              << ", " << bases.size() << " base configurations)");
    }
  }
}

BOOST_AUTO_TEST_CASE(doc_tables_are_read) {
  // The reader itself: the wind table has its keys, nested ones dotted.
  const auto doc = wvbi::test::doc_of_kind(kSource / "docs", "wind");
  BOOST_TEST_REQUIRE(doc.has_value());
  std::set<std::string> names;
  for (const auto& k : wvbi::test::documented_keys(*doc)) names.insert(k.key);
  BOOST_TEST(names.count("beta_deg") == 1u);
  BOOST_TEST(names.count("profile.z0_m") == 1u);
  BOOST_TEST(names.count("df_hz") == 1u);  // "`duration_s` **or** `df_hz`"
}

BOOST_AUTO_TEST_SUITE_END()
