// Files written by TurbSim itself (NREL/OpenFAST), read by wvbi (issue 16): every statistic that
// TurbSim prints in its own summary (.sum) of the run -- the grid's Y and Z coordinates, the
// standard deviation of u, v, w at every grid point, min/mean/max/sigma at the hub -- equals the
// one wvbi computes from the .bts it reads, to the digits the summary prints. This checks the
// reader against the writer of the format (header fields, component order, scaling, grid order,
// the periodic id 8) and wvbi's TurbSim axes.
//
// tests/data/turbsim/deck_line.{inp,bts,sum}: a TurbSim v2 run made once (TurbSim built from the
// OpenFAST sources with scripts/build-turbsim.sh). Where `turbsim` is on PATH, TurbSim is also
// run afresh on deck_line.inp and its new files are checked the same way.
#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../support/external_tools.hpp"
#include "wvbi/wind/turbsim_bts.hpp"
#include "wvbi/wind/wind_input.hpp"

namespace {
using namespace wvbi;
namespace fs = std::filesystem;
const fs::path kData = fs::path(WVBI_SOURCE_DIR) / "tests/data/turbsim";

// What TurbSim's summary file states about its grid (TS_FileIO.f90, WrSum_Stats).
struct Summary {
  std::vector<double> y;                                 // "Y-coord" of the grid columns
  std::map<char, std::map<double, std::vector<double>>> sd;  // component -> height -> sd per column
  std::map<std::string, std::vector<double>> hub;        // "Longitudinal (u)" -> min mean max sigma TI
};

std::vector<double> numbers_after(const std::string& line, std::size_t from) {
  std::istringstream in(line.substr(from));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

Summary read_summary(const fs::path& path) {
  std::ifstream in(path);
  BOOST_REQUIRE_MESSAGE(in, "cannot open " << path);
  Summary s;
  std::string line;
  char component = 0;
  while (std::getline(in, line)) {
    for (const char* row : {"Longitudinal (u)", "Lateral (v)", "Vertical (w)"}) {
      const std::size_t at = line.find(row);
      if (at != std::string::npos && s.hub.count(row) == 0)
        s.hub[row] = numbers_after(line, at + std::string(row).size());
    }
    if (line.find("Y-coord") != std::string::npos) {
      s.y = numbers_after(line, line.find("Y-coord") + 7);
      continue;
    }
    const std::size_t c = line.find("grid points for the ");
    if (c != std::string::npos) {
      component = line[c + 20];
      continue;
    }
    if (component != 0) {
      std::vector<double> v = numbers_after(line, 0);
      if (v.size() == s.y.size() + 1 && !s.y.empty()) {
        s.sd[component][v.front()] = std::vector<double>(v.begin() + 1, v.end());
      } else if (!v.empty() || line.find("Mean standard deviation") != std::string::npos) {
        component = 0;
      }
    }
  }
  return s;
}

double mean(const Eigen::RowVectorXd& v) { return v.mean(); }
double population_sd(const Eigen::RowVectorXd& v) {
  return std::sqrt((v.array() - v.mean()).square().mean());
}

// The comparison of one TurbSim run; returns the largest difference per kind of statistic.
void check_against_summary(const fs::path& bts_path, const fs::path& sum_path) {
  const wind::BtsFile b = wind::read_bts(bts_path.string());
  const Summary s = read_summary(sum_path);
  BOOST_TEST_MESSAGE(bts_path.filename().string()
                     << ": " << b.ny << " x " << b.nz << " grid, " << b.steps() << " steps of "
                     << b.dt_s << " s, periodic " << b.periodic << ", description '"
                     << b.description << "'");
  BOOST_REQUIRE(s.y.size() == static_cast<std::size_t>(b.ny));
  BOOST_TEST(b.periodic);  // UsableTime "ALL": TurbSim writes the periodic id 8

  // Grid columns at Y_t = (iy - (ny - 1)/2) dy, as wvbi maps them (summary: 2 decimals).
  double y_err = 0;
  for (int iy = 0; iy < b.ny; ++iy)
    y_err = std::max(y_err, std::abs((iy - 0.5 * (b.ny - 1)) * b.dy_m - s.y[static_cast<std::size_t>(iy)]));
  BOOST_TEST_MESSAGE("grid Y_t: max |wvbi - TurbSim summary| = " << y_err << " m");
  BOOST_TEST(y_err <= 0.005 + 1e-9);

  // Standard deviation of u, v, w at every grid point (summary: 3 decimals; TurbSim's from its
  // zero-mean fluctuations over the whole periodic record, wvbi's from the int16 values).
  for (int c = 0; c < 3; ++c) {
    const char name = "uvw"[c];
    BOOST_REQUIRE_MESSAGE(s.sd.count(name), "no " << name << " table in " << sum_path);
    const auto& table = s.sd.at(name);
    BOOST_REQUIRE(table.size() == static_cast<std::size_t>(b.nz));
    double err = 0, z_err = 0, sd_max = 0;
    for (const auto& [height, sds] : table) {
      const double r = (height - b.z_bottom_m) / b.dz_m;
      const int iz = static_cast<int>(std::lround(r));
      z_err = std::max(z_err, std::abs(b.z_bottom_m + iz * b.dz_m - height));
      BOOST_REQUIRE(iz >= 0 && iz < b.nz);
      for (int iy = 0; iy < b.ny; ++iy) {
        const double sd = population_sd(b.grid[static_cast<std::size_t>(c)].row(iz * b.ny + iy));
        err = std::max(err, std::abs(sd - sds[static_cast<std::size_t>(iy)]));
        sd_max = std::max(sd_max, sd);
      }
    }
    BOOST_TEST_MESSAGE(name << ": sd at " << b.ny * b.nz << " grid points up to " << sd_max
                            << " m/s, max |wvbi - TurbSim summary| = " << err
                            << " m/s (printed to 0.0005; int16 step/2 = "
                            << b.quantisation_bound(c) << " m/s); heights within " << z_err << " m");
    BOOST_TEST(err <= 0.0005 + b.quantisation_bound(c) + 1e-6);
    BOOST_TEST(z_err <= 0.005 + 1e-9);
    BOOST_TEST(sd_max > 0.5);  // a real turbulent field, not zeros
  }

  // The hub point (on the grid: odd counts centred on the hub): min, mean, max (2 decimals) and
  // sigma (3 decimals) of u, v, w.
  const double iy_hub = 0.5 * (b.ny - 1), iz_hub = (b.hub_height_m - b.z_bottom_m) / b.dz_m;
  BOOST_REQUIRE(std::abs(iz_hub - std::round(iz_hub)) < 1e-4 && b.ny % 2 == 1);
  const auto row = static_cast<Eigen::Index>(std::lround(iz_hub) * b.ny + static_cast<long>(iy_hub));
  const char* names[3] = {"Longitudinal (u)", "Lateral (v)", "Vertical (w)"};
  for (int c = 0; c < 3; ++c) {
    BOOST_REQUIRE(s.hub.count(names[c]) && s.hub.at(names[c]).size() >= 4);
    const auto& ts = s.hub.at(names[c]);
    const Eigen::RowVectorXd v = b.grid[static_cast<std::size_t>(c)].row(row);
    const double q = b.quantisation_bound(c);
    const double e[4] = {std::abs(v.minCoeff() - ts[0]), std::abs(mean(v) - ts[1]),
                         std::abs(v.maxCoeff() - ts[2]), std::abs(population_sd(v) - ts[3])};
    BOOST_TEST_MESSAGE("hub " << names[c] << ": min " << v.minCoeff() << " mean " << mean(v)
                              << " max " << v.maxCoeff() << " sigma " << population_sd(v)
                              << " (summary " << ts[0] << " " << ts[1] << " " << ts[2] << " "
                              << ts[3] << "); differences " << e[0] << " " << e[1] << " " << e[2]
                              << " " << e[3] << " m/s");
    BOOST_TEST(e[0] <= 0.005 + q + 1e-6);
    BOOST_TEST(e[1] <= 0.005 + q + 1e-6);
    BOOST_TEST(e[2] <= 0.005 + q + 1e-6);
    BOOST_TEST(e[3] <= 0.0005 + q + 1e-6);
  }
  BOOST_TEST(std::abs(b.u_hub_mps - s.hub.at(names[0])[1]) <= 0.005 + 1e-6);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(turbsim_files)

BOOST_AUTO_TEST_CASE(stored_turbsim_run_matches_its_summary) {
  check_against_summary(kData / "deck_line.bts", kData / "deck_line.sum");
}

BOOST_AUTO_TEST_CASE(fresh_turbsim_run_matches_its_summary,
                     *boost::unit_test::precondition(test::needs_tools(
                         {"turbsim"}, "none: TurbSim from the OpenFAST sources, "
                                      "scripts/build-turbsim.sh"))) {
  const fs::path dir = fs::temp_directory_path() / ("wvbi_turbsim_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(kData / "deck_line.inp", dir / "deck_line.inp", fs::copy_options::overwrite_existing);
  const std::string cmd = "cd '" + dir.string() + "' && turbsim deck_line.inp > turbsim.log 2>&1";
  BOOST_REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, "turbsim failed, see " << dir / "turbsim.log");
  check_against_summary(dir / "deck_line.bts", dir / "deck_line.sum");
  // The same seed and input: the stored file's velocities again, up to the quantisation.
  const wind::BtsFile a = wind::read_bts((kData / "deck_line.bts").string());
  const wind::BtsFile f = wind::read_bts((dir / "deck_line.bts").string());
  BOOST_REQUIRE(a.steps() == f.steps());
  for (int c = 0; c < 3; ++c) {
    const auto k = static_cast<std::size_t>(c);
    const double err = (a.grid[k] - f.grid[k]).cwiseAbs().maxCoeff();
    BOOST_TEST_MESSAGE("fresh vs stored run, " << "uvw"[c] << ": max difference " << err << " m/s");
    BOOST_TEST(err <= a.quantisation_bound(c) + f.quantisation_bound(c) + 1e-3);
  }
  fs::remove_all(dir);
}

// The TurbSim file as the deck wind of buffeting and vbi (wind::read_wind_input): one row of
// the grid along the deck, at the hub height unless bts.z_m says otherwise.
BOOST_AUTO_TEST_CASE(turbsim_grid_row_becomes_the_deck_line) {
  const std::string path = (kData / "deck_line.bts").string();
  const wind::BtsFile b = wind::read_bts(path);
  wind::BtsPlacement at;
  at.x_center_m = 50;
  const wind::WindFile hub = wind::read_wind_input(path, at);
  BOOST_TEST(hub.x.size() == b.ny);
  BOOST_TEST((hub.z.array() - b.hub_height_m).abs().maxCoeff() < 1e-6);
  BOOST_TEST(hub.x.minCoeff() == 0.0);
  BOOST_TEST(std::abs(hub.x.maxCoeff() - 100.0) < 1e-4);
  for (Eigen::Index j = 1; j < hub.x.size(); ++j) BOOST_TEST(hub.x(j) > hub.x(j - 1));
  // No skew in this TurbSim run (HFlowAng = 0): the mean flow is across the deck, beta = 90.
  BOOST_TEST_MESSAGE("beta from the TurbSim record's mean flow: " << hub.config.beta_deg << " deg");
  BOOST_TEST(std::abs(hub.config.beta_deg - 90.0) < 1.0);
  // The first point is the smallest x = the largest Y_t: grid column ny - 1 of the hub row.
  const Eigen::Index hub_row = std::lround((b.hub_height_m - b.z_bottom_m) / b.dz_m);
  BOOST_TEST(hub.u_tot(0, 7) == b.grid[0](hub_row * b.ny + b.ny - 1, 7));
  BOOST_TEST(hub.v_tot(0, 7) == -b.grid[1](hub_row * b.ny + b.ny - 1, 7));

  at.z_m = b.z_bottom_m + 0.4 * b.dz_m;  // nearest: the bottom row
  const wind::WindFile low = wind::read_wind_input(path, at);
  BOOST_TEST((low.z.array() - b.z_bottom_m).abs().maxCoeff() < 1e-6);
  at.z_m = b.z_bottom_m + (b.nz - 1) * b.dz_m + 0.6 * b.dz_m;  // above the grid
  try {
    (void)wind::read_wind_input(path, at);
    BOOST_FAIL("a height above the grid was accepted");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("outside the grid") != std::string::npos);
  }
  // Without a placement, the error says what to add.
  try {
    (void)wind::read_wind_input(path, std::nullopt);
    BOOST_FAIL("a .bts without placement was accepted");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("bts: {x_center_m") != std::string::npos, e.what());
  }
}

BOOST_AUTO_TEST_SUITE_END()
