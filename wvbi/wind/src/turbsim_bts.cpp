#include "wvbi/wind/turbsim_bts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <utility>
#include <stdexcept>

#include "meshio/atomic_file.hpp"
#include "wvbi/wind/site_model.hpp"

namespace wvbi::wind {

static_assert(std::endian::native == std::endian::little,
              "TurbSim .bts files are little-endian, read and written as the host's bytes");

namespace {

// Header (70 bytes): int16 id; int32 nz, ny, n_tower, steps; float32 dz, dy, dt, u_hub,
// hub_height, z_bottom, then (slope, offset) of u, v, w; int32 description length.
constexpr std::size_t kHeaderBytes = 2 + 4 * 4 + 12 * 4 + 4;
constexpr double kIntMin = -32768.0, kIntMax = 32767.0;

template <class T>
T take(const std::string& buf, std::size_t& pos) {
  T v;
  std::memcpy(&v, buf.data() + pos, sizeof v);
  pos += sizeof v;
  return v;
}
template <class T>
void put(std::string& buf, T v) {
  buf.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// Float32 slope and offset for values in [lo, hi] such that slope * v + offset stays inside the
// int16 range after rounding: the span uses 65534 of the 65535 steps, centred, which leaves room
// for the float32 rounding of both numbers.
void scaling(double lo, double hi, float& slope, float& offset) {
  if (!(hi > lo)) {  // a constant component: TurbSim's own choice, slope 1
    slope = 1.0F;
    offset = static_cast<float>(-lo);
    return;
  }
  slope = static_cast<float>(65534.0 / (hi - lo));
  offset = static_cast<float>(-0.5 - static_cast<double>(slope) * 0.5 * (lo + hi));
}

std::int16_t quantise(double v, float slope, float offset) {
  const double s = std::nearbyint(static_cast<double>(slope) * v + static_cast<double>(offset));
  return static_cast<std::int16_t>(std::clamp(s, kIntMin, kIntMax));
}

// The sorted distinct values of `v` and whether they are evenly spaced (relative 1e-6 of the
// spacing: coordinates come from a mesh generator or a YAML list, not from arithmetic that
// drifts).
std::vector<double> distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double a : v)
    if (out.empty() || std::abs(a - out.back()) > 1e-9 * std::max(1.0, std::abs(a))) out.push_back(a);
  return out;
}
double uniform_step(const std::vector<double>& v, const char* axis) {
  if (v.size() < 2) return 0;
  const double step = (v.back() - v.front()) / static_cast<double>(v.size() - 1);
  for (std::size_t i = 1; i < v.size(); ++i)
    if (std::abs(v[i] - v[i - 1] - step) > 1e-6 * step)
      throw std::invalid_argument(fmt::format(
          "a .bts grid needs evenly spaced points: the wind points' {} values {:g} and {:g} are "
          "{:g} m apart, the mean spacing is {:g} m", axis, v[i - 1], v[i], v[i] - v[i - 1], step));
  return step;
}

}  // namespace

double BtsFile::quantisation_bound(int c) const {
  const auto k = static_cast<std::size_t>(c);
  // Half an integer step: write_bts rounds slope * v + offset with the float32 slope and offset it
  // stores, so decoding with them loses only the rounding to an integer (plus double rounding,
  // far below it, allowed for by the second term).
  return (0.5 + std::ldexp(std::abs(offset[k]) + 32768.0, -40)) / slope[k];
}

