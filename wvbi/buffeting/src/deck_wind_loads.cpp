// Deck wind forces, paper Eq. (13)-(14), (18)-(20), lumped to the deck nodes and projected on
// the modes (see deck_wind_loads.hpp for the model and its conventions).
#include "wvbi/buffeting/deck_wind_loads.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

#include "meshio/parallel.hpp"
#include "modal/modal_basis.hpp"
#include "wvbi/wind/wind_h5.hpp"

namespace wvbi::buffeting {

namespace {

bool finite(const aero::DeckCoefficients& c) {
  for (double v : {c.B_m, c.D_m, c.CD, c.CL, c.CM, c.dCD, c.dCL, c.dCM})
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

DeckLine make_deck_line(const modal::ModalBasis& basis, const std::vector<std::int64_t>& node_ids,
                        const std::vector<aero::DeckCoefficients>& coeff) {
  if (node_ids.size() < 2)
    throw std::invalid_argument(
        fmt::format("the deck line needs at least 2 nodes, got {}", node_ids.size()));
  if (coeff.size() != 1 && coeff.size() != node_ids.size())
    throw std::invalid_argument(fmt::format(
        "{} sets of deck coefficients for {} deck nodes (give one per node or one for all)",
        coeff.size(), node_ids.size()));
  std::map<std::int64_t, Eigen::Index> index_of;
  for (std::size_t i = 0; i < basis.node_ids.size(); ++i)
    index_of[basis.node_ids[i]] = static_cast<Eigen::Index>(i);

  std::vector<std::size_t> order(node_ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<Eigen::Index> bidx(node_ids.size());
  for (std::size_t k = 0; k < node_ids.size(); ++k) {
    const auto it = index_of.find(node_ids[k]);
    if (it == index_of.end())
      throw std::invalid_argument(
          fmt::format("deck node {} is not a node of the modal basis", node_ids[k]));
    bidx[k] = it->second;
    const auto& c = coeff[coeff.size() == 1 ? 0 : k];
    if (!finite(c))
      throw std::invalid_argument(
          fmt::format("deck node {}: non-finite aerodynamic coefficients", node_ids[k]));
    if (!(c.B_m > 0) || !(c.D_m > 0))
      throw std::invalid_argument(fmt::format(
          "deck node {}: reference width B = {} m and depth D = {} m must be positive",
          node_ids[k], c.B_m, c.D_m));
  }
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) {
    return basis.coords(bidx[a], 0) < basis.coords(bidx[b], 0);
  });

  DeckLine d;
  const auto n = static_cast<Eigen::Index>(node_ids.size());
  d.x_m.resize(n);
  d.tributary_m.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t k = order[static_cast<std::size_t>(i)];
    d.node_id.push_back(node_ids[k]);
    d.basis_index.push_back(bidx[k]);
    d.x_m(i) = basis.coords(bidx[k], 0);
    d.coeff.push_back(coeff[coeff.size() == 1 ? 0 : k]);
  }
  const double span = d.x_m(n - 1) - d.x_m(0);
  for (Eigen::Index i = 1; i < n; ++i) {
    if (d.node_id[static_cast<std::size_t>(i)] == d.node_id[static_cast<std::size_t>(i - 1)])
      throw std::invalid_argument(
          fmt::format("deck node {} is listed twice", d.node_id[static_cast<std::size_t>(i)]));
    if (d.x_m(i) - d.x_m(i - 1) <= 1e-9 * std::max(span, 1.0))
      throw std::invalid_argument(fmt::format(
          "deck nodes {} and {} are both at x = {} m: the deck force model needs one line of "
          "nodes along the deck (e.g. the upwind girder), not two girders",
          d.node_id[static_cast<std::size_t>(i - 1)], d.node_id[static_cast<std::size_t>(i)],
          d.x_m(i)));
  }
  // Tributary lengths: half the distance to each neighbour (trapezoidal rule on the line).
  for (Eigen::Index i = 0; i < n; ++i) {
    const double left = i > 0 ? d.x_m(i) - d.x_m(i - 1) : 0.0;
    const double right = i + 1 < n ? d.x_m(i + 1) - d.x_m(i) : 0.0;
    d.tributary_m(i) = 0.5 * (left + right);
  }
  return d;
}

Eigen::MatrixXd interpolation_matrix(const Eigen::VectorXd& x_nodes, const Eigen::VectorXd& x_wind) {
  const Eigen::Index np = x_wind.size();
  if (np < 1) throw std::invalid_argument("the wind field has no points");
  for (Eigen::Index j = 1; j < np; ++j)
    if (!(x_wind(j) > x_wind(j - 1)))
      throw std::invalid_argument(fmt::format(
          "wind points {} and {} are not in strictly ascending x ({} m, {} m)", j - 1, j,
          x_wind(j - 1), x_wind(j)));
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(x_nodes.size(), np);
  for (Eigen::Index i = 0; i < x_nodes.size(); ++i) {
    const double x = x_nodes(i);
    if (np == 1 || x <= x_wind(0)) {
      W(i, 0) = 1;
    } else if (x >= x_wind(np - 1)) {
      W(i, np - 1) = 1;
    } else {
      const auto hi = std::upper_bound(x_wind.data(), x_wind.data() + np, x) - x_wind.data();
      const double t = (x - x_wind(hi - 1)) / (x_wind(hi) - x_wind(hi - 1));
      W(i, hi - 1) = 1 - t;
      W(i, hi) = t;
    }
  }
  return W;
}

DeckAero deck_aero(const DeckLine& deck, const Eigen::VectorXd& x_wind,
                   const Eigen::VectorXd& U_hat, double sin_beta, double air_density_kg_m3,
                   double scale) {
  DeckAero a;
  a.W = interpolation_matrix(deck.x_m, x_wind);
  a.U_y = a.W * (U_hat * sin_beta);  // Eq. (14a), interpolated to the nodes
  const Eigen::Index n = deck.x_m.size();
  a.f_mean.resize(n, 3);
  a.a_u.resize(n, 3);
  a.a_w.resize(n, 3);
  a.k_alpha.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& c = deck.coeff[static_cast<std::size_t>(i)];
    const double B = c.B_m, D = c.D_m, U = a.U_y(i);
    const double k = 0.5 * air_density_kg_m3 * U * scale;  // ½ρŪ_y, times the force scale
    // Eq. (18): mean forces on the true cross-section (B, not B / sin β).
    a.f_mean.row(i) << k * U * D * c.CD, k * U * B * c.CL, k * U * B * B * c.CM;
    // Eq. (19): buffeting, linear in u and w.
    a.a_u.row(i) << k * 2 * D * c.CD, k * 2 * B * c.CL, k * 2 * B * B * c.CM;
    a.a_w.row(i) << k * (D * c.dCD - B * c.CL), k * (B * c.dCL + D * c.CD), k * B * B * c.dCM;
    // Eq. (20): self-excited; the ṗ, ḣ terms are −a_u ṗ − a_w ḣ, the α term is this times α.
    a.k_alpha.row(i) << k * U * D * c.dCD, k * U * B * c.dCL, k * U * B * B * c.dCM;
  }
  return a;
}

