#include "modal/zero_modes.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace wvbi::modal {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[static_cast<std::size_t>(a)] != a) {
      parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
      a = parent[static_cast<std::size_t>(a)];
    }
    return a;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
};

constexpr const char* kDofNames[6] = {"UX", "UY", "UZ", "RX", "RY", "RZ"};

}  // namespace

ZeroModeReport diagnose_zero_modes(const FeSystem& sys, const EigenResult& eig) {
  ZeroModeReport report;
  const int n_nodes = sys.num_nodes();
  const Eigen::Index full = sys.K_full.rows();
  if (n_nodes == 0 || full != 6 * n_nodes) return report;

  // Parts: nodes joined by an element (an entry of K_full or M_full between them) or by a
  // constraint (a column of T reaching DOFs of several nodes).
  UnionFind uf(n_nodes);
  std::vector<char> active(static_cast<std::size_t>(n_nodes), 0);
  for (const SpMat* A : {&sys.K_full, &sys.M_full})
    for (int c = 0; c < A->outerSize(); ++c)
      for (SpMat::InnerIterator it(*A, c); it; ++it) {
        if (it.value() == 0) continue;
        const int a = static_cast<int>(it.row() / 6), b = c / 6;
        active[static_cast<std::size_t>(a)] = active[static_cast<std::size_t>(b)] = 1;
        uf.unite(a, b);
      }
  for (int c = 0; c < sys.T.outerSize(); ++c) {
    int first = -1;
    for (SpMat::InnerIterator it(sys.T, c); it; ++it) {
      const int a = static_cast<int>(it.row() / 6);
      if (first < 0) first = a;
      else uf.unite(first, a);
    }
  }
  // Fixed DOFs: connected (stiffness or mass reaches them) but neither free nor dependent.
  std::vector<char> dependent_row(static_cast<std::size_t>(full), 0);
  for (int c = 0; c < sys.T.outerSize(); ++c)
    for (SpMat::InnerIterator it(sys.T, c); it; ++it) dependent_row[static_cast<std::size_t>(it.row())] = 1;
  const Eigen::VectorXd kdiag = sys.K_full.diagonal(), mdiag = sys.M_full.diagonal();
  std::vector<int> part_of_root(static_cast<std::size_t>(n_nodes), -1), part_of(static_cast<std::size_t>(n_nodes), -1);
  for (int i = 0; i < n_nodes; ++i) {
    if (!active[static_cast<std::size_t>(i)]) continue;
    const int r = uf.find(i);
    int& p = part_of_root[static_cast<std::size_t>(r)];
    if (p < 0) {
      p = static_cast<int>(report.parts.size());
      ModelPart part;
      part.first_node = part.last_node = sys.node_ids[static_cast<std::size_t>(i)];
      report.parts.push_back(part);
    }
    part_of[static_cast<std::size_t>(i)] = p;
    ModelPart& part = report.parts[static_cast<std::size_t>(p)];
    ++part.nodes;
    part.first_node = std::min(part.first_node, sys.node_ids[static_cast<std::size_t>(i)]);
    part.last_node = std::max(part.last_node, sys.node_ids[static_cast<std::size_t>(i)]);
    for (int d = 0; d < 6; ++d) {
      const Eigen::Index r = 6 * i + d;
      if (!dependent_row[static_cast<std::size_t>(r)] && (kdiag[r] != 0 || mdiag[r] != 0)) part.grounded = true;
    }
  }

  // Zero modes, relative to the middle of the discrete spectrum.
  double ratio_sum = 0;
  long ratio_count = 0;
  for (Eigen::Index i = 0; i < sys.K.rows(); ++i)
    if (sys.M.coeff(i, i) > 0 && sys.K.coeff(i, i) > 0) {
      ratio_sum += sys.K.coeff(i, i) / sys.M.coeff(i, i);
      ++ratio_count;
    }
  report.zero_level_omega2 = 1e-12 * (ratio_count > 0 ? ratio_sum / double(ratio_count) : 1.0);
  std::vector<Eigen::Index> zero;
  for (Eigen::Index k = 0; k < eig.omega2.size(); ++k)
    if (std::abs(eig.omega2[k]) <= report.zero_level_omega2) zero.push_back(k);
  report.zero_modes = static_cast<int>(zero.size());

  if (!zero.empty() && eig.phi.rows() == sys.T.cols()) {
    // Full-DOF shapes of the zero modes, M_full-orthonormal (the reduced ones are M-orthonormal).
    Eigen::MatrixXd Z(full, static_cast<Eigen::Index>(zero.size()));
    for (std::size_t c = 0; c < zero.size(); ++c) Z.col(static_cast<Eigen::Index>(c)) = sys.T * eig.phi.col(zero[c]);
    const Eigen::MatrixXd MZ = sys.M_full * Z;
    // Each zero mode belongs to the part holding most of its kinetic energy.
    std::vector<std::vector<Eigen::Index>> modes_of(report.parts.size());
    for (Eigen::Index c = 0; c < Z.cols(); ++c) {
      std::vector<double> energy(report.parts.size(), 0.0);
      for (Eigen::Index r = 0; r < full; ++r) {
        const int p = part_of[static_cast<std::size_t>(r / 6)];
        if (p >= 0) energy[static_cast<std::size_t>(p)] += Z(r, c) * MZ(r, c);
      }
      const auto best = std::max_element(energy.begin(), energy.end()) - energy.begin();
      if (!energy.empty()) modes_of[static_cast<std::size_t>(best)].push_back(c);
    }
    for (std::size_t p = 0; p < report.parts.size(); ++p) {
      ModelPart& part = report.parts[p];
      part.zero_modes = static_cast<int>(modes_of[p].size());
      if (modes_of[p].empty()) continue;
      Eigen::MatrixXd Zp(full, part.zero_modes);
      for (int c = 0; c < part.zero_modes; ++c) {
        Zp.col(c) = Z.col(modes_of[p][static_cast<std::size_t>(c)]);
        for (Eigen::Index r = 0; r < full; ++r)
          if (part_of[static_cast<std::size_t>(r / 6)] != static_cast<int>(p)) Zp(r, c) = 0;
      }
      // The rigid motions of the part (restricted to its nodes), M_full-weighted: what of the
      // zero-mode space they explain are rigid-body modes, the rest are mechanisms.
      Eigen::MatrixXd R(full, 6);
      for (int d = 0; d < 6; ++d) {
        R.col(d) = rigid_body_vector(sys, d, sys.mass_centre);
        for (Eigen::Index r = 0; r < full; ++r)
          if (part_of[static_cast<std::size_t>(r / 6)] != static_cast<int>(p)) R(r, d) = 0;
      }
      const Eigen::MatrixXd MR = sys.M_full * R;
      const Eigen::MatrixXd RMR = R.transpose() * MR;
      const Eigen::MatrixXd MZp = sys.M_full * Zp;
      Eigen::MatrixXd residual = Zp;
      if (!part.grounded) {
        // (Pseudo-inverse: a part without rotary inertia has a singular RᵀMR.)
        const Eigen::MatrixXd coef = RMR.completeOrthogonalDecomposition().solve(R.transpose() * MZp);
        residual -= R * coef;
      }
      const Eigen::MatrixXd Mres = sys.M_full * residual;
      const double total = (Zp.cwiseProduct(MZp)).sum();
      const double unexplained = (residual.cwiseProduct(Mres)).sum();
      part.mechanisms = static_cast<int>(std::lround(part.zero_modes * unexplained / std::max(total, 1e-300)));
      part.rigid_body_modes = part.zero_modes - part.mechanisms;
      if (part.mechanisms > 0) {
        std::array<double, 6> by_dof{};
        std::vector<std::pair<double, int>> by_node;
        for (int i = 0; i < n_nodes; ++i) {
          if (part_of[static_cast<std::size_t>(i)] != static_cast<int>(p)) continue;
          double e = 0;
          for (int d = 0; d < 6; ++d) {
            const double de = residual.row(6 * i + d).dot(Mres.row(6 * i + d));
            by_dof[static_cast<std::size_t>(d)] += de;
            e += de;
          }
          by_node.emplace_back(e, i);
        }
        part.mechanism_dof = kDofNames[std::max_element(by_dof.begin(), by_dof.end()) - by_dof.begin()];
        std::sort(by_node.begin(), by_node.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        double sum = 0, all = 0;
        for (const auto& e : by_node) all += e.first;
        part.mechanism_first_node = part.mechanism_last_node = sys.node_ids[static_cast<std::size_t>(by_node.front().second)];
        for (const auto& [e, i] : by_node) {
          if (sum >= 0.99 * all) break;
          sum += e;
          ++part.mechanism_nodes;
          part.mechanism_first_node = std::min(part.mechanism_first_node, sys.node_ids[static_cast<std::size_t>(i)]);
          part.mechanism_last_node = std::max(part.mechanism_last_node, sys.node_ids[static_cast<std::size_t>(i)]);
        }
      }
    }
  }

  // Messages.
  const auto node_range = [](std::int64_t a, std::int64_t b, int count) {
    return a == b ? fmt::format("node {}", a) : fmt::format("{} nodes, ids {}..{}", count, a, b);
  };
  if (report.parts.size() > 1) {
    std::string list;
    for (std::size_t p = 0; p < report.parts.size() && p < 8; ++p) {
      const ModelPart& part = report.parts[p];
      list += fmt::format("{}part {}: {}, {}", p ? "; " : "", p + 1, node_range(part.first_node, part.last_node, part.nodes),
                          part.grounded ? "supported" : "free-floating");
    }
    if (report.parts.size() > 8) list += fmt::format("; and {} more", report.parts.size() - 8);
    report.messages.push_back(fmt::format("the model falls apart into {} disconnected parts (no element or "
                                          "constraint joins them): {}", report.parts.size(), list));
  }
  for (std::size_t p = 0; p < report.parts.size(); ++p) {
    const ModelPart& part = report.parts[p];
    const std::string where = report.parts.size() > 1 ? fmt::format(" of part {}", p + 1) : std::string();
    if (part.rigid_body_modes > 0)
      report.messages.push_back(fmt::format("{} rigid-body mode(s){} ({}, not supported): f = 0 within rounding",
                                            part.rigid_body_modes, where,
                                            node_range(part.first_node, part.last_node, part.nodes)));
    if (part.mechanisms > 0)
      report.messages.push_back(fmt::format(
          "{} mechanism(s){}: zero-frequency motion, mostly {}, at {} (99 % of its kinetic energy): "
          "a DOF no element or support restrains (e.g. an untied bearing rotation)",
          part.mechanisms, where, part.mechanism_dof,
          node_range(part.mechanism_first_node, part.mechanism_last_node, part.mechanism_nodes)));
  }
  return report;
}

}  // namespace wvbi::modal