BtsFile read_bts(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(io_error("cannot open the .bts file", path, errno));
  std::string buf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (buf.size() < kHeaderBytes)
    throw std::runtime_error(fmt::format("'{}' is not a TurbSim .bts file: {} bytes, shorter than "
                                         "the {}-byte header", path, buf.size(), kHeaderBytes));
  std::size_t pos = 0;
  BtsFile b;
  const auto id = take<std::int16_t>(buf, pos);
  if (id != 7 && id != 8)
    throw std::runtime_error(fmt::format(
        "'{}' is not a TurbSim full-field file: its id is {} (7 or 8 expected)", path, id));
  b.periodic = id == 8;
  b.nz = take<std::int32_t>(buf, pos);
  b.ny = take<std::int32_t>(buf, pos);
  b.n_tower = take<std::int32_t>(buf, pos);
  const auto steps = take<std::int32_t>(buf, pos);
  // Spacings, step and heights are float32 in the file: 0.1 s is stored as 0.100000001490116.
  // The shortest decimal that gives the same float32 ("0.1") is the value the writer meant.
  const auto decimal = [&] { return std::stod(fmt::format("{}", take<float>(buf, pos))); };
  b.dz_m = decimal();
  b.dy_m = decimal();
  b.dt_s = decimal();
  b.u_hub_mps = decimal();
  b.hub_height_m = decimal();
  b.z_bottom_m = decimal();
  for (std::size_t c = 0; c < 3; ++c) {
    b.slope[c] = take<float>(buf, pos);
    b.offset[c] = take<float>(buf, pos);
  }
  const auto desc = take<std::int32_t>(buf, pos);
  if (b.nz < 1 || b.ny < 1 || b.n_tower < 0 || steps < 1 || desc < 0)
    throw std::runtime_error(fmt::format("'{}': impossible .bts header: {} x {} grid, {} tower "
                                         "points, {} steps, description of {} bytes",
                                         path, b.ny, b.nz, b.n_tower, steps, desc));
  if (!(b.dt_s > 0) || !(b.dy_m > 0) || (b.nz > 1 && !(b.dz_m > 0)))
    throw std::runtime_error(fmt::format("'{}': the .bts header has dt = {:g} s, dy = {:g} m, "
                                         "dz = {:g} m (positive values expected)",
                                         path, b.dt_s, b.dy_m, b.dz_m));
  for (std::size_t c = 0; c < 3; ++c)
    if (!std::isfinite(b.slope[c]) || b.slope[c] == 0 || !std::isfinite(b.offset[c]))
      throw std::runtime_error(fmt::format("'{}': component {} has the scaling slope {:g}, offset "
                                           "{:g}", path, "uvw"[c], b.slope[c], b.offset[c]));
  const std::size_t points = static_cast<std::size_t>(b.ny) * static_cast<std::size_t>(b.nz);
  const std::size_t per_step = 3 * (points + static_cast<std::size_t>(b.n_tower));
  const std::size_t expected = kHeaderBytes + static_cast<std::size_t>(desc) +
                               2 * per_step * static_cast<std::size_t>(steps);
  if (buf.size() != expected)
    throw std::runtime_error(fmt::format(
        "'{}': {} bytes, but its header ({} x {} grid, {} tower points, {} steps) needs {}", path,
        buf.size(), b.ny, b.nz, b.n_tower, steps, expected));
  b.description.assign(buf, pos, static_cast<std::size_t>(desc));
  pos += static_cast<std::size_t>(desc);
  for (std::size_t c = 0; c < 3; ++c) {
    b.grid[c].resize(static_cast<Eigen::Index>(points), steps);
    b.tower[c].resize(b.n_tower, steps);
  }
  for (Eigen::Index k = 0; k < steps; ++k) {
    for (std::size_t p = 0; p < points + static_cast<std::size_t>(b.n_tower); ++p)
      for (std::size_t c = 0; c < 3; ++c) {
        const double v = (static_cast<double>(take<std::int16_t>(buf, pos)) - b.offset[c]) / b.slope[c];
        if (p < points)
          b.grid[c](static_cast<Eigen::Index>(p), k) = v;
        else
          b.tower[c](static_cast<Eigen::Index>(p - points), k) = v;
      }
  }
  return b;
}

