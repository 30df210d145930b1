// Reading the wind block (docs/wind.md). All errors are collected with file:line:col.
#include "wvbi/wind/wind_config.hpp"
#include "meshio/tolerances.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include "meshio/config_reader.hpp"
#include "meshio/path_probe.hpp"

namespace wvbi::wind {

using config::ConfigReader;

namespace {

// Bounds that keep every derived quantity finite (issue 10), far beyond any real site: a
// structure within ±1000 km of its origin, up to 10 km high; turbulence intensities and their
// ratios at most 5 (real ones are below 1; 1e300 gave an all-NaN field).
constexpr double kMaxAbsX_m = 1e6;
constexpr double kMaxZ_m = 1e4;
constexpr double kMaxIntensity = 5.0;
// The FFT length: 2^31 samples are 8 months at dt = 0.01 s; the memory estimate of
// generate_gp_field refuses most fields long before this.
constexpr double kMaxSamples = 2147483648.0;

PerComponent three(ConfigReader& r, const std::string& key, const PerComponent& fallback,
                   config::Range range) {
  if (!r.has(key)) {
    r.raw(key);
    return fallback;
  }
  const auto v = r.numbers(key, range);
  if (v.size() != kComponents) {
    r.error(key, fmt::format("expected 3 values [u, v, w], got {}", v.size()));
    return fallback;
  }
  return {v[0], v[1], v[2]};
}

int terrain_category(ConfigReader& r) {
  const YAML::Node n = r.raw("terrain_category");
  if (!n.IsDefined() || n.IsNull()) {
    r.error("terrain_category", "missing: give one of 0, I, II, III, IV");
    return 2;
  }
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  static const std::vector<std::string> roman = {"0", "I", "II", "III", "IV"};
  for (int i = 0; i < 5; ++i)
    if (s == roman[static_cast<std::size_t>(i)] || s == std::to_string(i)) return i;
  r.error("terrain_category", fmt::format("unknown terrain category '{}': expected one of 0, I, "
                                          "II, III, IV (EN 1991-1-4 Table 4.1)",
                                          s));
  return 2;
}

void parse_points(ConfigReader& top, const std::filesystem::path& base_dir, PointSource& p) {
  const YAML::Node n = top.raw("points");
  if (!n.IsDefined() || n.IsNull()) {
    top.error("points",
              "missing: give a list of [x_m, z_m] pairs or {from: FILE_OR_STEP, set: NAME}");
    return;
  }
  if (n.IsSequence()) {
    for (const auto& item : n) {
      if (!item.IsSequence() || item.size() != 2) {
        top.diagnostics().error(config::location_of(item, top.file()),
                                "points: each point is a pair [x_m, z_m]");
        continue;
      }
      try {
        const double x = item[0].as<double>(), z = item[1].as<double>();
        // Bounded so that every distance and lag derived from them stays finite (x = 1.7e308
        // overflowed x_i - x_j to infinity and crashed the coherence envelope).
        if (!std::isfinite(x) || !std::isfinite(z) || z <= 0 || std::abs(x) > kMaxAbsX_m ||
            z > kMaxZ_m) {
          top.diagnostics().error(
              config::location_of(item, top.file()),
              fmt::format("points: x must be within ±{:g} m and the height z in (0, {:g}] m "
                          "(above ground)",
                          kMaxAbsX_m, kMaxZ_m));
          continue;
        }
        p.x.push_back(x);
        p.z.push_back(z);
      } catch (const YAML::Exception&) {
        top.diagnostics().error(config::location_of(item, top.file()),
                                "points: expected two numbers [x_m, z_m]");
      }
    }
    if (p.x.empty()) top.error("points", "the list of points is empty");
    return;
  }
  ConfigReader r(n, top.file(), top.diagnostics(), "points");
  p.from = r.string("from");
  p.set = r.string("set");
  p.ground_z_m = r.number("ground_z_m", 0.0, {-kMaxZ_m, kMaxZ_m});
  r.finish();
  if (p.from.empty()) return;
  const std::filesystem::path candidate = base_dir / p.from;
  const bool looks_like_file = candidate.extension() == ".h5" || candidate.extension() == ".hdf5";
  const PathProbe probe = probe_path(candidate);
  if (probe.is_file()) {
    p.file = candidate;
  } else if (probe.kind == PathKind::inaccessible) {
    r.error("from", path_problem(candidate, probe));
  } else if (looks_like_file) {
    r.error("from", fmt::format("file '{}' does not exist", candidate.string()));
  } else {
    p.from_step = true;  // a pipeline step; the engine supplies its output file
  }
}

void read_table(ConfigReader& r, SpectrumConfig& s) {
  std::ifstream in(s.table_file);
  if (!in) {
    r.error("file", fmt::format("cannot open '{}'", s.table_file.string()));
    return;
  }
  std::string line;
  std::size_t lineno = 0;
  Diagnostics& diag = r.diagnostics();
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ls(line);
    double f = 0, su = 0, sv = 0, sw = 0;
    if (!(ls >> f >> su >> sv >> sw)) {
      if (s.table_f.empty() &&
          std::isalpha(static_cast<unsigned char>(line[line.find_first_not_of(" \t")])))
        continue;  // header line
      diag.error({s.table_file.string(), lineno, 1}, "expected 4 numbers: f_hz, S_u, S_v, S_w");
      continue;
    }
    if (f <= 0 || su < 0 || sv < 0 || sw < 0 || (!s.table_f.empty() && f <= s.table_f.back())) {
      diag.error({s.table_file.string(), lineno, 1},
                 "frequencies must be > 0 and strictly increasing, spectra >= 0");
      continue;
    }
    s.table_f.push_back(f);
    s.table_s[0].push_back(su);
    s.table_s[1].push_back(sv);
    s.table_s[2].push_back(sw);
  }
  if (s.table_f.size() < 2)
    diag.error({s.table_file.string(), 0, 0}, "a spectrum table needs at least 2 rows");
}

}  // namespace

