// TurbSim .bts files (wvbi/wind/turbsim_bts.hpp): a write-read round trip changes no value by
// more than the int16 quantisation the format implies (the error is printed), the header is the
// 70-byte layout of the TurbSim user guide, the wind field maps to TurbSim axes and back, and a
// set of points that is not a grid is refused saying why.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "wvbi/wind/turbsim_bts.hpp"

namespace {
using namespace wvbi;
namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("wvbi_test_bts_" + std::to_string(::getpid()) + "_" + name);
}

// A wind field on an nx × nz grid (x every 5 m from 100 m, z every 4 m from 30 m), points sorted
// by x then z as the wind stage stores them; smooth, distinct values per point and component.
wind::WindFile grid_field(int nx, int nz, Eigen::Index steps, double beta_deg = 90) {
  wind::WindFile w;
  const Eigen::Index n = nx * nz;
  w.t = Eigen::VectorXd::LinSpaced(steps, 0.0, 0.05 * static_cast<double>(steps - 1));
  w.x.resize(n);
  w.z.resize(n);
  w.U.resize(n);
  w.lag_s = Eigen::VectorXd::Zero(n);
  w.u_tot.resize(n, steps);
  w.v_tot.resize(n, steps);
  w.w_tot.resize(n, steps);
  const double b = beta_deg * M_PI / 180;
  Eigen::Index j = 0;
  for (int ix = 0; ix < nx; ++ix)
    for (int iz = 0; iz < nz; ++iz, ++j) {
      w.x(j) = 100.0 + 5.0 * ix;
      w.z(j) = 30.0 + 4.0 * iz;
      w.U(j) = 20.0 + 0.1 * w.z(j);
      w.node_id.push_back(j);
      for (Eigen::Index k = 0; k < steps; ++k) {
        const double s = std::sin(0.37 * static_cast<double>(k) + 0.9 * static_cast<double>(j));
        w.u_tot(j, k) = w.U(j) * std::sin(b) + 3.0 * s;
        w.v_tot(j, k) = w.U(j) * std::cos(b) + 2.0 * std::cos(0.21 * static_cast<double>(k) + j);
        w.w_tot(j, k) = 1.5 * s * s - 0.7;
      }
    }
  w.config.beta_deg = beta_deg;
  return w;
}

