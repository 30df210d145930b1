#include "wvbi/vbi/deck_line.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace wvbi::vbi {

namespace {

bool is_three_node(const std::string& type) { return type.rfind("B32", 0) == 0; }

}  // namespace

DeckLine::DeckLine(const modal::ModalBasis& basis, const std::string& node_set) : node_set_(node_set) {
  const auto set_it = basis.node_sets.find(node_set);
  if (set_it == basis.node_sets.end() || set_it->second.empty())
    throw std::invalid_argument(fmt::format("deck line: the modal basis has no node set '{}'", node_set));
  if (basis.element_ids.empty())
    throw std::invalid_argument(
        "deck line: the modal basis has no element connectivity (/elements); recompute it with this "
        "version of `wvbi modal`");
  std::unordered_map<std::int64_t, int> index_of;
  for (std::size_t i = 0; i < basis.node_ids.size(); ++i) index_of[basis.node_ids[i]] = static_cast<int>(i);
  const std::unordered_set<std::int64_t> in_set(set_it->second.begin(), set_it->second.end());

  struct Raw {
    std::int64_t id;
    int kind;
    std::array<int, 3> basis_node;  // ordered by x
    double x0, x1, xm;
  };
  std::vector<Raw> raw;
  for (std::size_t e = 0; e < basis.element_ids.size(); ++e) {
    const auto& nodes = basis.element_nodes[e];
    const int kind = is_three_node(basis.element_types[e]) ? 3 : 2;
    bool all_in = true;
    std::array<int, 3> bn{-1, -1, -1};
    for (int k = 0; k < kind; ++k) {
      const std::int64_t id = nodes[static_cast<std::size_t>(k)];
      if (!in_set.count(id) || !index_of.count(id)) {
        all_in = false;
        break;
      }
      bn[static_cast<std::size_t>(k)] = index_of.at(id);
    }
    if (!all_in) continue;
    // B32 connectivity is end, middle, end: keep the ends in slots 0 and 1, the middle in 2.
    const int a = bn[0], b = kind == 3 ? bn[2] : bn[1];
    const Eigen::RowVector3d pa = basis.coords.row(a), pb = basis.coords.row(b);
    const double chord = (pb - pa).norm(), dx = pb.x() - pa.x();
    if (!(chord > 0) || std::abs(dx) < 0.99 * chord)
      throw std::invalid_argument(fmt::format(
          "deck line '{}': element {} is not along global X (chord {:.4g} m, x-projection {:.4g} m); a deck "
          "line must run along X (docs/conventions.md)",
          node_set, basis.element_ids[e], chord, dx));
    Raw r{basis.element_ids[e], kind, {dx > 0 ? a : b, dx > 0 ? b : a, kind == 3 ? bn[1] : -1}, 0, 0, 0};
    r.x0 = basis.coords(r.basis_node[0], 0);
    r.x1 = basis.coords(r.basis_node[1], 0);
    r.xm = kind == 3 ? basis.coords(r.basis_node[2], 0) : 0.5 * (r.x0 + r.x1);
    if (kind == 3 && !(r.xm > r.x0 && r.xm < r.x1))
      throw std::invalid_argument(fmt::format("deck line '{}': the middle node of B32 element {} is not between its ends",
                                              node_set, r.id));
    raw.push_back(r);
  }
  if (raw.empty())
    throw std::invalid_argument(fmt::format("deck line '{}': no beam element has all its nodes in the set", node_set));
  std::sort(raw.begin(), raw.end(), [](const Raw& p, const Raw& q) { return p.x0 < q.x0; });
  const double length = raw.back().x1 - raw.front().x0;
  const double tol = 1e-9 * std::max(1.0, length);
  for (std::size_t i = 1; i < raw.size(); ++i)
    if (std::abs(raw[i].x0 - raw[i - 1].x1) > tol)
      throw std::invalid_argument(fmt::format(
          "deck line '{}': elements {} and {} do not meet (x = {:.6g} m and {:.6g} m): the set must be one "
          "chain of elements along X without gaps or overlaps",
          node_set, raw[i - 1].id, raw[i].id, raw[i - 1].x1, raw[i].x0));

  std::unordered_map<int, int> line_of;  // basis node -> line node
  auto line_node = [&](int b) {
    const auto [it, inserted] = line_of.try_emplace(b, static_cast<int>(node_index_.size()));
    if (inserted) node_index_.push_back(b);
    return it->second;
  };
  x_.push_back(raw.front().x0);
  for (const Raw& r : raw) {
    Element el;
    el.kind = r.kind;
    el.node = {line_node(r.basis_node[0]), line_node(r.basis_node[1]), r.kind == 3 ? line_node(r.basis_node[2]) : -1};
    el.x0 = r.x0;
    el.x1 = r.x1;
    el.xm = r.xm;
    elements_.push_back(el);
    x_.push_back(r.x1);
  }
  for (int b : node_index_) {
    y_centroid_ += basis.coords(b, 1);
    z_centroid_ += basis.coords(b, 2);
  }
  y_centroid_ /= static_cast<double>(node_index_.size());
  double shortest = length;
  for (const Element& el : elements_) shortest = std::min(shortest, el.x1 - el.x0);
  tol_ = 1e-9 * shortest;
  z_centroid_ /= static_cast<double>(node_index_.size());
}

