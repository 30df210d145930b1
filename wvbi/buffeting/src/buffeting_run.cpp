// The buffeting stage's computation (see buffeting_run.hpp).
#include "wvbi/buffeting/buffeting_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

#include "meshio/memory_budget.hpp"
#include "modal/modal_basis.hpp"
#include "wvbi/buffeting/deck_wind_loads.hpp"
#include "wvbi/wind/wind_h5.hpp"

namespace wvbi::buffeting {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of the whole process (the phases use several threads; in a pipeline running other
// tasks at the same time it includes theirs).
double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Node ids sorted by their x, with their x.
void sort_by_x(const modal::ModalBasis& basis, std::vector<std::int64_t>& ids,
               Eigen::VectorXd& x) {
  std::map<std::int64_t, Eigen::Index> index_of;
  for (std::size_t i = 0; i < basis.node_ids.size(); ++i)
    index_of[basis.node_ids[i]] = static_cast<Eigen::Index>(i);
  std::vector<std::pair<double, std::int64_t>> v;
  for (auto id : ids) {
    const auto it = index_of.find(id);
    if (it == index_of.end())
      throw std::invalid_argument(fmt::format("node {} is not a node of the modal basis", id));
    v.emplace_back(basis.coords(it->second, 0), id);
  }
  std::stable_sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.first < b.first; });
  ids.clear();
  x.resize(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) {
    ids.push_back(v[i].second);
    x(static_cast<Eigen::Index>(i)) = v[i].first;
  }
}

}  // namespace

std::vector<std::int64_t> node_set(const modal::ModalBasis& basis, const std::string& name,
                                   const std::string& what) {
  const auto it = basis.node_sets.find(name);
  if (it != basis.node_sets.end()) return it->second;
  std::string known;
  for (const auto& [k, v] : basis.node_sets) known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument(fmt::format("{}: node set '{}' is not in the modal basis (sets: {})",
                                          what, name, known.empty() ? "none" : known));
}

