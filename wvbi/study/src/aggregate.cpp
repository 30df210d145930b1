// The `aggregate` stage's work: peaks of the vbi runs -> statistics per β -> aggregate.h5
// (docs/formats.md "Risk aggregate", docs/study.md).
#include "wvbi/study/aggregate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "meshio/config_reader.hpp"
#include "meshio/path_probe.hpp"
#include "wvbi/vbi/vbi_h5.hpp"

namespace wvbi::study {

AggregateConfig parse_aggregate_config(const YAML::Node& params, const std::string& file,
                                       const std::filesystem::path& base_dir, Diagnostics& diag) {
  AggregateConfig c;
  config::ConfigReader r(params, file, diag, "aggregate");
  // raw() of a missing key is a null node, not an undefined one: ask has() first.
  const bool given = r.has("runs");
  const YAML::Node runs = r.raw("runs");
  if (!given) {
    r.error("", "missing required key 'runs' ({from: STEP, over: [beta_deg, record]} in a "
                "pipeline, or a list of run.h5 files)");
  } else if (runs.IsMap()) {
    config::ConfigReader rr(runs, file, diag, "aggregate.runs");
    c.runs_step = rr.string("from");
    rr.finish();
  } else if (runs.IsSequence() && runs.size() > 0) {
    for (const auto& n : runs) {
      if (!n.IsScalar()) {
        diag.error(config::location_of(n, file), "aggregate.runs: expected a file name");
        continue;
      }
      std::filesystem::path p = n.as<std::string>();
      if (p.is_relative()) p = base_dir / p;
      const PathProbe probe = probe_path(p);
      if (probe.kind == PathKind::missing)
        diag.error(config::location_of(n, file), "aggregate.runs: no such file: " + p.string());
      else if (!probe.is_file())
        diag.error(config::location_of(n, file), "aggregate.runs: " + path_problem(p, probe));
      c.run_files.push_back(p);
    }
  } else {
    diag.error(config::location_of(runs, file),
               "aggregate.runs: expected {from: STEP, over: [beta_deg, record]} or a non-empty "
               "list of run.h5 files");
  }
  (void)r.raw("vehicle");  // a known key even when absent: a misspelt one gets "did you mean"
  if (r.has("vehicle")) c.vehicle = r.string("vehicle");
  c.critical_fraction = r.number("critical_fraction", 0.9, config::Range{0, 1, true, false});
  r.finish();
  return c;
}

YAML::Node canonical_yaml(const AggregateConfig& c) {
  YAML::Node n;
  if (!c.runs_step.empty()) {
    n["runs"]["from"] = c.runs_step;
  } else {
    // The files' contents are hashed (input_files); their names are only where to find them.
    for (const auto& f : c.run_files) n["runs"].push_back(std::filesystem::absolute(f).string());
  }
  n["vehicle"] = c.vehicle.value_or("");
  n["critical_fraction"] = c.critical_fraction;
  return n;
}

namespace {

std::size_t vehicle_index(const vbi::VbiOutput& run, const std::optional<std::string>& vehicle,
                          const std::filesystem::path& file) {
  if (!vehicle) {
    if (run.vehicles.size() == 1) return 0;
    throw std::runtime_error(fmt::format("aggregate: {} holds {} vehicles: say which with "
                                         "'vehicle: NAME'",
                                         file.string(), run.vehicles.size()));
  }
  for (std::size_t i = 0; i < run.vehicles.size(); ++i)
    if (run.vehicles[i].name == *vehicle) return i;
  throw std::runtime_error(
      fmt::format("aggregate: {} has no vehicle named '{}'", file.string(), *vehicle));
}

void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& m, const std::string& path,
                    const std::string& what) {
  if (!m.allFinite())
    throw std::runtime_error(fmt::format("{}: refusing to write non-finite values in {}", path, what));
}

}  // namespace

RunPeaks read_run_peaks(const std::filesystem::path& file, const std::optional<std::string>& vehicle) {
  const vbi::VbiOutput run = vbi::read_vbi_file(file.string());
  if (!run.wind_beta_deg || !run.wind_record)
    throw std::runtime_error("aggregate: " + file.string() +
                             " does not record the beta and record of its wind field (a run "
                             "without wind, or written by a vbi stage older than vbi-2)");
  const std::size_t v = vehicle_index(run, vehicle, file);
  const auto& risk = run.risk[v];
  if (!risk.peak_o.found)
    throw std::runtime_error(fmt::format("aggregate: in {} vehicle '{}' never reached the deck",
                                         file.string(), run.vehicles[v].name));
  RunPeaks out;
  out.vehicle = run.vehicles[v].name;
  out.speed_kmh = run.vehicles[v].speed_mps * 3.6;
  out.mu_c = run.mu_c;
  CrossingPeaks& p = out.peaks;
  p.beta_deg = *run.wind_beta_deg;
  p.record = static_cast<long>(*run.wind_record);
  const vbi::RiskPeak* peaks[3] = {&risk.peak_o, &risk.peak_s, &risk.peak_y};
  for (std::size_t r = 0; r < 3; ++r) {
    p.peak[r] = peaks[r]->value;
    p.peak_t_s[r] = peaks[r]->t_s;
    p.peak_x_m[r] = peaks[r]->x_ref_m;
  }
  p.accident = risk.accident_o || risk.accident_s || risk.accident_y;
  p.lift_off = risk.lift_off;
  return out;
}