Eigen::MatrixXd DeckLine::shape_table(const modal::ModalBasis& basis) const {
  const Eigen::Index m = static_cast<Eigen::Index>(basis.num_modes_stored());
  Eigen::MatrixXd t(m, kComponents * num_nodes());
  // No modes (a rigid deck): nothing to copy, and a column of a matrix without storage would
  // offset a null pointer (UB that UBSan reports).
  if (m == 0) return t;
  for (int i = 0; i < num_nodes(); ++i) {
    const Eigen::Index c = 6 * node_index_[static_cast<std::size_t>(i)];
    t.col(kComponents * i + kUY) = basis.shapes.col(c + 1);
    t.col(kComponents * i + kUZ) = basis.shapes.col(c + 2);
    t.col(kComponents * i + kRX) = basis.shapes.col(c + 3);
    t.col(kComponents * i + kMinusRY) = -basis.shapes.col(c + 4);
    t.col(kComponents * i + kRZ) = basis.shapes.col(c + 5);
  }
  return t;
}

int DeckLine::find_element(double x) const {
  // x_[e] <= x < x_[e+1]; the last element takes x == x_end.
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const auto e = static_cast<int>(it - x_.begin()) - 1;
  return std::clamp(e, 0, num_elements() - 1);
}

namespace {

// Cubic Hermite on [0, L]: values and d/dx at ξ = s/L for (v1, θ1, v2, θ2), θ = dv/dx.
void hermite(double xi, double L, double (&N)[4], double (&dN)[4]) {
  const double x2 = xi * xi, x3 = x2 * xi;
  N[0] = 1 - 3 * x2 + 2 * x3;
  N[1] = L * (xi - 2 * x2 + x3);
  N[2] = 3 * x2 - 2 * x3;
  N[3] = L * (-x2 + x3);
  dN[0] = (-6 * xi + 6 * x2) / L;
  dN[1] = 1 - 4 * xi + 3 * x2;
  dN[2] = (6 * xi - 6 * x2) / L;
  dN[3] = -2 * xi + 3 * x2;
}

// Quadratic Lagrange through x0 < xm < x1 (slots 0, 1 = ends, 2 = middle).
void lagrange3(double x, double x0, double x1, double xm, double (&N)[3], double (&dN)[3]) {
  const double xs[3] = {x0, x1, xm};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double den = (xs[i] - xs[j]) * (xs[i] - xs[k]);
    N[i] = (x - xs[j]) * (x - xs[k]) / den;
    dN[i] = ((x - xs[j]) + (x - xs[k])) / den;
  }
}

