// The `vbi` stage's work: inputs -> scenario -> coupled run -> risk (docs/vbi.md).
#include "wvbi/vbi/vbi_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>

#include "modal/modal_basis.hpp"
#include "wvbi/aero/aero_file.hpp"
#include "wvbi/buffeting/deck_wind_loads.hpp"
#include "wvbi/wind/wind_input.hpp"
#include "wvbi/road/road_h5.hpp"
#include "wvbi/vbi/coupled_solver.hpp"
#include "wvbi/vehicle/vehicle_h5.hpp"
#include "wvbi/vehicle/vehicle_wind.hpp"
#include "wvbi/wind/wind_h5.hpp"

namespace wvbi::vbi {

namespace {

std::vector<std::int64_t> set_ids(const modal::ModalBasis& b, const std::string& name, const std::string& key) {
  const auto it = b.node_sets.find(name);
  if (it == b.node_sets.end() || it->second.empty())
    throw std::invalid_argument(fmt::format("vbi: {}: the modal basis has no node set '{}'", key, name));
  return it->second;
}

// Two wheel lines of a road file as the -y and +y lines of a lane.
void lane_roads(const road::RoadProfile& p, Lane& lane) {
  const int lo = p.y_m[0] <= p.y_m[1] ? 0 : 1, hi = 1 - lo;
  auto line = [&](int j) {
    RoadLine r;
    r.x0_m = p.x0_m;
    r.dx_m = p.dx_m;
    r.r_m = p.r[static_cast<std::size_t>(j)];
    if (p.has_slope()) r.dr_dx = p.slope[static_cast<std::size_t>(j)];
    return r;
  };
  lane.road_minus_y = line(lo);
  lane.road_plus_y = line(hi);
}


}  // namespace

VbiOutput run_vbi(const VbiConfig& c, const VbiFiles& files) {
  const modal::ModalBasis basis = modal::read_modal_basis(files.modes.string());
  Scenario sc;
  sc.basis = &basis;
  sc.approach_length_m = c.approach_length_m;
  sc.damping_ratio = c.damping_ratio;

  // Deck lines (one per distinct node set) and lanes.
  std::map<std::string, int> line_of;
  std::vector<std::optional<road::RoadProfile>> road_profiles;  // per lane
  for (std::size_t l = 0; l < c.lanes.size(); ++l) {
    const LaneConfig& lc = c.lanes[l];
    if (!line_of.count(lc.deck_set)) {
      line_of[lc.deck_set] = static_cast<int>(sc.deck_lines.size());
      sc.deck_lines.emplace_back(basis, lc.deck_set);
    }
    Lane lane;
    lane.name = lc.name;
    lane.deck_line = line_of.at(lc.deck_set);
    lane.eccentricity_m = lc.eccentricity_m;
    road_profiles.emplace_back();
    if (l < files.lane_roads.size() && !files.lane_roads[l].empty()) {
      road_profiles.back() = road::read_road_file(files.lane_roads[l].string()).profile;
      lane_roads(*road_profiles.back(), lane);
    }
    sc.lanes.push_back(std::move(lane));
  }
  std::map<std::string, int> lane_index;
  for (std::size_t l = 0; l < c.lanes.size(); ++l) lane_index[c.lanes[l].name] = static_cast<int>(l);

  VbiOutput out;
  std::vector<vehicle::VehicleFile> vfiles;
  for (std::size_t v = 0; v < c.vehicles.size(); ++v) {
    vfiles.push_back(vehicle::read_vehicle_file(files.vehicles.at(v).string()));
    const VehicleConfig& vc = c.vehicles[v];
    sc.vehicles.push_back({vfiles.back().model, lane_index.at(vc.lane), vc.speed_kmh / 3.6, vc.entry_time_s});
    VehicleInfo info;
    info.name = vfiles.back().model.name;
    info.lane = vc.lane;
    info.speed_mps = vc.speed_kmh / 3.6;
    info.entry_time_s = vc.entry_time_s;
    info.dof_names = vfiles.back().model.dof_names;
    for (const auto& w : vfiles.back().model.wheels) info.wheel_names.push_back(w.name);
    out.vehicles.push_back(std::move(info));
    // Every wheel must run on one of its lane's wheel lines (the road file's y of the lines).
    const auto li = static_cast<std::size_t>(lane_index.at(vc.lane));
    if (road_profiles[li]) {
      const DeckLine& line = sc.deck_lines[static_cast<std::size_t>(sc.lanes[li].deck_line)];
      const double dir = vc.speed_kmh > 0 ? 1 : -1;
      for (const auto& w : vfiles.back().model.wheels) {
        const double y = line.y_centroid() + c.lanes[li].eccentricity_m + dir * w.y_m;
        try {
          (void)road_profiles[li]->line_at(y, 0.01);
        } catch (const std::exception& e) {
          throw std::invalid_argument(fmt::format("vbi: vehicle {} ('{}'), wheel '{}' at y = {:.4g} m on lane '{}': {}", v,
                                                  vfiles.back().model.name, w.name, y, vc.lane, e.what()));
        }
      }
    }
  }

  // Wind: the deck's in modal form, the vehicles' through wvbi_vehicle.
  wind::WindFile wf;
  buffeting::ModalWindLoads deck_loads;
  std::vector<vehicle::VehicleWindLoads> vwind;
  if (!files.wind.empty()) {
    wf = wind::read_wind_input(files.wind.string(), c.bts);
    out.wind_beta_deg = wf.config.beta_deg;
    out.wind_record = wf.config.record;
    if (wf.t.size() < 2) throw std::invalid_argument("vbi: the wind file has fewer than 2 samples");
    if (c.deck_wind) {
      const std::vector<std::int64_t> ids = set_ids(basis, c.deck_set, "deck_set");
      std::vector<aero::DeckCoefficients> coeff;
      if (c.coefficients) {
        coeff.push_back(*c.coefficients);
      } else {
        const aero::AeroModel model = aero::read_aero_file(files.aero.string());
        std::map<std::int64_t, double> x_of;
        for (std::size_t i = 0; i < basis.node_ids.size(); ++i)
          x_of[basis.node_ids[i]] = basis.coords(static_cast<Eigen::Index>(i), 0);
        std::vector<double> x;
        for (auto id : ids) x.push_back(x_of.at(id));
        coeff = aero::deck_coefficients(model, x, ids, basis.node_sets);
      }
      const buffeting::DeckLine deck = buffeting::make_deck_line(basis, ids, coeff);
      buffeting::DeckForceOptions fo;
      fo.air_density_kg_m3 = c.air_density_kg_m3;
      fo.force_scale = c.force_scale;
      fo.ramp_s = c.ramp_s;
      fo.self_excited = c.self_excited;
      deck_loads = buffeting::compute_modal_wind_loads(basis, deck, wf, fo);
      sc.deck_wind = &deck_loads;
    }
    if (c.vehicle_wind) {
      const std::vector<double> xw(wf.x.data(), wf.x.data() + wf.x.size());
      for (std::size_t v = 0; v < sc.vehicles.size(); ++v) {
        // The shielding ramp of Sect. 5.4: from the front wheels' start to the deck edge.
        const VehiclePass& p = sc.vehicles[v];
        const DeckLine& line = sc.deck_lines[static_cast<std::size_t>(sc.lanes[static_cast<std::size_t>(p.lane)].deck_line)];
        const double dir = p.speed_mps > 0 ? 1 : -1;
        const double edge = dir > 0 ? line.x_start() : line.x_end();
        vwind.emplace_back(vehicle::AeroCoefficients(vfiles[v].aero), xw,
                           vehicle::ShieldingRamp{edge - dir * c.approach_length_m, edge});
      }
      const double dtw = wf.t[1] - wf.t[0];
      const auto nt = static_cast<Eigen::Index>(wf.t.size());
      std::vector<double> front(sc.vehicles.size()), speed(sc.vehicles.size());
      for (std::size_t v = 0; v < sc.vehicles.size(); ++v) {
        double xmax = -1e300;
        for (const auto& w : sc.vehicles[v].model.wheels) xmax = std::max(xmax, w.x_m);
        front[v] = xmax;
        speed[v] = sc.vehicles[v].speed_mps;
      }
      sc.vehicle_wind = [&, dtw, nt, front, speed](int v, double t, double x_ref, VehicleWindSample& s) {
        const double pos = (t - wf.t[0]) / dtw;
        if (pos > static_cast<double>(nt - 1) + 1e-9)
          throw std::invalid_argument(fmt::format("vbi: the wind record ends at t = {:.6g} s, the run needs t = {:.6g} s",
                                                  wf.t[nt - 1], t));
        const double i = std::clamp(std::floor(pos), 0.0, static_cast<double>(nt - 2));
        const auto k = static_cast<Eigen::Index>(i);
        const double f = std::clamp(pos - i, 0.0, 1.0);
        const auto vi = static_cast<std::size_t>(v);
        const double dir = speed[vi] > 0 ? 1 : -1, xf = x_ref + dir * front[vi];
        const vehicle::VehicleWindState a = vwind[vi].evaluate(x_ref, xf, speed[vi], wf.u_tot.col(k), wf.v_tot.col(k));
        const vehicle::VehicleWindState b =
            vwind[vi].evaluate(x_ref, xf, speed[vi], wf.u_tot.col(k + 1), wf.v_tot.col(k + 1));
        s.load_local = (1 - f) * a.load + f * b.load;
        s.relative_speed_mps = (1 - f) * a.relative.speed_mps + f * b.relative.speed_mps;
        s.relative_angle_rad = (1 - f) * a.relative.psi_rad + f * b.relative.psi_rad;
        s.side_force_n = std::abs(s.load_local[1]);
        const double across = (1 - f) * a.relative.side * a.relative.speed_mps * std::sin(a.relative.psi_rad) +
                              f * b.relative.side * b.relative.speed_mps * std::sin(b.relative.psi_rad);
        s.across_wind_local_mps = across;
      };
    }
  }

  std::map<std::int64_t, int> index_of;
  for (std::size_t i = 0; i < basis.node_ids.size(); ++i) index_of[basis.node_ids[i]] = static_cast<int>(i);
  for (auto id : c.monitor_nodes) {
    const auto it = index_of.find(id);
    if (it == index_of.end()) throw std::invalid_argument(fmt::format("vbi: monitor node {} is not in the modal basis", id));
    sc.monitor_nodes.push_back(it->second);
  }
  out.monitor_node_ids = c.monitor_nodes;

  SolverOptions opt;
  opt.dt_s = c.dt_s;
  opt.scheme = c.scheme == "staggered" ? Scheme::Staggered : Scheme::Coupled;
  opt.end_time_s = c.end_time_s.value_or(0.0);
  opt.bridge_static_start = c.bridge_start == "static";
  out.run = run_coupled(sc, opt);
  for (std::size_t v = 0; v < sc.vehicles.size(); ++v)
    out.risk.push_back(risk_ratios(sc.vehicles[v].model, out.run.vehicles[v], c.mu_c));
  out.scheme = c.scheme;
  out.mu_c = c.mu_c;
  out.config_yaml = YAML::Dump(canonical_yaml(c));
  return out;
}

}  // namespace wvbi::vbi
