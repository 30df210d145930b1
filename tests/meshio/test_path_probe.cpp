// probe_path(): what is at a path a user named, never an exception (a fuzzer found
// std::filesystem_error escaping the pipeline loader for an include name too long).
#include <boost/test/unit_test.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "meshio/path_probe.hpp"

using namespace wvbi;
namespace fs = std::filesystem;

BOOST_AUTO_TEST_SUITE(path_probe)

BOOST_AUTO_TEST_CASE(kinds_and_problems_without_throwing) {
  const fs::path dir = fs::temp_directory_path() / ("wvbi-probe-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "a.yaml") << "x: 1\n";
  BOOST_TEST((probe_path(dir / "a.yaml").kind == PathKind::file));
  BOOST_TEST((probe_path(dir).kind == PathKind::directory));
  BOOST_TEST((probe_path(dir / "none.yaml").kind == PathKind::missing));
  // A file used as a directory (ENOTDIR) is "nothing there", like a missing one.
  BOOST_TEST((probe_path(dir / "a.yaml" / "b.yaml").kind == PathKind::missing));
  BOOST_TEST(path_problem(dir / "none.yaml", probe_path(dir / "none.yaml"), "included file") ==
             "included file '" + (dir / "none.yaml").string() + "' does not exist");
  BOOST_TEST(path_problem(dir, probe_path(dir)).find("is a directory, not a file") !=
             std::string::npos);

  // One name longer than NAME_MAX (255): ENAMETOOLONG, reported with the system's reason.
  const fs::path too_long = dir / std::string(5000, 'a');
  PathProbe p;
  BOOST_CHECK_NO_THROW(p = probe_path(too_long));
  BOOST_TEST((p.kind == PathKind::inaccessible));
  BOOST_TEST(!p.exists());
  BOOST_TEST(p.reason == "File name too long");
  BOOST_TEST(path_problem(too_long, p, "model file").starts_with("cannot access model file '"));

  // A loop of symbolic links: ELOOP.
  fs::create_symlink(dir / "l1", dir / "l2");
  fs::create_symlink(dir / "l2", dir / "l1");
  BOOST_CHECK_NO_THROW(p = probe_path(dir / "l1"));
  BOOST_TEST((p.kind == PathKind::inaccessible));
  BOOST_TEST_MESSAGE("loop of links: " << path_problem(dir / "l1", p));
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()