WindConfig parse_wind_config(const YAML::Node& node, const std::string& file,
                             const std::filesystem::path& base_dir, Diagnostics& diag) {
  WindConfig c;
  ConfigReader top(node, file, diag, "wind");
  parse_points(top, base_dir, c.points);
  c.beta_deg = top.number("beta_deg", {0.0, 360.0, false, true});

  {
    ConfigReader r = top.child("profile");
    if (const auto m = r.choice("model", kProfileModels)) {
      c.profile.model = *m;
      c.profile.model_given = true;
    }
    ProfileConfig& p = c.profile;
    if (p.model == ProfileModel::log) p.z0_m = r.number("z0_m", config::positive());
    if (p.model == ProfileModel::en1991) {
      p.terrain_category = terrain_category(r);
      static const double z0[] = {0.003, 0.01, 0.05, 0.3, 1.0};
      p.z0_m = z0[p.terrain_category];
      p.orography_factor = r.number("orography_factor", 1.0, config::positive());
    }
    if (p.model == ProfileModel::power) p.alpha = r.number("exponent", config::positive());
    const bool basic = p.model == ProfileModel::en1991 && r.has("basic_speed_mps");
    if (basic) {
      p.use_basic_speed = true;
      p.basic_speed_mps = r.number("basic_speed_mps", config::positive());
      if (r.has("reference_speed_mps"))
        r.error("reference_speed_mps",
                "give either basic_speed_mps or reference_speed_mps, not both");
    } else if (p.model_given) {
      p.reference_speed_mps = r.number("reference_speed_mps", config::positive());
      const YAML::Node h = r.raw("reference_height_m");
      if (h.IsDefined() && h.IsScalar() && h.Scalar() == "lowest") {
        p.reference_lowest = true;
      } else {
        p.reference_height_m = r.number("reference_height_m", config::positive());
      }
    }
    r.finish();
  }
  {
    ConfigReader r = top.child("turbulence");
    TurbulenceConfig& t = c.turbulence;
    t.intensity = r.choice("intensity", kIntensityModels, IntensityModel::log_law);
    if (c.profile.model == ProfileModel::power) {
      // Eq. (22) and the EN 1991-1-4 length scale need a roughness length, which a power law
      // does not have: it is given here (required with intensity: log-law).
      if (t.intensity == IntensityModel::log_law)
        t.z0_m = r.number("z0_m", config::positive());
      else
        t.z0_m = r.number("z0_m", 0.0, config::non_negative());
    } else {
      t.z0_m = c.profile.z0_m;
    }
    if (t.intensity == IntensityModel::log_law) {
      t.ratios = three(r, "ratios", t.ratios, {0.0, kMaxIntensity, true, false});
    } else {
      t.explicit_values = three(r, "values", {0, 0, 0}, {0.0, kMaxIntensity, true, false});
      if (!r.has("values"))
        r.error("values", "missing: intensity: explicit needs values: [I_u, I_v, I_w]");
    }
    r.finish();
  }
  {
    ConfigReader r = top.child("length_scales");
    TurbulenceConfig& t = c.turbulence;
    t.length_model = r.choice("model", kLengthScaleModels, LengthScaleModel::given);
    if (t.length_model == LengthScaleModel::given) {
      t.length_m = three(r, "values_m", t.length_m, config::positive());
    } else {
      t.length_ratios = three(r, "ratios", t.length_ratios, config::positive());
      if (!(t.z0_m > 0))
        r.error("model",
                "the EN 1991-1-4 length scale needs a roughness length: with a power-law "
                "profile set turbulence.z0_m");
    }
    r.finish();
  }
  {
    ConfigReader r = top.child("spectrum");
    SpectrumConfig& s = c.spectrum;
    s.model = r.choice("model", kSpectrumKinds, SpectrumKind::kaimal);
    if (s.model == SpectrumKind::kaimal) s.kaimal_a = three(r, "A", s.kaimal_a, config::positive());
    if (s.model == SpectrumKind::table) {
      const std::string f = r.string("file");
      if (!f.empty()) {
        s.table_file = base_dir / f;
        read_table(r, s);
      }
    }
    r.finish();
  }
  {
    ConfigReader r = top.child("coherence");
    c.coherence.cx = three(r, "Cx", c.coherence.cx, config::non_negative());
    c.coherence.cz = three(r, "Cz", c.coherence.cz, config::non_negative());
    r.finish();
  }

  c.dt_s = top.number("dt_s", config::positive());
  const auto duration = top.optional_number("duration_s", config::positive());
  const auto df = top.optional_number("df_hz", config::positive());
  if (duration && df && std::abs(*duration * *df - 1.0) > tol::kRecordLengthMatchRel) {
    top.error("df_hz",
              fmt::format("inconsistent with duration_s: the FFT synthesis needs "
                          "duration = 1/df (here duration*df = {:g}); give only one of them",
                          *duration * *df));
  } else if (!duration && !df) {
    top.error("duration_s", "missing: give duration_s (the record length, = 1/df) or df_hz");
  }
  c.duration_s = duration ? *duration : (df ? 1.0 / *df : 600.0);
  if (std::isfinite(c.dt_s) && c.dt_s > 0) {
    const double n = c.duration_s / c.dt_s;
    if (!(n <= kMaxSamples)) {
      top.error(duration ? "duration_s" : "df_hz",
                fmt::format("the record of {:g} s at dt_s = {:g} s has {:.3g} time steps, more "
                            "than the {:.0f} an FFT record may have",
                            c.duration_s, c.dt_s, n, kMaxSamples));
      c.samples = 0;
    } else if (c.samples = static_cast<std::int64_t>(std::llround(n));
               std::abs(n - static_cast<double>(c.samples)) > tol::kWholeSamplesRel * n || c.samples < 4)
      top.error(duration ? "duration_s" : "df_hz",
                fmt::format("the record length {:g} s must be a whole number (>= 4) of time steps "
                            "dt_s = {:g} s",
                            c.duration_s, c.dt_s));
  }
  c.lags = top.choice("lags", kLagModes, LagMode::exact);
  if (top.has("seed")) {
    c.has_seed = true;
    c.seed = static_cast<std::uint64_t>(top.integer("seed", config::non_negative()));
  }
  c.record = top.integer("record", 0, config::non_negative());
  c.truncation_tolerance = top.number("truncation_tolerance", 1e-8, {0.0, 1e-2, false, false});
  c.pivot_tolerance = top.number("pivot_tolerance", 1e-10, {0.0, 1e-2, false, false});
  c.write_gp = top.boolean("write_gp", false);
  top.finish();
  return c;
}

