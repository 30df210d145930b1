#include "wvbi/report/report_page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "modal/modal_basis.hpp"
#include "wvbi/buffeting/buffeting_h5.hpp"
#include "wvbi/report/report_figures.hpp"
#include "wvbi/report/report_risk.hpp"
#include "wvbi/report/root_attributes.hpp"
#include "wvbi/study/html_report.hpp"
#include "wvbi/vbi/vbi_h5.hpp"
#include "wvbi/wind/welch.hpp"
#include "wvbi/wind/wind_h5.hpp"

namespace wvbi::report {

namespace {

using study::HtmlFigure;
using study::HtmlSection;
using study::HtmlTable;

std::string num(double v) { return fmt::format("{:.6g}", v); }

HtmlFigure figure(const std::string& id, const plot::Figure& f, const std::string& caption) {
  return {id, caption, plot::render_svg(f)};
}

const std::filesystem::path& single(const ResolvedInput& in) {
  if (in.files.size() != 1)
    throw std::runtime_error(fmt::format("report: '{}' ({}) must be one file, not {} (a fan-in?)",
                                         in.key, in.label, in.files.size()));
  return in.files.front();
}

// ---- risk against β (Fig. 16) -----------------------------------------------------------------

HtmlSection risk_section(const ResolvedInput& in, std::vector<std::string>& findings) {
  const auto& file = single(in);
  const study::Aggregate r = study::read_aggregate_file(file.string());
  HtmlSection s;
  s.title = "Accident risk against the wind incidence angle (paper Fig. 16)";
  const auto found = risk_findings(r);
  findings.insert(findings.end(), found.begin(), found.end());
  s.paragraphs.push_back(fmt::format(
      "Vehicle '{}': for each beta, the mean over records of the peak risk ratios of Eq. (28) over "
      "the crossing, with a band of one standard deviation (sample, n - 1) above and below; the "
      "points are the peaks of every crossing. {} crossings at {} angles, from {} ({}).",
      r.vehicle, r.crossings.size(), r.by_angle.size(), in.label, file.filename().string()));
  s.paragraphs.insert(s.paragraphs.end(), found.begin(), found.end());
  s.figures.push_back(figure("fig-risk-beta", risk_figure(r.by_angle, r.crossings),
                             "Peak accident risk ratios eta_o, eta_s, eta_y against beta: mean +/- 1 sigma "
                             "over records (lines and bands), every crossing (points)."));
  HtmlTable t;
  t.caption = "Peak risk ratios per wind incidence angle (mean, standard deviation, maximum over records)";
  t.header = {"beta (deg)", "records", "eta_o mean", "eta_o std", "eta_o max", "eta_s mean", "eta_s std",
              "eta_s max", "eta_y mean", "eta_y std", "eta_y max", "accidents", "lift-offs", "critical"};
  for (const auto& a : r.by_angle) {
    std::vector<std::string> row = {num(a.beta_deg), std::to_string(a.records)};
    for (std::size_t k = 0; k < 3; ++k) {
      row.push_back(num(a.mean[k]));
      row.push_back(num(a.stddev[k]));
      row.push_back(num(a.max[k]));
    }
    row.push_back(std::to_string(a.accidents));
    row.push_back(std::to_string(a.lift_offs));
    row.push_back(a.beta_deg >= r.critical.beta_min_deg && a.beta_deg <= r.critical.beta_max_deg ? "yes" : "");
    t.rows.push_back(std::move(row));
  }
  s.tables.push_back(std::move(t));
  return s;
}

// ---- wind spectra and coherence (Figs. 8, 12) ---------------------------------------------------

std::size_t node_index(const wind::WindFile& w, long long id, const std::string& file, const char* key) {
  for (std::size_t j = 0; j < w.node_id.size(); ++j)
    if (w.node_id[j] == id) return j;
  throw std::runtime_error(fmt::format("report: spectra.{}: node {} is not a point of the wind field {}",
                                       key, id, file));
}

HtmlSection wind_section(const ResolvedInput& in, const SpectraConfig& sc) {
  const auto& file = single(in);
  const wind::WindFile w = wind::read_wind_file(file.string());
  const std::size_t n = static_cast<std::size_t>(w.x.size());
  if (n < 2) throw std::runtime_error("report: the wind field " + file.string() + " has fewer than two points");
  std::size_t node = 0;
  if (sc.node) {
    node = node_index(w, *sc.node, file.string(), "node");
  } else {  // the point nearest the middle of the deck's x range
    const double mid = 0.5 * (w.x.minCoeff() + w.x.maxCoeff());
    for (std::size_t j = 1; j < n; ++j)
      if (std::abs(w.x[static_cast<Eigen::Index>(j)] - mid) < std::abs(w.x[static_cast<Eigen::Index>(node)] - mid))
        node = j;
  }
  std::size_t a = node, b = node + 1 < n ? node + 1 : node - 1;
  if (sc.pair) {
    a = node_index(w, sc.pair->first, file.string(), "pair");
    b = node_index(w, sc.pair->second, file.string(), "pair");
  }
  const auto len = static_cast<std::size_t>(w.u_tot.cols());
  wind::WelchOptions o;
  o.overlap = sc.overlap;
  o.segment = sc.segment_s ? static_cast<std::size_t>(std::llround(*sc.segment_s / w.config.dt_s))
                           : wind::default_welch_segment(len);
  if (o.segment > len / 2)
    throw std::runtime_error(fmt::format(
        "report: a Welch segment of {} s is more than half the wind record of {} ({} s): fewer than "
        "two segments to average (spectra.segment_s)",
        static_cast<double>(o.segment) * w.config.dt_s, file.string(), static_cast<double>(len) * w.config.dt_s));
  const wind::NodeSpectra spectra = wind::node_spectra(w, node, o);
  const wind::PairCoherence coherence = wind::pair_coherence(w, a, b, o);
  const double beta = w.config.beta_deg;
  HtmlSection s;
  s.title = "Wind field: spectra and coherence (paper Figs. 8 and 12)";
  s.paragraphs.push_back(fmt::format(
      "Wind field {} ({}): beta = {:g} deg, record {}, {} points, {} samples of {:g} s. Welch estimates: "
      "Hann-windowed segments of {} samples ({:g} s), overlap {:g}; the GP components are recovered from "
      "the stored totals by inverting Eq. (12).",
      in.label, file.filename().string(), beta, w.config.record, n, len, w.config.dt_s, o.segment,
      static_cast<double>(o.segment) * w.config.dt_s, o.overlap));
  s.paragraphs.push_back(fmt::format(
      "Spectra at node {} (x = {:.2f} m, z = {:.2f} m, mean speed {:.3f} m/s; sigma u, v, w = {:.3f}, {:.3f}, "
      "{:.3f} m/s; L = {:g}, {:g}, {:g} m), in the reduced form of Fig. 8 against the target spectrum of "
      "the field's configuration (Eq. 23 for Kaimal).",
      w.node_id[node], spectra.x_m, spectra.z_m, spectra.U_mps, spectra.sigma_mps[0], spectra.sigma_mps[1],
      spectra.sigma_mps[2], spectra.length_m[0], spectra.length_m[1], spectra.length_m[2]));
  s.figures.push_back(figure("fig-wind-spectra", spectra_figure(spectra, beta),
                             "Reduced auto-spectra f G / sigma^2 of the along-flow, across-flow and vertical "
                             "turbulence at the GP against the reduced frequency f L / U: Welch estimate (solid) "
                             "and target (dashed)."));
  s.figures.push_back(figure("fig-wind-coherence",
                             coherence_figure(coherence, beta, w.node_id[a], w.node_id[b]),
                             "Root coherence (Eq. 26) of the along-flow turbulence at the GP with the time lags "
                             "of Eq. (10) removed, and of the across-deck turbulence at the SP, against Eq. (8) "
                             "with the projected separation (gamma-hat) and with beta = 90 deg (gamma)."));
  return s;
}

// ---- peak deck displacements (Fig. 14) ----------------------------------------------------------

HtmlSection deck_section(const std::vector<ResolvedInput>& inputs) {
  struct Acc {
    std::vector<double> x;
    std::vector<std::vector<double>> p, h;  // per run
    std::string first_file;
  };
  std::map<double, Acc> by_beta;
  std::size_t runs = 0, static_only = 0;
  for (const auto& in : inputs)
    for (const auto& file : in.files) {
      const buffeting::BuffetingResult r = buffeting::read_buffeting_file(file.string());
      if (r.envelope.peak.size() == 0) {  // quasi-static: no time history, no peak
        ++static_only;
        continue;
      }
      Acc& acc = by_beta[r.beta_deg];
      const std::vector<double> x(r.envelope_x.data(), r.envelope_x.data() + r.envelope_x.size());
      if (acc.x.empty()) {
        acc.x = x;
        acc.first_file = file.string();
      } else if (acc.x != x) {
        throw std::runtime_error(fmt::format(
            "report: buffeting runs {} and {} (both beta = {:g} deg) have different envelope nodes",
            acc.first_file, file.string(), r.beta_deg));
      }
      std::vector<double> p(x.size()), h(x.size());
      for (std::size_t i = 0; i < x.size(); ++i) {
        p[i] = r.envelope.peak[static_cast<Eigen::Index>(3 * i)];
        h[i] = r.envelope.peak[static_cast<Eigen::Index>(3 * i + 1)];
      }
      acc.p.push_back(std::move(p));
      acc.h.push_back(std::move(h));
      ++runs;
    }
  HtmlSection s;
  s.title = "Peak deck displacement along the deck (paper Fig. 14)";
  if (runs == 0)
    throw std::runtime_error("report: no buffeting run has a dynamic response (the peaks need time histories)");
  std::vector<DeckPeaks> gp, gh;
  HtmlTable t;
  t.caption = "Largest peak displacement along the deck per beta (mean over runs)";
  t.header = {"beta (deg)", "runs", "max peak r_y (m)", "at x (m)", "max peak r_z (m)", "at x (m)"};
  for (const auto& entry : by_beta) {
    const double beta = entry.first;
    const Acc& acc = entry.second;
    auto stats = [&](const std::vector<std::vector<double>>& runs_v) {
      DeckPeaks d;
      d.beta_deg = beta;
      d.runs = static_cast<int>(runs_v.size());
      d.x_m = acc.x;
      d.mean.assign(acc.x.size(), 0.0);
      d.std.assign(acc.x.size(), 0.0);
      for (const auto& v : runs_v)
        for (std::size_t i = 0; i < v.size(); ++i) d.mean[i] += v[i] / d.runs;
      if (d.runs > 1)
        for (std::size_t i = 0; i < acc.x.size(); ++i) {
          double ss = 0;
          for (const auto& v : runs_v) ss += (v[i] - d.mean[i]) * (v[i] - d.mean[i]);
          d.std[i] = std::sqrt(ss / (d.runs - 1));
        }
      return d;
    };
    gp.push_back(stats(acc.p));
    gh.push_back(stats(acc.h));
    const auto ip = std::max_element(gp.back().mean.begin(), gp.back().mean.end()) - gp.back().mean.begin();
    const auto ih = std::max_element(gh.back().mean.begin(), gh.back().mean.end()) - gh.back().mean.begin();
    t.rows.push_back({num(beta), std::to_string(gp.back().runs), num(gp.back().mean[static_cast<std::size_t>(ip)]),
                      num(acc.x[static_cast<std::size_t>(ip)]), num(gh.back().mean[static_cast<std::size_t>(ih)]),
                      num(acc.x[static_cast<std::size_t>(ih)])});
  }
  s.paragraphs.push_back(fmt::format(
      "{} buffeting run{} at {} wind incidence angle{}: the peak |displacement| of each envelope node over "
      "the statistics window (docs/buffeting.md), r_y = p (lateral, UY) and r_z = h (vertical, UZ); lines are "
      "the mean over the runs of each beta, bands one standard deviation either side.{}",
      runs, runs == 1 ? "" : "s", by_beta.size(), by_beta.size() == 1 ? "" : "s",
      static_only ? fmt::format(" {} quasi-static run(s) have no peak and are not drawn.", static_only) : ""));
  s.figures.push_back(figure("fig-deck-peak-lateral", deck_peak_figure(gp, "p"),
                             "Peak lateral displacement of the deck along x, per beta."));
  s.figures.push_back(figure("fig-deck-peak-vertical", deck_peak_figure(gh, "h"),
                             "Peak vertical displacement of the deck along x, per beta."));
  s.tables.push_back(std::move(t));
  return s;
}

// ---- one crossing (Fig. 15) ----------------------------------------------------------------------

HtmlSection crossing_section(const ResolvedInput& in, const std::optional<std::string>& vehicle) {
  const auto& file = single(in);
  const vbi::VbiOutput out = vbi::read_vbi_file(file.string());
  if (out.vehicles.empty()) throw std::runtime_error("report: the vbi run " + file.string() + " has no vehicle");
  std::size_t v = 0;
  if (vehicle) {
    v = out.vehicles.size();
    for (std::size_t i = 0; i < out.vehicles.size(); ++i)
      if (out.vehicles[i].name == *vehicle) v = i;
    if (v == out.vehicles.size()) {
      std::string names;
      for (const auto& x : out.vehicles) names += (names.empty() ? "" : ", ") + x.name;
      throw std::runtime_error(fmt::format("report: vehicle: the vbi run {} has no vehicle '{}' (it has: {})",
                                           file.string(), *vehicle, names));
    }
  } else if (out.vehicles.size() > 1) {
    throw std::runtime_error(fmt::format("report: the vbi run {} has {} vehicles: say which with 'vehicle: NAME'",
                                         file.string(), out.vehicles.size()));
  }
  const auto& info = out.vehicles[v];
  const auto& risk = out.risk[v];
  HtmlSection s;
  s.title = "One crossing: actions on and response of the vehicle (paper Fig. 15)";
  s.paragraphs.push_back(fmt::format(
      "Vehicle '{}' in lane '{}' at {:.2f} km/h, from the vbi run {} ({}), mu_c = {:g}, scheme {}. Histories "
      "against the position of the vehicle's reference point; the risk ratios are drawn while a wheel is on the "
      "deck. Long histories are thinned for drawing to the minimum and maximum of each of 1500 runs of steps, "
      "so no peak is lost.",
      info.name, info.lane, info.speed_mps * 3.6, in.label, file.filename().string(), out.mu_c, out.scheme));
  if (!risk.peak_o.found) {
    s.paragraphs.push_back("The vehicle never reached the deck in this run: no risk ratios to show.");
    return s;
  }
  s.paragraphs.push_back(fmt::format(
      "Peaks on the deck: eta_o = {:.4g} at x = {:.1f} m, eta_s = {:.4g} at x = {:.1f} m, eta_y = {:.4g} at x = "
      "{:.1f} m; accident (eta >= 1): {}; wheel lift-off: {}.",
      risk.peak_o.value, risk.peak_o.x_ref_m, risk.peak_s.value, risk.peak_s.x_ref_m, risk.peak_y.value,
      risk.peak_y.x_ref_m, (risk.accident_o || risk.accident_s || risk.accident_y) ? "yes" : "no",
      risk.lift_off ? fmt::format("yes, {} at t = {:.2f} s", risk.lift_off_wheel, risk.lift_off_t_s) : "no"));
  const auto figs = crossing_figures(out.run.vehicles[v], risk, info);
  static constexpr const char* ids[] = {"fig-crossing-psi", "fig-crossing-ur", "fig-crossing-fy", "fig-crossing-fz",
                                        "fig-crossing-eta"};
  static constexpr const char* captions[] = {
      "Relative wind incidence angle psi on the vehicle (Eq. 4), total wind.",
      "Relative wind speed U_r on the vehicle (Eq. 3), total wind.",
      "Lateral wheel forces F_cY, their sum, and the magnitude of the wind's side force (Eq. 1a).",
      "Vertical wheel forces F_cZ (compression positive): a wheel at zero has lifted off.",
      "Accident risk ratios eta_o, eta_s, eta_y of Eq. (28) while on the deck."};
  for (std::size_t k = 0; k < figs.size(); ++k) s.figures.push_back(figure(ids[k], figs[k], captions[k]));
  return s;
}

// ---- modal basis ---------------------------------------------------------------------------------

HtmlSection modal_section(const ResolvedInput& in, std::vector<std::string>& findings) {
  const auto& file = single(in);
  const modal::ModalBasis b = modal::read_modal_basis(file.string());
  HtmlSection s;
  s.title = "Modal basis";
  const auto m = b.num_modes_stored();
  std::optional<double> lateral, vertical;
  for (std::size_t i = 0; i < m; ++i) {
    const std::string& d = i < b.dominant.size() ? b.dominant[i] : std::string();
    if (d == "lateral" && !lateral) lateral = b.frequency_hz[static_cast<Eigen::Index>(i)];
    if (d == "vertical" && !vertical) vertical = b.frequency_hz[static_cast<Eigen::Index>(i)];
  }
  auto hz = [](const std::optional<double>& f) { return f ? fmt::format("{:.4f} Hz", *f) : std::string("none"); };
  const std::string line = fmt::format(
      "{} modes from {} ({} nodes){}; dominant motion in {}: first lateral mode {}, first vertical mode {}. "
      "For comparison, the paper's bridge (Sect. 5.1): 0.5 Hz lateral, 0.77 Hz vertical, 74 modes below 5 Hz.",
      m, in.label, b.num_nodes(),
      b.fmax_hz ? fmt::format(", all {} below {:g} Hz by the Sturm count", b.sturm_count, *b.fmax_hz) : "",
      b.dominant_set.empty() ? "all nodes" : "set " + b.dominant_set, hz(lateral), hz(vertical));
  s.paragraphs.push_back(line);
  findings.push_back(line);
  HtmlTable t;
  t.caption = "Modes";
  t.header = {"mode", "frequency (Hz)", "period (s)", "dominant"};
  for (std::size_t i = 0; i < m; ++i) {
    const double f = b.frequency_hz[static_cast<Eigen::Index>(i)];
    t.rows.push_back({std::to_string(i + 1), fmt::format("{:.5f}", f), f > 0 ? fmt::format("{:.4f}", 1.0 / f) : "inf",
                      i < b.dominant.size() ? b.dominant[i] : ""});
  }
  s.tables.push_back(std::move(t));
  return s;
}

// ---- parameters and provenance -------------------------------------------------------------------

const std::set<std::string> kProvenanceKeys = {"tool", "tool_version", "git_revision", "kind", "task_key",
                                               "schema", "schema_version"};
const std::set<std::string> kConfigKeys = {"config_yaml", "config"};

void flatten(const YAML::Node& n, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) flatten(kv.second, prefix.empty() ? kv.first.as<std::string>() : prefix + "." + kv.first.as<std::string>(), out);
  } else if (n.IsScalar()) {
    out[prefix] = n.as<std::string>();
  } else if (n.IsNull()) {
    out[prefix] = "";
  } else {
    YAML::Emitter e;
    e.SetSeqFormat(YAML::Flow);
    e.SetMapFormat(YAML::Flow);
    e << n;
    out[prefix] = e.c_str();
  }
}

