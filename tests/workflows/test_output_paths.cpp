// Output paths (issue 10): `-o` never replaces a device, a FIFO or a directory, never the
// command's own input, a read-only file only with --force; a failed or refused write leaves the
// previous file whole and no temporary behind.
#include <boost/test/unit_test.hpp>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "run_command.hpp"

using namespace wvbi::test;
namespace fs = std::filesystem;

namespace {

struct Dir {
  fs::path dir;
  Dir() {
    std::random_device rd;
    dir = fs::temp_directory_path() / ("wvbi-output-test-" + std::to_string(rd()));
    fs::create_directories(dir);
  }
  ~Dir() {
    std::error_code ec;
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
  std::size_t count_files() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() || e.is_directory();
    return n;
  }
};

const char* kWind =
    "points: [[0, 30], [50, 30]]\nbeta_deg: 60\nprofile: {model: log, z0_m: 0.05, "
    "reference_speed_mps: 20, reference_height_m: lowest}\nturbulence: {intensity: log-law, "
    "ratios: [1.0, 0.75, 0.5]}\nlength_scales: {model: explicit, values_m: [139, 34.75, 13.9]}\n"
    "spectrum: {model: kaimal, A: [6.8, 9.4, 9.4]}\ncoherence: {Cx: [10, 6.5, 6.5], Cz: [10, 6.5, "
    "3]}\ndt_s: 0.1\nduration_s: 20\nlags: exact\nseed: 7\n";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(output_paths)

BOOST_AUTO_TEST_CASE(a_device_node_is_never_replaced) {
  struct stat before {};
  if (::stat("/dev/null", &before) != 0) return;
  Dir d;
  const auto cfg = d.write("w.yaml", kWind);
  const auto r = run_wvbi("wind " + cfg.string() + " -o /dev/null");
  BOOST_TEST_MESSAGE(r.out);
  BOOST_TEST(r.status == 1);
  BOOST_TEST(r.out.find("cannot write '/dev/null': it is a character device") != std::string::npos,
             r.out);
  struct stat after {};
  BOOST_TEST(::stat("/dev/null", &after) == 0);
  BOOST_TEST(S_ISCHR(after.st_mode));
  BOOST_TEST(after.st_ino == before.st_ino);
}

BOOST_AUTO_TEST_CASE(a_directory_or_fifo_target_is_refused) {
  Dir d;
  const auto cfg = d.write("w.yaml", kWind);
  fs::create_directories(d.dir / "sub");
  auto r = run_wvbi("wind " + cfg.string() + " -o " + (d.dir / "sub").string());
  BOOST_TEST(r.status == 1);
  BOOST_TEST(r.out.find("it is a directory") != std::string::npos, r.out);
  BOOST_TEST_REQUIRE(::mkfifo((d.dir / "fifo").c_str(), 0644) == 0);
  r = run_wvbi("wind " + cfg.string() + " -o " + (d.dir / "fifo").string());
  BOOST_TEST(r.status == 1);
  BOOST_TEST(r.out.find("it is a FIFO") != std::string::npos, r.out);
  r = run_wvbi("wind " + cfg.string() + " -o " + (d.dir / "missing" / "w.h5").string());
  BOOST_TEST(r.status == 1);
  BOOST_TEST(r.out.find("does not exist") != std::string::npos, r.out);
}

BOOST_AUTO_TEST_CASE(the_input_file_is_never_the_output) {
  Dir d;
  const auto cfg = d.write("w.yaml", kWind);
  const auto r = run_wvbi("wind " + cfg.string() + " -o " + cfg.string());
  BOOST_TEST(r.status == 1);
  BOOST_TEST(r.out.find("it is the input file") != std::string::npos, r.out);
  BOOST_TEST(slurp(cfg) == kWind);
  // Through a hard link too (same inode, another name).
  fs::create_hard_link(cfg, d.dir / "alias.yaml");
  const auto r2 = run_wvbi("wind " + cfg.string() + " -o " + (d.dir / "alias.yaml").string());
  BOOST_TEST(r2.status == 1);
  BOOST_TEST(slurp(cfg) == kWind);
}

BOOST_AUTO_TEST_CASE(a_read_only_target_needs_force_and_keeps_its_mode) {
  Dir d;
  const auto cfg = d.write("w.yaml", kWind);
  const auto out = d.write("w.h5", "old bytes");
  fs::permissions(out, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const auto r = run_wvbi("wind " + cfg.string() + " -o " + out.string());
  BOOST_TEST(r.status == 1);
  BOOST_TEST(r.out.find("it is read-only; pass --force to replace it") != std::string::npos, r.out);
  BOOST_TEST(slurp(out) == "old bytes");
  const auto forced = run_wvbi("wind " + cfg.string() + " -o " + out.string() + " --force");
  BOOST_TEST(forced.status == 0, forced.out);
  BOOST_TEST((slurp(out).substr(1, 3) == "HDF"));
  BOOST_TEST(((fs::status(out).permissions() & fs::perms::owner_write) == fs::perms::none));
  BOOST_TEST(d.count_files() == 2u, "a temporary was left behind");
}

BOOST_AUTO_TEST_CASE(a_failed_run_keeps_the_previous_output_and_leaves_no_temporary) {
  Dir d;
  const auto cfg = d.write("w.yaml", kWind);
  const auto out = d.dir / "w.h5";
  const auto ok = run_wvbi("wind " + cfg.string() + " -o " + out.string());
  BOOST_TEST_REQUIRE(ok.status == 0, ok.out);
  const std::string good = slurp(out);
  // A file-size limit makes the next write fail part-way (EFBIG), as a full disk would.
  const auto r = shell("ulimit -f 4 && " + std::string(WVBI_EXE) + " wind " + cfg.string() +
                       " -o " + out.string());
  BOOST_TEST_MESSAGE(r.out);
  BOOST_TEST(r.status == 1, "no crash, a clean error: " << r.out);
  BOOST_TEST(r.out.find("w.h5") != std::string::npos, r.out);
  BOOST_TEST((slurp(out) == good));
  BOOST_TEST(d.count_files() == 2u, "a temporary was left behind");
}

BOOST_AUTO_TEST_SUITE_END()