void write_bts(const std::string& path, const BtsFile& b) {
  const std::size_t points = static_cast<std::size_t>(b.ny) * static_cast<std::size_t>(b.nz);
  if (points == 0 || b.steps() == 0)
    throw std::invalid_argument("a .bts file needs at least one grid point and one step");
  for (std::size_t c = 0; c < 3; ++c) {
    if (static_cast<std::size_t>(b.grid[c].rows()) != points || b.grid[c].cols() != b.steps() ||
        b.tower[c].rows() != b.n_tower || (b.n_tower > 0 && b.tower[c].cols() != b.steps()))
      throw std::invalid_argument(fmt::format(".bts component {}: the arrays do not match the "
                                              "{} x {} grid and {} tower points", "uvw"[c], b.ny,
                                              b.nz, b.n_tower));
    if (!b.grid[c].allFinite() || !b.tower[c].allFinite())
      throw std::invalid_argument(fmt::format(".bts component {} has a non-finite value", "uvw"[c]));
  }
  if (b.steps() > std::numeric_limits<std::int32_t>::max() || b.description.size() > 100000)
    throw std::invalid_argument(".bts: too many steps or too long a description");
  std::array<float, 3> slope{}, offset{};
  for (std::size_t c = 0; c < 3; ++c) {
    double lo = b.grid[c].minCoeff(), hi = b.grid[c].maxCoeff();
    if (b.n_tower > 0) {
      lo = std::min(lo, b.tower[c].minCoeff());
      hi = std::max(hi, b.tower[c].maxCoeff());
    }
    scaling(lo, hi, slope[c], offset[c]);
  }
  std::string out;
  const std::size_t per_step = 3 * (points + static_cast<std::size_t>(b.n_tower));
  out.reserve(kHeaderBytes + b.description.size() + 2 * per_step * static_cast<std::size_t>(b.steps()));
  put<std::int16_t>(out, b.periodic ? 8 : 7);
  put<std::int32_t>(out, b.nz);
  put<std::int32_t>(out, b.ny);
  put<std::int32_t>(out, b.n_tower);
  put<std::int32_t>(out, static_cast<std::int32_t>(b.steps()));
  for (double v : {b.dz_m, b.dy_m, b.dt_s, b.u_hub_mps, b.hub_height_m, b.z_bottom_m})
    put<float>(out, static_cast<float>(v));
  for (std::size_t c = 0; c < 3; ++c) {
    put<float>(out, slope[c]);
    put<float>(out, offset[c]);
  }
  put<std::int32_t>(out, static_cast<std::int32_t>(b.description.size()));
  out += b.description;
  for (Eigen::Index k = 0; k < b.steps(); ++k) {
    for (std::size_t p = 0; p < points; ++p)
      for (std::size_t c = 0; c < 3; ++c)
        put<std::int16_t>(out, quantise(b.grid[c](static_cast<Eigen::Index>(p), k), slope[c], offset[c]));
    for (Eigen::Index p = 0; p < b.n_tower; ++p)
      for (std::size_t c = 0; c < 3; ++c)
        put<std::int16_t>(out, quantise(b.tower[c](p, k), slope[c], offset[c]));
  }
  write_file_atomically(path, out);
}