// The parameters a file records: its canonical configuration where it stores one, otherwise its
// root attributes (without the provenance and bulky text ones).
std::map<std::string, std::string> parameters_of(const std::map<std::string, std::string>& attrs) {
  std::map<std::string, std::string> out;
  for (const auto& key : kConfigKeys) {
    const auto it = attrs.find(key);
    if (it == attrs.end()) continue;
    try {
      const YAML::Node n = YAML::Load(it->second);
      if (n.IsMap()) {
        flatten(n, "", out);
        return out;
      }
    } catch (const YAML::Exception&) {
    }
  }
  for (const auto& [k, v] : attrs)
    if (!kProvenanceKeys.count(k) && !kConfigKeys.count(k) && k != "description_yaml") out[k] = v;
  return out;
}

std::string attr(const std::map<std::string, std::string>& a, const std::string& key) {
  const auto it = a.find(key);
  return it == a.end() ? std::string() : it->second;
}

}  // namespace

std::string build_report(const ReportConfig& c, const ReportInputs& in, const ReportProvenance& own) {
  study::HtmlReport page;
  page.title = c.title;
  page.subtitle = fmt::format("wvbi {} (git {}){}", own.tool_version, own.git_revision,
                              own.task_key.empty() ? "" : ", task " + own.task_key);
  std::vector<std::string> findings;
  std::vector<HtmlSection> body;
  if (in.aggregate) body.push_back(risk_section(*in.aggregate, findings));
  if (in.vbi) body.push_back(crossing_section(*in.vbi, c.vehicle));
  if (!in.buffeting.empty()) body.push_back(deck_section(in.buffeting));
  if (in.wind) body.push_back(wind_section(*in.wind, c.spectra));
  if (in.modal) body.push_back(modal_section(*in.modal, findings));

  HtmlSection summary;
  summary.title = "Findings";
  summary.paragraphs = findings;
  if (findings.empty()) summary.paragraphs.push_back("No aggregate or modal basis was given: see the figures below.");
  page.sections.push_back(std::move(summary));
  for (auto& s : body) page.sections.push_back(std::move(s));

  // Every input, in configuration order, then the report itself.
  std::vector<const ResolvedInput*> all;
  for (const auto* o : {&in.aggregate, &in.vbi, &in.wind, &in.modal})
    if (*o) all.push_back(&**o);
  for (const auto& b : in.buffeting) all.push_back(&b);
  for (const auto& e : in.extra_steps) all.push_back(&e);

  HtmlSection params;
  params.title = "Parameters of every step";
  params.paragraphs.push_back(
      "As each step recorded them in its output (its canonical configuration, every default filled in). "
      "Where a step has several outputs (a fan-in over a sweep), a parameter that differs between them lists "
      "every value.");
  HtmlSection prov;
  prov.title = "Provenance";
  HtmlTable pt;
  pt.caption = "Task keys, tool versions and git revisions";
  pt.header = {"step", "input", "kind / schema", "file", "task key", "tool version", "git revision"};
  pt.rows.push_back({"(this report)", "", "report", "", own.task_key.empty() ? "(run alone)" : own.task_key,
                     own.tool_version, own.git_revision});
  {
    std::map<std::string, std::string> mine;
    flatten(own.canonical, "", mine);
    HtmlTable t;
    t.caption = "report (this page)";
    t.header = {"parameter", "value"};
    for (const auto& [k, v] : mine) t.rows.push_back({k, v});
    params.tables.push_back(std::move(t));
  }
  for (const ResolvedInput* r : all) {
    std::map<std::string, std::set<std::string>> values;
    for (const auto& file : r->files) {
      const auto attrs = read_root_attributes(file.string());
      for (const auto& [k, v] : parameters_of(attrs)) values[k].insert(v);
      const std::string kind = attr(attrs, "kind").empty() ? attr(attrs, "stage") : attr(attrs, "kind");
      const std::string schema = attr(attrs, "schema");
      pt.rows.push_back({r->label, r->key, kind + (schema.empty() ? "" : " / " + schema),
                         file.filename().string(), attr(attrs, "task_key").empty() ? "(run alone)" : attr(attrs, "task_key"),
                         attr(attrs, "tool_version"), attr(attrs, "git_revision")});
    }
    HtmlTable t;
    t.caption = fmt::format("{} ({}{})", r->label, r->key,
                            r->files.size() > 1 ? fmt::format(", {} outputs", r->files.size()) : "");
    t.header = {"parameter", "value"};
    for (const auto& [k, vs] : values) {
      std::string v;
      for (const auto& x : vs) v += (v.empty() ? "" : " | ") + x;
      t.rows.push_back({k, vs.size() > 1 ? fmt::format("varies ({}): {}", vs.size(), v) : v});
    }
    params.tables.push_back(std::move(t));
  }
  prov.tables.push_back(std::move(pt));
  page.sections.push_back(std::move(params));
  page.sections.push_back(std::move(prov));
  return study::render_html(page);
}

}  // namespace wvbi::report
