// Reading the road block (docs/road.md). All errors are collected with file:line:col.
#include "wvbi/road/road_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "meshio/config_reader.hpp"

namespace wvbi::road {

using config::ConfigReader;

namespace {

constexpr const char* kClasses = "ABCDEFGH";

// A pair [a, b] of numbers, with a < b if `increasing`.
bool read_pair(ConfigReader& r, const std::string& key, double& a, double& b, bool increasing,
               config::Range range, const char* what) {
  if (!r.has(key)) {
    r.raw(key);
    r.error(key, fmt::format("missing: give {}", what));
    return false;
  }
  const auto v = r.numbers(key, range);
  if (v.size() != 2) {
    if (!v.empty()) r.error(key, fmt::format("expected {} (2 numbers), got {}", what, v.size()));
    return false;
  }
  if (increasing && !(v[0] < v[1])) {
    r.error(key, fmt::format("expected {}: the first value must be less than the second", what));
    return false;
  }
  a = v[0];
  b = v[1];
  return true;
}

}  // namespace

double iso8608_gd_n0(const std::string& cls) {
  if (cls.size() != 1) return 0.0;
  for (int k = 0; k < 8; ++k)
    if (cls[0] == kClasses[k]) return 16e-6 * std::pow(4.0, k);
  return 0.0;
}

const char* correlation_name(LineCorrelation c) {
  switch (c) {
    case LineCorrelation::isotropic: return "isotropic";
    case LineCorrelation::paper_eq15b: return "paper-eq15b";
    case LineCorrelation::independent: return "independent";
  }
  return "?";
}

std::int64_t RoadConfig::bins() const {
  return static_cast<std::int64_t>(std::floor((n_max_cpm - n_min_cpm) / dn_cpm + 1e-9)) + 1;
}

std::int64_t RoadConfig::fft_length() const { return std::llround(1.0 / (dn_cpm * dx_m)); }

std::int64_t RoadConfig::samples() const {
  const double span = deck_x_end_m + approach_after_m - x_first_m();
  return static_cast<std::int64_t>(std::ceil(span / dx_m - 1e-9)) + 1;
}

RoadConfig parse_road_config(const YAML::Node& node, const std::string& file, Diagnostics& diag) {
  RoadConfig c;
  ConfigReader top(node, file, diag, "road");

  // Roughness level: an ISO 8608 class or G_d(n0) itself, exactly one of them.
  const bool has_class = top.has("class"), has_gd = top.has("gd_n0_m3");
  if (has_class && has_gd) {
    top.raw("gd_n0_m3");
    top.error("gd_n0_m3", "give either class or gd_n0_m3, not both");
  }
  if (!has_class && !has_gd) {
    top.error("class",
              "missing: give the ISO 8608 class (A..H; A: G_d(n0) = 16e-6 m^3, x4 per class) or "
              "gd_n0_m3");
  }
  if (has_class) {
    c.iso_class = top.choice("class", {"A", "B", "C", "D", "E", "F", "G", "H"});
    if (!c.iso_class.empty()) c.gd_n0_m3 = iso8608_gd_n0(c.iso_class);
  } else if (has_gd) {
    c.gd_n0_m3 = top.number("gd_n0_m3", config::positive());
  }
  c.n0_cpm = top.number("n0_cpm", 0.1, config::positive());
  // Eq. (16) in closed form needs w > 0 (docs/road.md); ISO 8608 uses w = 2.
  c.waviness = top.number("waviness", 2.0, {0.0, 6.0, true, false});
  c.n_min_cpm = top.number("n_min_cpm", 6.3e-4, config::positive());
  c.n_max_cpm = top.number("n_max_cpm", 20.0, config::positive());
  c.dn_cpm = top.number("dn_cpm", 1e-4, config::positive());
  c.dx_m = top.number("dx_m", 0.01, config::positive());
  const bool band_ok = std::isfinite(c.n_min_cpm) && std::isfinite(c.n_max_cpm) &&
                       std::isfinite(c.dn_cpm) && std::isfinite(c.dx_m);
  if (band_ok && !(c.n_min_cpm < c.n_max_cpm))
    top.error("n_max_cpm", fmt::format("the band [n_min_cpm, n_max_cpm] = [{:g}, {:g}] is empty",
                                       c.n_min_cpm, c.n_max_cpm));
  if (band_ok && c.n_max_cpm > 0.5 / c.dx_m)
    top.error("n_max_cpm",
              fmt::format("{:g} cycles/m is above the Nyquist frequency 1/(2 dx_m) = {:g} of the "
                          "sample spacing: reduce n_max_cpm or dx_m",
                          c.n_max_cpm, 0.5 / c.dx_m));
  if (band_ok) {
    // The inverse FFT has the resolution of the frequencies: N dx = 1/dn exactly.
    const double n = 1.0 / (c.dn_cpm * c.dx_m);
    if (std::abs(n - std::round(n)) > 1e-6 || n < 4 || n > 1e9)
      top.error("dn_cpm",
                fmt::format("the record length 1/dn_cpm = {:g} m must be a whole number (4 .. "
                            "1e9) of sample spacings dx_m = {:g} m",
                            1.0 / c.dn_cpm, c.dx_m));
  }

  read_pair(top, "deck_x_m", c.deck_x_start_m, c.deck_x_end_m, true, {},
            "[x_start, x_end] of the deck in SP x");
  read_pair(top, "approach_m", c.approach_before_m, c.approach_after_m, false,
            config::non_negative(),
            "[before, after]: the approach slab lengths before x_start and after x_end");
  {
    ConfigReader w = top.child("wheel_lines");
    if (!top.has("wheel_lines"))
      top.error("wheel_lines", "missing: give {half_spacing_m: b} (paper: b = 1.1 m)");
    c.centre_y_m = w.number("centre_y_m", 0.0);
    c.half_spacing_m = w.number("half_spacing_m", config::positive());
    const std::string corr =
        w.choice("correlation", {"isotropic", "paper-eq15b", "independent"}, "isotropic");
    if (corr == "paper-eq15b") c.correlation = LineCorrelation::paper_eq15b;
    if (corr == "independent") c.correlation = LineCorrelation::independent;
    w.finish();
  }
  c.slope = top.boolean("slope", true);
  if (top.has("seed")) {
    c.has_seed = true;
    c.seed = static_cast<std::uint64_t>(top.integer("seed", config::non_negative()));
  }
  c.record = top.integer("record", 0, config::non_negative());
  top.finish();

  if (band_ok && std::isfinite(c.deck_x_start_m) && c.deck_x_end_m > c.deck_x_start_m) {
    const double span = c.deck_x_end_m + c.approach_after_m - c.x_first_m();
    // Beyond one record length the profile would repeat itself.
    if (span >= 1.0 / c.dn_cpm)
      top.error("dn_cpm", fmt::format("the profile ({:g} m with the approaches) must be shorter "
                                      "than the record length 1/dn_cpm = {:g} m, or it repeats "
                                      "itself: reduce dn_cpm",
                                      span, 1.0 / c.dn_cpm));
  }
  return c;
}

YAML::Node canonical_yaml(const RoadConfig& c) {
  // Keys in sorted order so that the text (and its hash) is canonical.
  YAML::Node n(YAML::NodeType::Map);
  auto pair = [](double a, double b) {
    YAML::Node s(YAML::NodeType::Sequence);
    s.push_back(a);
    s.push_back(b);
    s.SetStyle(YAML::EmitterStyle::Flow);
    return s;
  };
  n["approach_m"] = pair(c.approach_before_m, c.approach_after_m);
  if (!c.iso_class.empty()) n["class"] = c.iso_class;
  n["deck_x_m"] = pair(c.deck_x_start_m, c.deck_x_end_m);
  n["dn_cpm"] = c.dn_cpm;
  n["dx_m"] = c.dx_m;
  if (c.iso_class.empty()) n["gd_n0_m3"] = c.gd_n0_m3;
  n["n0_cpm"] = c.n0_cpm;
  n["n_max_cpm"] = c.n_max_cpm;
  n["n_min_cpm"] = c.n_min_cpm;
  n["record"] = c.record;
  if (c.has_seed) n["seed"] = c.seed;
  n["slope"] = c.slope;
  n["waviness"] = c.waviness;
  YAML::Node w(YAML::NodeType::Map);
  w["centre_y_m"] = c.centre_y_m;
  w["correlation"] = std::string(correlation_name(c.correlation));
  w["half_spacing_m"] = c.half_spacing_m;
  n["wheel_lines"] = w;
  return n;
}

}  // namespace wvbi::road