Aggregate aggregate_runs(const std::vector<std::filesystem::path>& runs, const AggregateConfig& c) {
  if (runs.empty()) throw std::runtime_error("aggregate: no run to aggregate");
  Aggregate a;
  a.critical_fraction = c.critical_fraction;
  std::string first;
  std::vector<std::pair<CrossingPeaks, std::string>> all;
  for (const auto& file : runs) {
    const RunPeaks p = read_run_peaks(file, c.vehicle);
    if (first.empty()) {
      first = file.string();
      a.vehicle = p.vehicle;
      a.vehicle_speed_kmh = p.speed_kmh;
      a.mu_c = p.mu_c;
    } else if (p.vehicle != a.vehicle || p.speed_kmh != a.vehicle_speed_kmh || p.mu_c != a.mu_c) {
      // Statistics over records only make sense for one vehicle case (gather over records and
      // angles, not over speeds).
      throw std::runtime_error(fmt::format(
          "aggregate: {} (vehicle '{}', {} km/h, mu_c {}) and {} (vehicle '{}', {} km/h, mu_c {}) "
          "are different vehicle cases: aggregate them separately",
          first, a.vehicle, a.vehicle_speed_kmh, a.mu_c, file.string(), p.vehicle, p.speed_kmh,
          p.mu_c));
    }
    for (const auto& [q, f] : all)
      if (q.beta_deg == p.peaks.beta_deg && q.record == p.peaks.record)
        throw std::runtime_error(fmt::format("aggregate: {} and {} both ran record {} at beta = {} deg",
                                             f, file.string(), q.record, q.beta_deg));
    all.emplace_back(p.peaks, file.string());
  }
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) {
    return std::pair(x.first.beta_deg, x.first.record) < std::pair(y.first.beta_deg, y.first.record);
  });
  for (const auto& [q, f] : all) a.crossings.push_back(q);
  a.by_angle = statistics_by_angle(a.crossings);
  a.critical = critical_range(a.by_angle, c.critical_fraction);
  return a;
}

void write_aggregate_file(const std::string& path, const Aggregate& a, const h5::Provenance& prov) {
  const auto n = static_cast<Eigen::Index>(a.by_angle.size());
  const auto m = static_cast<Eigen::Index>(a.crossings.size());
  Eigen::VectorXd beta(n);
  std::vector<std::int64_t> records, accidents, lift_offs, critical;
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& s = a.by_angle[static_cast<std::size_t>(i)];
    beta[i] = s.beta_deg;
    records.push_back(s.records);
    accidents.push_back(s.accidents);
    lift_offs.push_back(s.lift_offs);
    critical.push_back(s.beta_deg >= a.critical.beta_min_deg && s.beta_deg <= a.critical.beta_max_deg);
  }
  Eigen::VectorXd cb(m);
  h5::RowMatrix peaks(m, 3), times(m, 3), xs(m, 3);
  std::vector<std::int64_t> rec, acc, lift;
  for (Eigen::Index i = 0; i < m; ++i) {
    const auto& c = a.crossings[static_cast<std::size_t>(i)];
    cb[i] = c.beta_deg;
    for (int r = 0; r < 3; ++r) {
      const auto k = static_cast<std::size_t>(r);
      peaks(i, r) = c.peak[k];
      times(i, r) = c.peak_t_s[k];
      xs(i, r) = c.peak_x_m[k];
    }
    rec.push_back(c.record);
    acc.push_back(c.accident ? 1 : 0);
    lift.push_back(c.lift_off ? 1 : 0);
  }
  require_finite(beta, path, "beta_deg");
  require_finite(peaks, path, "crossings/peaks");
  require_finite(times, path, "crossings/peak_t_s");
  require_finite(xs, path, "crossings/peak_x_m");

  const auto guard = h5::lock();
  h5::OutputFile out(path);  // in memory until commit(): no partial file, ever
  H5::H5File& f = out.file();
  h5::write_provenance(f, prov);
  h5::write_schema(f, kAggregateSchema);
  h5::set_attrs(f, {{"stage", std::string("aggregate")},
                    {"units", std::string("SI (m, s); angles in deg; risk ratios 1")},
                    {"vehicle", a.vehicle},
                    {"vehicle_speed_kmh", a.vehicle_speed_kmh},
                    {"mu_c", a.mu_c},
                    {"critical_fraction", a.critical_fraction},
                    {"critical_beta_min_deg", a.critical.beta_min_deg},
                    {"critical_beta_max_deg", a.critical.beta_max_deg},
                    {"critical_beta_peak_deg", a.critical.beta_peak_deg},
                    {"critical_ratio", std::string(kRatioNames[static_cast<std::size_t>(a.critical.peak_ratio)])},
                    {"critical_peak_mean", a.critical.peak_mean}});
  if (a.critical.crosswind_mean) h5::set_attr(f, "crosswind_governing_mean", *a.critical.crosswind_mean);
  if (a.critical.peak_over_crosswind)
    h5::set_attr(f, "critical_peak_over_crosswind", *a.critical.peak_over_crosswind);
  H5::Group root = f.openGroup("/");
  h5::write_vector(root, "beta_deg", beta, "deg");
  h5::write_ints(root, "records", records);
  h5::write_ints(root, "accidents", accidents);
  h5::write_ints(root, "lift_offs", lift_offs);
  h5::write_ints(root, "critical", critical);
  for (std::size_t r = 0; r < 3; ++r) {
    H5::Group g = h5::ensure_group(root, kRatioNames[r]);
    Eigen::VectorXd mean(n), sd(n), mx(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& s = a.by_angle[static_cast<std::size_t>(i)];
      mean[i] = s.mean[r];
      sd[i] = s.stddev[r];
      mx[i] = s.max[r];
    }
    h5::write_vector(g, "mean", mean, "1");
    h5::write_vector(g, "std", sd, "1");
    h5::write_vector(g, "max", mx, "1");
  }
  H5::Group cg = h5::ensure_group(root, "crossings");
  h5::write_vector(cg, "beta_deg", cb, "deg");
  h5::write_ints(cg, "record", rec);
  h5::write_matrix(cg, "peaks", peaks, "1", {{"columns", std::string("eta_o eta_s eta_y")}});
  h5::write_matrix(cg, "peak_t_s", times, "s", {{"columns", std::string("eta_o eta_s eta_y")}});
  h5::write_matrix(cg, "peak_x_m", xs, "m", {{"columns", std::string("eta_o eta_s eta_y")}});
  h5::write_ints(cg, "accident", acc);
  h5::write_ints(cg, "lift_off", lift);
  out.commit();
}