BtsFile wind_to_bts(const WindFile& w, const std::string& description) {
  const auto n = static_cast<std::size_t>(w.x.size());
  if (n == 0) throw std::invalid_argument("the wind field has no points");
  if (w.t.size() < 2) throw std::invalid_argument("the wind field has fewer than 2 samples");
  const double dt = (w.t(w.t.size() - 1) - w.t(0)) / static_cast<double>(w.t.size() - 1);
  for (Eigen::Index k = 1; k < w.t.size(); ++k)
    if (std::abs(w.t(k) - w.t(k - 1) - dt) > 1e-6 * dt)
      throw std::invalid_argument("a .bts file needs evenly spaced samples; the wind field's are not");
  const std::vector<double> xs = distinct({w.x.data(), w.x.data() + n});
  const std::vector<double> zs = distinct({w.z.data(), w.z.data() + n});
  if (xs.size() * zs.size() != n)
    throw std::invalid_argument(fmt::format(
        "the {} wind points are not a rectangular grid in (x, z): they have {} distinct x and {} "
        "distinct z values ({} grid points); a .bts file holds a full grid only", n, xs.size(),
        zs.size(), xs.size() * zs.size()));
  const double dy = uniform_step(xs, "x"), dz = uniform_step(zs, "z");
  if (xs.size() < 2)
    throw std::invalid_argument("a .bts grid needs at least 2 points across the flow (distinct x)");
  const auto index_of = [](const std::vector<double>& v, double a) {
    const auto it = std::lower_bound(v.begin(), v.end(), a - 1e-9 * std::max(1.0, std::abs(a)));
    return static_cast<std::size_t>(it - v.begin());
  };
  BtsFile b;
  b.ny = static_cast<int>(xs.size());
  b.nz = static_cast<int>(zs.size());
  b.dy_m = dy;
  b.dz_m = zs.size() > 1 ? dz : dy;  // one row: the vertical spacing is unused, write dy
  b.dt_s = dt;
  b.z_bottom_m = zs.front();
  b.hub_height_m = 0.5 * (zs.front() + zs.back());
  b.description = description;
  const Eigen::Index steps = w.t.size();
  for (auto& g : b.grid) g.resize(static_cast<Eigen::Index>(n), steps);
  for (auto& g : b.tower) g.resize(0, steps);
  std::vector<char> filled(n, 0);
  const double x_center = 0.5 * (xs.front() + xs.back());
  double hub_distance = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < n; ++j) {
    // Y_t = -(x - x_center): iy = 0 (Y_t = -width/2) is the largest x.
    const std::size_t iy = xs.size() - 1 - index_of(xs, w.x(static_cast<Eigen::Index>(j)));
    const std::size_t iz = index_of(zs, w.z(static_cast<Eigen::Index>(j)));
    const std::size_t row = iz * xs.size() + iy;
    if (filled[row])
      throw std::invalid_argument(fmt::format("two wind points at x = {:g} m, z = {:g} m",
                                              w.x(static_cast<Eigen::Index>(j)),
                                              w.z(static_cast<Eigen::Index>(j))));
    filled[row] = 1;
    const auto r = static_cast<Eigen::Index>(row), jj = static_cast<Eigen::Index>(j);
    b.grid[0].row(r) = w.u_tot.row(jj);
    b.grid[1].row(r) = -w.v_tot.row(jj);
    b.grid[2].row(r) = w.w_tot.row(jj);
    // TurbSim's "hub" speed: the mean wind at the point nearest the grid centre.
    const double d = std::hypot(w.x(jj) - x_center, w.z(jj) - b.hub_height_m);
    if (d < hub_distance) {
      hub_distance = d;
      b.u_hub_mps = w.U(jj);
    }
  }
  return b;
}

namespace {

// The grid rows [first, first + count) that bts_to_wind maps: all, or the one nearest to z_m.
std::pair<int, int> mapped_rows(const BtsFile& b, const BtsPlacement& pl, const std::string& source) {
  if (!pl.z_m) return {0, b.nz};
  const double dz = b.dz_m > 0 ? b.dz_m : b.dy_m;  // one row: its spacing is unused
  const double z_bottom = b.z_bottom_m + pl.z_offset_m;
  const double at = std::round((*pl.z_m - z_bottom) / dz);
  const int row = static_cast<int>(std::clamp(at, 0.0, static_cast<double>(b.nz - 1)));
  const double z_row = z_bottom + row * dz;
  if (!(std::abs(*pl.z_m - z_row) <= 0.5 * dz * (1 + 1e-9)))
    throw std::invalid_argument(fmt::format(
        "'{}': bts.z_m = {:g} m is outside the grid's {} row(s) at z = {:g} ... {:g} m (Z_t + "
        "z_offset_m, every {:g} m)", source, *pl.z_m, b.nz, z_bottom,
        z_bottom + (b.nz - 1) * dz, dz));
  return {row, 1};
}

}  // namespace