DeckShapes deck_shapes(const modal::ModalBasis& basis, const DeckLine& deck) {
  const auto n = static_cast<Eigen::Index>(deck.node_id.size());
  const auto m = static_cast<Eigen::Index>(basis.num_modes_stored());
  DeckShapes s;
  s.p.resize(n, m);
  s.h.resize(n, m);
  s.alpha.resize(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index col = 6 * deck.basis_index[static_cast<std::size_t>(i)];
    s.p.row(i) = basis.shapes.col(col + 1).transpose();       // UY
    s.h.row(i) = basis.shapes.col(col + 2).transpose();       // UZ
    s.alpha.row(i) = -basis.shapes.col(col + 3).transpose();  // α = −RX
  }
  return s;
}

namespace {

// Σ_i L_i Φ_iᵀ (per-node 3-vector in p, h, α) for every column of `per_node` weights: returns
// the m × n matrix whose column i is L_i (Φ_p,i c_D,i + Φ_h,i c_L,i + Φ_α,i c_M,i).
Eigen::MatrixXd lumped_projection(const DeckShapes& s, const DeckLine& deck,
                                  const Eigen::MatrixX3d& per_node) {
  const Eigen::VectorXd L = deck.tributary_m;
  return (s.p.array().colwise() * (L.array() * per_node.col(0).array())).matrix().transpose() +
         (s.h.array().colwise() * (L.array() * per_node.col(1).array())).matrix().transpose() +
         (s.alpha.array().colwise() * (L.array() * per_node.col(2).array())).matrix().transpose();
}

}  // namespace

Eigen::VectorXd modal_mean_force(const DeckAero& aero, const DeckShapes& shapes,
                                 const DeckLine& deck) {
  return lumped_projection(shapes, deck, aero.f_mean).rowwise().sum();
}