Aggregate read_aggregate_file(const std::string& path) {
  const auto guard = h5::lock();
  const H5::H5File f = h5::open_file(path);
  h5::check_schema(f, path, kAggregateSchema);
  Aggregate a;
  a.vehicle = h5::attr_string(f, "vehicle");
  a.vehicle_speed_kmh = h5::attr_double(f, "vehicle_speed_kmh");
  a.mu_c = h5::attr_double(f, "mu_c");
  a.critical_fraction = h5::attr_double(f, "critical_fraction");
  const H5::Group cg = f.openGroup("/crossings");
  const Eigen::VectorXd cb = h5::read_vector(cg, "beta_deg");
  const auto rec = h5::read_ints(cg, "record");
  const h5::RowMatrix peaks = h5::read_matrix(cg, "peaks");
  const h5::RowMatrix times = h5::read_matrix(cg, "peak_t_s");
  const h5::RowMatrix xs = h5::read_matrix(cg, "peak_x_m");
  const auto acc = h5::read_ints(cg, "accident");
  const auto lift = h5::read_ints(cg, "lift_off");
  const auto m = static_cast<std::size_t>(cb.size());
  if (rec.size() != m || acc.size() != m || lift.size() != m ||
      static_cast<std::size_t>(peaks.rows()) != m || peaks.cols() != 3 || times.rows() != peaks.rows() ||
      times.cols() != 3 || xs.rows() != peaks.rows() || xs.cols() != 3)
    throw std::runtime_error(path + ": the /crossings datasets differ in shape");
  for (std::size_t i = 0; i < m; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    CrossingPeaks c;
    c.beta_deg = cb[k];
    c.record = static_cast<long>(rec[i]);
    for (int r = 0; r < 3; ++r) {
      const auto j = static_cast<std::size_t>(r);
      c.peak[j] = peaks(k, r);
      c.peak_t_s[j] = times(k, r);
      c.peak_x_m[j] = xs(k, r);
    }
    c.accident = acc[i] != 0;
    c.lift_off = lift[i] != 0;
    a.crossings.push_back(c);
  }
  // The per-angle tables and the critical range are derived data: recomputed from the crossings
  // with the stored fraction, so they cannot disagree with them.
  a.by_angle = statistics_by_angle(a.crossings);
  a.critical = critical_range(a.by_angle, a.critical_fraction);
  return a;
}

std::string format_aggregate_csv(const Aggregate& a) {
  std::string s = "beta_deg,records";
  for (const char* n : kRatioNames) s += fmt::format(",{0}_mean,{0}_std,{0}_max", n);
  s += ",accidents,lift_offs,critical\n";
  for (const auto& b : a.by_angle) {
    s += fmt::format("{:.17g},{}", b.beta_deg, b.records);
    for (std::size_t r = 0; r < 3; ++r)
      s += fmt::format(",{:.17g},{:.17g},{:.17g}", b.mean[r], b.stddev[r], b.max[r]);
    const bool critical = b.beta_deg >= a.critical.beta_min_deg && b.beta_deg <= a.critical.beta_max_deg;
    s += fmt::format(",{},{},{}\n", b.accidents, b.lift_offs, critical ? 1 : 0);
  }
  return s;
}

}  // namespace wvbi::study