YAML::Node canonical_yaml(const WindConfig& c) {
  // Keys are emitted in sorted order so that the text (and its hash) is canonical.
  // Numbers go in as the text yaml-cpp would make of them (%.17g, what its stream conversion
  // gives at max_digits10), formatted by fmt: the stringstream per number took 15 % of a no-op
  // `wvbi run` (this runs in every task's parse()); the node, the output file's config_yaml and
  // the task key are byte-identical.
  const auto num = [](double x) { return fmt::format("{:.17g}", x); };
  YAML::Node n(YAML::NodeType::Map);
  auto seq = [&num](const PerComponent& v) {
    YAML::Node s(YAML::NodeType::Sequence);
    for (double x : v) s.push_back(num(x));
    return s;
  };
  n["beta_deg"] = num(c.beta_deg);
  YAML::Node coh(YAML::NodeType::Map);
  coh["Cx"] = seq(c.coherence.cx);
  coh["Cz"] = seq(c.coherence.cz);
  n["coherence"] = coh;
  n["dt_s"] = num(c.dt_s);
  n["duration_s"] = num(c.duration_s);
  n["lags"] = config::name_of(kLagModes, c.lags);
  YAML::Node len(YAML::NodeType::Map);
  len["model"] = config::name_of(kLengthScaleModels, c.turbulence.length_model);
  if (c.turbulence.length_model == LengthScaleModel::given)
    len["values_m"] = seq(c.turbulence.length_m);
  else
    len["ratios"] = seq(c.turbulence.length_ratios);
  n["length_scales"] = len;
  n["pivot_tolerance"] = num(c.pivot_tolerance);
  YAML::Node pts;
  if (c.points.from.empty()) {
    pts = YAML::Node(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < c.points.x.size(); ++i) {
      YAML::Node p(YAML::NodeType::Sequence);
      p.push_back(num(c.points.x[i]));
      p.push_back(num(c.points.z[i]));
      p.SetStyle(YAML::EmitterStyle::Flow);
      pts.push_back(p);
    }
  } else {
    pts["from"] = c.points.from;
    pts["ground_z_m"] = num(c.points.ground_z_m);
    pts["set"] = c.points.set;
  }
  n["points"] = pts;
  YAML::Node prof(YAML::NodeType::Map);
  const ProfileConfig& p = c.profile;
  if (p.use_basic_speed) prof["basic_speed_mps"] = num(p.basic_speed_mps);
  if (p.model == ProfileModel::power) prof["exponent"] = num(p.alpha);
  prof["model"] = config::name_of(kProfileModels, p.model);
  if (p.model == ProfileModel::en1991) prof["orography_factor"] = num(p.orography_factor);
  if (!p.use_basic_speed) {
    if (p.reference_lowest)
      prof["reference_height_m"] = "lowest";
    else
      prof["reference_height_m"] = num(p.reference_height_m);
    prof["reference_speed_mps"] = num(p.reference_speed_mps);
  }
  if (p.model == ProfileModel::en1991) prof["terrain_category"] = p.terrain_category;
  if (p.model != ProfileModel::power) prof["z0_m"] = num(p.z0_m);
  n["profile"] = prof;
  n["record"] = c.record;
  if (c.has_seed) n["seed"] = c.seed;
  YAML::Node spec(YAML::NodeType::Map);
  if (c.spectrum.model == SpectrumKind::kaimal) spec["A"] = seq(c.spectrum.kaimal_a);
  if (c.spectrum.model == SpectrumKind::table) spec["file"] = c.spectrum.table_file.filename().string();  // content is hashed separately
  spec["model"] = config::name_of(kSpectrumKinds, c.spectrum.model);
  n["spectrum"] = spec;
  n["truncation_tolerance"] = num(c.truncation_tolerance);
  YAML::Node turb(YAML::NodeType::Map);
  turb["intensity"] = config::name_of(kIntensityModels, c.turbulence.intensity);
  if (c.turbulence.intensity == IntensityModel::log_law) {
    turb["ratios"] = seq(c.turbulence.ratios);
  } else {
    turb["values"] = seq(c.turbulence.explicit_values);
  }
  if (p.model == ProfileModel::power) turb["z0_m"] = num(c.turbulence.z0_m);
  n["turbulence"] = turb;
  n["write_gp"] = c.write_gp;
  return n;
}

}  // namespace wvbi::wind