WindFile bts_to_wind(const BtsFile& b, const BtsPlacement& pl, const std::string& source) {
  WindFile w;
  const Eigen::Index steps = b.steps();
  const auto [first_row, rows] = mapped_rows(b, pl, source);
  const auto n = static_cast<Eigen::Index>(b.ny) * rows;
  w.t = Eigen::VectorXd::LinSpaced(steps, 0.0, static_cast<double>(steps - 1) * b.dt_s);
  w.x.resize(n);
  w.z.resize(n);
  w.U.resize(n);
  w.lag_s = Eigen::VectorXd::Zero(n);
  w.u_tot.resize(n, steps);
  w.v_tot.resize(n, steps);
  w.w_tot.resize(n, steps);
  // Sorted by x then z: iy runs from the largest x down, so walk it backwards.
  Eigen::Index j = 0;
  Eigen::VectorXd mean_uy(n), mean_ux(n);
  for (int iy = b.ny - 1; iy >= 0; --iy)
    for (int iz = first_row; iz < first_row + rows; ++iz, ++j) {
      const Eigen::Index row = static_cast<Eigen::Index>(iz) * b.ny + iy;
      const double y_t = (static_cast<double>(iy) - 0.5 * static_cast<double>(b.ny - 1)) * b.dy_m;
      w.x(j) = pl.x_center_m - y_t;
      w.z(j) = b.z_bottom_m + static_cast<double>(iz) * b.dz_m + pl.z_offset_m;
      w.node_id.push_back(j);
      w.u_tot.row(j) = b.grid[0].row(row);
      w.v_tot.row(j) = -b.grid[1].row(row);
      w.w_tot.row(j) = b.grid[2].row(row);
      mean_uy(j) = w.u_tot.row(j).mean();
      mean_ux(j) = w.v_tot.row(j).mean();
      w.U(j) = std::hypot(mean_uy(j), mean_ux(j));
    }
  // β is the angle between +x and the mean wind (conventions.md): from the record's mean flow
  // over the whole grid unless the placement gives it.
  double beta = pl.beta_deg ? *pl.beta_deg
                            : std::atan2(mean_uy.mean(), mean_ux.mean()) * 180.0 / 3.14159265358979323846;
  if (!(beta >= 0 && beta <= 180))
    throw std::invalid_argument(fmt::format(
        "'{}': the mean wind blows towards -y (beta = {:.6g} deg, outside [0, 180]); the deck "
        "axes expect the across-deck wind towards +y (docs/conventions.md)", source, beta));
  w.config.beta_deg = beta;
  w.config.dt_s = b.dt_s;
  w.config.samples = steps;
  w.config.duration_s = static_cast<double>(steps) * b.dt_s;
  w.config.points.x.assign(w.x.data(), w.x.data() + n);
  w.config.points.z.assign(w.z.data(), w.z.data() + n);
  w.config.points.from = source;
  sincos_deg(beta, w.sin_beta, w.cos_beta);
  w.v_hat_sign = 1.0;
  return w;
}

bool looks_like_bts(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[kHeaderBytes];
  if (!in.read(head, kHeaderBytes)) return false;
  std::int16_t id;
  std::memcpy(&id, head, sizeof id);
  if (id != 7 && id != 8) return false;
  std::int32_t nz, ny, nt, steps, desc;
  std::memcpy(&nz, head + 2, 4);
  std::memcpy(&ny, head + 6, 4);
  std::memcpy(&nt, head + 10, 4);
  std::memcpy(&steps, head + 14, 4);
  std::memcpy(&desc, head + kHeaderBytes - 4, 4);
  if (nz < 1 || ny < 1 || nt < 0 || steps < 1 || desc < 0) return false;
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  return !ec && size == kHeaderBytes + static_cast<std::uint64_t>(desc) +
                            6ULL * (static_cast<std::uint64_t>(ny) * static_cast<std::uint64_t>(nz) +
                                    static_cast<std::uint64_t>(nt)) * static_cast<std::uint64_t>(steps);
}

}  // namespace wvbi::wind