BuffetingResult run_buffeting(const BuffetingConfig& c, const modal::ModalBasis& basis,
                              const wind::WindFile& wind,
                              const std::vector<aero::DeckCoefficients>& deck_coeff,
                              BuffetingTimings* timings, int threads) {
  const auto m = static_cast<Eigen::Index>(basis.num_modes_stored());
  if (m == 0) throw std::invalid_argument("the modal basis has no modes");
  BuffetingResult r;
  r.response = c.response;
  r.config_yaml = YAML::Dump(canonical_yaml(c));
  r.beta_deg = wind.config.beta_deg;
  r.frequency_hz = basis.frequency_hz;
  try {
    r.damping_ratio = modal_damping(c.damping_ratio, m);
  } catch (const std::invalid_argument& e) {
    throw SourceError(c.located("damping_ratio"), e.what());
  }
  // Node sets named in the configuration, located at their key if missing.
  auto set_of = [&](const std::string& name, const std::string& key) {
    try {
      return node_set(basis, name, key);
    } catch (const std::invalid_argument& e) {
      throw SourceError(c.located(key), e.what());
    }
  };

  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_s();
  DeckLine line;
  try {
    line = make_deck_line(basis, set_of(c.deck_set, "deck_set"), deck_coeff);
  } catch (const std::invalid_argument& e) {
    throw SourceError(c.located("deck_set"), fmt::format("deck_set '{}': {}", c.deck_set, e.what()));
  }
  r.deck_node_id = line.node_id;
  r.deck_x = line.x_m;
  r.deck_tributary = line.tributary_m;
  const DeckAero aero = deck_aero(line, wind.x, wind.U, wind.sin_beta, c.forces.air_density_kg_m3,
                                  c.forces.force_scale);
  r.deck_U_y = aero.U_y;
  r.Q_mean = modal_mean_force(aero, deck_shapes(basis, line), line);
  // Up-front memory estimate (issue 10): the modal force history Q and q, q̇, q̈ (m × steps
  // doubles each), as much again for the in-memory HDF5 image the writer builds; the monitors
  // and envelopes are small beside them. Refused with the figure before anything is allocated.
  const double steps = static_cast<double>(wind.t.size());
  meshio::require_memory(2.0 * 4.0 * static_cast<double>(m) * steps * sizeof(double),
                         fmt::format("this buffeting run ({} modes x {} time steps)", m, wind.t.size()),
                         "use fewer modes (fmax_hz of the modal step) or a shorter or coarser wind "
                         "record (duration_s, dt_s of the wind step)");
  ModalWindLoads loads = compute_modal_wind_loads(basis, line, wind, c.forces, threads);
  r.C_ae = loads.C_ae;
  r.K_ae = loads.K_ae;
  r.q_static = static_response(basis.omega_rad_s, r.K_ae, r.Q_mean);
  if (timings) timings->loads_s = seconds_since(t0), timings->loads_cpu_s = cpu_s() - c0;

  // Monitor nodes (default: the deck-line node nearest its middle) and envelope nodes.
  std::vector<std::int64_t> mon = c.monitor_nodes;
  for (const auto& s : c.monitor_sets) {
    const auto ids = set_of(s, "monitor");
    mon.insert(mon.end(), ids.begin(), ids.end());
  }
  if (mon.empty()) {
    const double mid = 0.5 * (line.x_m(0) + line.x_m(line.x_m.size() - 1));
    Eigen::Index best = 0;
    (line.x_m.array() - mid).abs().minCoeff(&best);
    mon.push_back(line.node_id[static_cast<std::size_t>(best)]);
  }
  std::sort(mon.begin(), mon.end());
  mon.erase(std::unique(mon.begin(), mon.end()), mon.end());
  try {
    sort_by_x(basis, mon, r.monitor_x);
  } catch (const std::invalid_argument& e) {
    throw SourceError(c.located("monitor"), fmt::format("monitor: {}", e.what()));
  }
  r.envelope_node_id = set_of(c.envelope_set, "envelope_set");
  sort_by_x(basis, r.envelope_node_id, r.envelope_x);
  const Eigen::MatrixXd S_mon = deck_dof_shapes(basis, mon);
  const Eigen::MatrixXd S_env = deck_dof_shapes(basis, r.envelope_node_id);
  r.static_deflection = S_env * r.q_static;
  r.monitor_static = S_mon * r.q_static;
  r.monitor.node_id = mon;

  if (c.response == "quasi-static") {
    r.modal.dt_s = loads.dt_s;
    r.modal.q = r.q_static;
    r.modal.qd = Eigen::VectorXd::Zero(m);
    r.modal.qdd = Eigen::VectorXd::Zero(m);
    r.monitor.displacement = S_mon * r.q_static;
    return r;
  }
  r.t = wind.t.array() - wind.t(0);
  const double from = c.statistics_from_s.value_or(c.forces.ramp_s);
  const auto first = static_cast<Eigen::Index>(std::ceil(from / loads.dt_s - 1e-9));
  if (first >= r.t.size())
    throw SourceError(c.located(c.statistics_from_s ? "statistics_from_s" : ""),
                      fmt::format("statistics from t = {} s: past the end of the wind record ({} s)",
                                  from, r.t(r.t.size() - 1)));
  r.statistics_from_s = static_cast<double>(first) * loads.dt_s;

  const auto t1 = std::chrono::steady_clock::now();
  const double c1 = cpu_s();
  r.modal = integrate_newmark(basis.omega_rad_s, r.damping_ratio, std::move(loads), threads);
  if (timings) timings->integrate_s = seconds_since(t1), timings->integrate_cpu_s = cpu_s() - c1;
  const auto t2 = std::chrono::steady_clock::now();
  const double c2 = cpu_s();
  r.monitor = monitor_histories(S_mon, r.modal, mon);
  r.envelope = deck_envelope(S_env, r.modal.q, first, threads, timings ? &timings->extremes : nullptr);
  if (timings) timings->post_s = seconds_since(t2), timings->post_cpu_s = cpu_s() - c2;
  return r;
}

}  // namespace wvbi::buffeting