double max_abs_diff(const h5::RowMatrix& a, const h5::RowMatrix& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(turbsim_bts)

BOOST_AUTO_TEST_CASE(round_trip_within_the_int16_quantisation) {
  const wind::WindFile w = grid_field(7, 3, 400, 60.0);
  const wind::BtsFile b = wind::wind_to_bts(w, "round trip");
  BOOST_TEST(b.ny == 7);
  BOOST_TEST(b.nz == 3);
  BOOST_TEST(b.dy_m == 5.0);
  BOOST_TEST(b.dz_m == 4.0);
  BOOST_TEST(b.z_bottom_m == 30.0);
  const fs::path p = temp("rt.bts");
  wind::write_bts(p.string(), b);
  // Header 70 bytes + description + 3 int16 per point per step, no tower.
  BOOST_TEST(fs::file_size(p) == 70u + 10u + 2u * 3u * 21u * 400u);
  const wind::BtsFile r = wind::read_bts(p.string());
  BOOST_TEST(r.description == "round trip");
  BOOST_TEST(!r.periodic);
  BOOST_TEST(r.steps() == 400);
  BOOST_TEST(std::abs(r.dt_s - 0.05) < 1e-7);  // float32 in the file
  for (int c = 0; c < 3; ++c) {
    const double err = max_abs_diff(r.grid[static_cast<std::size_t>(c)], b.grid[static_cast<std::size_t>(c)]);
    const double bound = r.quantisation_bound(c);
    const double range = b.grid[static_cast<std::size_t>(c)].maxCoeff() - b.grid[static_cast<std::size_t>(c)].minCoeff();
    BOOST_TEST_MESSAGE("component " << "uvw"[c] << ": max |read - written| = " << err
                       << " m/s, bound " << bound << " m/s (range " << range << " m/s / 65534 / 2 = "
                       << range / 65534 / 2 << ")");
    BOOST_TEST(err <= bound);
    BOOST_TEST(bound <= 1.001 * range / 65534 / 2);  // the full int16 range is used
  }
  // Back to the wind field, placed where it came from: same points, same velocities.
  wind::BtsPlacement at;
  at.x_center_m = 115.0;
  const wind::WindFile back = wind::bts_to_wind(r, at, p.string());
  BOOST_TEST(back.x.size() == w.x.size());
  BOOST_TEST((back.x - w.x).cwiseAbs().maxCoeff() < 1e-5);
  BOOST_TEST((back.z - w.z).cwiseAbs().maxCoeff() < 1e-5);
  BOOST_TEST(max_abs_diff(back.u_tot, w.u_tot) <= r.quantisation_bound(0));
  BOOST_TEST(max_abs_diff(back.v_tot, w.v_tot) <= r.quantisation_bound(1));
  BOOST_TEST(max_abs_diff(back.w_tot, w.w_tot) <= r.quantisation_bound(2));
  // β from the record's mean flow: the test field's mean direction is 60° (its fluctuations
  // have a small non-zero mean over 400 samples).
  BOOST_TEST_MESSAGE("beta from the mean flow: " << back.config.beta_deg << " deg (field made at 60)");
  BOOST_TEST(std::abs(back.config.beta_deg - 60.0) < 1.0);
  at.beta_deg = 60.0;
  BOOST_TEST(wind::bts_to_wind(r, at, "x").config.beta_deg == 60.0);
  fs::remove(p);
}

BOOST_AUTO_TEST_CASE(turbsim_axes_and_grid_order) {
  // TurbSim: grid index iy = 0 at Y_t = -width/2, i.e. the largest deck x (Y_t = -(x - x_c));
  // v_t = -v_tot (Y_t points to -x); u_t = u_tot (X_t = +y, downwind for the across-deck wind).
  const wind::WindFile w = grid_field(4, 2, 8);
  const wind::BtsFile b = wind::wind_to_bts(w, "");
  // Point of largest x (ix = 3) and lowest z is the first grid row; its velocities:
  const Eigen::Index j = 3 * 2 + 0;
  BOOST_TEST(b.grid[0](0, 5) == w.u_tot(j, 5));
  BOOST_TEST(b.grid[1](0, 5) == -w.v_tot(j, 5));
  BOOST_TEST(b.grid[2](0, 5) == w.w_tot(j, 5));
  // Row iz * ny + iy: the second height of the smallest x (ix = 0) is row 1 * 4 + 3.
  BOOST_TEST(b.grid[0](7, 2) == w.u_tot(1, 2));
  BOOST_TEST(b.hub_height_m == 32.0);
}

BOOST_AUTO_TEST_CASE(header_is_the_documented_layout) {
  const wind::BtsFile b = wind::wind_to_bts(grid_field(3, 2, 5), "abc");
  const fs::path p = temp("hdr.bts");
  wind::write_bts(p.string(), b);
  std::ifstream in(p, std::ios::binary);
  std::string buf((std::istreambuf_iterator<char>(in)), {});
  std::int16_t id;
  std::int32_t nz, ny, ntwr, nt, nchar;
  float dz, dy, dt;
  std::memcpy(&id, buf.data(), 2);
  std::memcpy(&nz, buf.data() + 2, 4);
  std::memcpy(&ny, buf.data() + 6, 4);
  std::memcpy(&ntwr, buf.data() + 10, 4);
  std::memcpy(&nt, buf.data() + 14, 4);
  std::memcpy(&dz, buf.data() + 18, 4);
  std::memcpy(&dy, buf.data() + 22, 4);
  std::memcpy(&dt, buf.data() + 26, 4);
  std::memcpy(&nchar, buf.data() + 66, 4);
  BOOST_TEST(id == 7);  // not periodic
  BOOST_TEST(nz == 2);
  BOOST_TEST(ny == 3);
  BOOST_TEST(ntwr == 0);
  BOOST_TEST(nt == 5);
  BOOST_TEST(dz == 4.0F);
  BOOST_TEST(dy == 5.0F);
  BOOST_TEST(dt == 0.05F);
  BOOST_TEST(nchar == 3);
  BOOST_TEST(buf.substr(70, 3) == "abc");
  BOOST_TEST(wind::looks_like_bts(p.string()));
  // A truncated file is refused with the sizes.
  { std::ofstream(p, std::ios::binary) << buf.substr(0, buf.size() - 2); }
  BOOST_TEST(!wind::looks_like_bts(p.string()));
  try {
    (void)wind::read_bts(p.string());
    BOOST_FAIL("a truncated file was read");
  } catch (const std::runtime_error& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("needs") != std::string::npos);
  }
  { std::ofstream(p, std::ios::binary) << std::string(100, '\0'); }
  BOOST_CHECK_THROW((void)wind::read_bts(p.string()), std::runtime_error);
  fs::remove(p);
}

BOOST_AUTO_TEST_CASE(points_off_a_grid_are_refused_saying_why) {
  wind::WindFile w = grid_field(4, 2, 6);
  w.x(3) += 1.0;  // one point moved: 5 distinct x values
  try {
    (void)wind::wind_to_bts(w, "");
    BOOST_FAIL("not a grid, but written");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("not a rectangular grid") != std::string::npos);
  }
  w = grid_field(4, 1, 6);
  w.x(3) += 1.0;  // uneven spacing along the deck
  try {
    (void)wind::wind_to_bts(w, "");
    BOOST_FAIL("uneven, but written");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("evenly spaced") != std::string::npos);
  }
  w = grid_field(4, 1, 6);
  w.u_tot(2, 3) = std::nan("");
  BOOST_CHECK_THROW(wind::write_bts(temp("nan.bts").string(), wind::wind_to_bts(w, "")),
                    std::invalid_argument);
  BOOST_TEST(!fs::exists(temp("nan.bts")));
}

BOOST_AUTO_TEST_SUITE_END()