void push(Stencil& s, int column, double w, double dw) {
  const auto i = static_cast<std::size_t>(s.count++);
  s.column[i] = column;
  s.w[i] = w;
  s.dw[i] = dw;
}

}  // namespace

template <class Add>
Stencil DeckLine::at(double x, Add add) const {
  const int e = find_element(x);
  const Element& el = elements_[static_cast<std::size_t>(e)];
  Stencil s;
  const double tol = tol_;
  if ((e == 0 && std::abs(x - el.x0) <= tol) || (e + 1 == num_elements() && std::abs(x - el.x1) <= tol)) {
    add(el, e == 0 ? el.x0 : el.x1, 1.0, s);
    for (int i = 0; i < s.count; ++i) s.dw[static_cast<std::size_t>(i)] *= 0.5;
  } else if (e > 0 && std::abs(x - el.x0) <= tol) {
    add(elements_[static_cast<std::size_t>(e - 1)], el.x0, 0.5, s);
    add(el, el.x0, 0.5, s);
  } else if (e + 1 < num_elements() && std::abs(x - el.x1) <= tol) {
    add(el, el.x1, 0.5, s);
    add(elements_[static_cast<std::size_t>(e + 1)], el.x1, 0.5, s);
  } else {
    add(el, x, 1.0, s);
  }
  return s;
}

Stencil DeckLine::vertical(double x, double y_rel) const {
  return at(x, [&](const Element& el, double xe, double scale, Stencil& s) { add_vertical(el, xe, y_rel, scale, s); });
}

Stencil DeckLine::lateral(double x, double sign) const {
  return at(x, [&](const Element& el, double xe, double scale, Stencil& s) { add_lateral(el, xe, sign, scale, s); });
}

void DeckLine::add_vertical(const Element& el, double x, double y_rel, double f, Stencil& s) const {
  if (el.kind == 2) {
    const double L = el.x1 - el.x0, xi = (x - el.x0) / L;
    double N[4], dN[4];
    hermite(xi, L, N, dN);
    const int a = kComponents * el.node[0], b = kComponents * el.node[1];
    push(s, a + kUZ, f * N[0], f * dN[0]);
    push(s, a + kMinusRY, f * N[1], f * dN[1]);  // UZ' = -RY
    push(s, b + kUZ, f * N[2], f * dN[2]);
    push(s, b + kMinusRY, f * N[3], f * dN[3]);
    push(s, a + kRX, f * y_rel * (1 - xi), -f * y_rel / L);
    push(s, b + kRX, f * y_rel * xi, f * y_rel / L);
  } else {
    double N[3], dN[3];
    lagrange3(x, el.x0, el.x1, el.xm, N, dN);
    for (int k = 0; k < 3; ++k) {
      const int c = kComponents * el.node[static_cast<std::size_t>(k)];
      push(s, c + kUZ, f * N[k], f * dN[k]);
      push(s, c + kRX, f * y_rel * N[k], f * y_rel * dN[k]);
    }
  }
}

void DeckLine::add_lateral(const Element& el, double x, double sign, double f, Stencil& s) const {
  const double g = f * sign;
  if (el.kind == 2) {
    const double L = el.x1 - el.x0, xi = (x - el.x0) / L;
    double N[4], dN[4];
    hermite(xi, L, N, dN);
    const int a = kComponents * el.node[0], b = kComponents * el.node[1];
    push(s, a + kUY, g * N[0], g * dN[0]);
    push(s, a + kRZ, g * N[1], g * dN[1]);  // UY' = RZ
    push(s, b + kUY, g * N[2], g * dN[2]);
    push(s, b + kRZ, g * N[3], g * dN[3]);
  } else {
    double N[3], dN[3];
    lagrange3(x, el.x0, el.x1, el.xm, N, dN);
    for (int k = 0; k < 3; ++k) push(s, kComponents * el.node[static_cast<std::size_t>(k)] + kUY, g * N[k], g * dN[k]);
  }
}

}  // namespace wvbi::vbi