ModalWindLoads compute_modal_wind_loads(const modal::ModalBasis& basis, const DeckLine& deck,
                                        const wind::WindFile& wind,
                                        const DeckForceOptions& options, int threads) {
  const Eigen::Index np = wind.x.size(), nt = wind.t.size();
  if (nt < 2) throw std::invalid_argument("the wind field needs at least 2 time samples");
  if (wind.u_tot.rows() != np || wind.w_tot.rows() != np || wind.u_tot.cols() != nt ||
      wind.w_tot.cols() != nt || wind.U.size() != np)
    throw std::invalid_argument(fmt::format(
        "wind field arrays disagree: {} points, {} samples, u_tot {}x{}, w_tot {}x{}, U {}", np,
        nt, wind.u_tot.rows(), wind.u_tot.cols(), wind.w_tot.rows(), wind.w_tot.cols(),
        wind.U.size()));
  const double dt = (wind.t(nt - 1) - wind.t(0)) / static_cast<double>(nt - 1);
  for (Eigen::Index k = 1; k < nt; ++k)
    if (std::abs(wind.t(k) - wind.t(k - 1) - dt) > 1e-6 * dt)
      throw std::invalid_argument(
          fmt::format("the wind field's time step is not uniform at sample {}", k));
  if (!(dt > 0)) throw std::invalid_argument("the wind field's time step is not positive");
  if (!(options.air_density_kg_m3 > 0) || !std::isfinite(options.force_scale) ||
      !(options.ramp_s >= 0))
    throw std::invalid_argument("air density must be > 0, force scale finite, ramp >= 0");

  const DeckAero aero = deck_aero(deck, wind.x, wind.U, wind.sin_beta, options.air_density_kg_m3,
                                  options.force_scale);
  const DeckShapes shapes = deck_shapes(basis, deck);
  const auto m = static_cast<Eigen::Index>(basis.num_modes_stored());

  ModalWindLoads out;
  out.dt_s = dt;
  // Modal projections per unit turbulence at each node, then through the interpolation to the
  // wind points: G_u, G_w are m × N_p.
  const Eigen::MatrixXd Pu = lumped_projection(shapes, deck, aero.a_u);
  const Eigen::MatrixXd Pw = lumped_projection(shapes, deck, aero.a_w);
  const Eigen::VectorXd q_mean = modal_mean_force(aero, shapes, deck);

  out.Q.resize(m, nt);
  if (options.buffeting) {
    const Eigen::MatrixXd Gu = Pu * aero.W, Gw = Pw * aero.W;
    // u = u_tot − Ū_y (Eq. 13a), w = w_tot (Eq. 13c): Q = G_u u_tot + G_w w_tot + (Q̄ − G_u Ū_y).
    const Eigen::VectorXd offset = q_mean - Gu * (wind.U * wind.sin_beta);
    constexpr Eigen::Index kBlock = 2048;  // samples per task (each column is independent)
    const auto blocks = static_cast<std::size_t>((nt + kBlock - 1) / kBlock);
    parallel_for(blocks, threads, [&](std::size_t b) {
      const Eigen::Index c0 = static_cast<Eigen::Index>(b) * kBlock, nc = std::min(kBlock, nt - c0);
      auto Qb = out.Q.middleCols(c0, nc);
      Qb.noalias() = Gu * wind.u_tot.middleCols(c0, nc);
      Qb.noalias() += Gw * wind.w_tot.middleCols(c0, nc);
      Qb.colwise() += offset;
    });
  } else {
    out.Q.colwise() = q_mean;
  }
  // The wind speed ramp (Sect. 5.3): every force of Eq. (18)-(19) is quadratic in the speed.
  out.ramp_s = options.ramp_s;
  for (Eigen::Index k = 0; k < nt; ++k) {
    const double r = wind_ramp_factor(static_cast<double>(k) * dt, options.ramp_s);
    if (r >= 1) break;
    out.Q.col(k) *= r * r;
  }

  out.C_ae = Eigen::MatrixXd::Zero(m, m);
  out.K_ae = Eigen::MatrixXd::Zero(m, m);
  if (options.self_excited) {
    // f_se = −a_u ṗ − a_w ḣ + k_α α (Eq. 20) = −C_se ẋ − K_se x, so per node
    // C_ae = Σ L (Φᵀ a_u) φ_pᵀ + (Φᵀ a_w) φ_hᵀ and K_ae = −Σ L (Φᵀ k_α) φ_αᵀ.
    out.C_ae.noalias() = Pu * shapes.p;
    out.C_ae.noalias() += Pw * shapes.h;
    out.K_ae.noalias() = -lumped_projection(shapes, deck, aero.k_alpha) * shapes.alpha;
  }
  return out;
}

}  // namespace wvbi::buffeting
