// assemble(): element matrices into K_full, M_full on a block pattern, then the constraint
// transformation and the reduced pencil K = Tᵀ K_full T, M = Tᵀ M_full T.

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <array>
#include <chrono>
#include <stdexcept>
#include <cmath>
#include <unordered_map>

#include "block_assembler.hpp"
#include "meshio/tolerances.hpp"
#include "reduction.hpp"
#include "modal/beam_element.hpp"
#include "modal/constraints.hpp"
#include "modal/fe_system.hpp"

namespace wvbi::modal {

namespace {

using meshio::ElementKind;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool is_beam(ElementKind k) {
  return k == ElementKind::Beam2Timoshenko || k == ElementKind::Beam2Euler ||
         k == ElementKind::Beam3Timoshenko;
}

int expected_nodes(ElementKind k) {
  switch (k) {
    case ElementKind::Beam3Timoshenko: return 3;
    case ElementKind::PointMass:
    case ElementKind::RotaryInertia:
    case ElementKind::Spring1: return 1;
    default: return 2;
  }
}

// Which property card (by index into its model vector) each element uses, from ELSET names.
struct PropertyMap {
  std::vector<int> of_element;  // element index -> property index, −1 if none
  std::vector<const SourceLocation*> where;
};

class ElementSets {
 public:
  explicit ElementSets(const meshio::Model& m) : model_(m) {
    index_.reserve(m.elements.size());
    for (std::size_t i = 0; i < m.elements.size(); ++i) index_.emplace(m.elements[i].id, i);
  }
  // Element indices of the set `name` (an *ELSET, or the ELSET= of *ELEMENT blocks).
  std::vector<std::size_t> members(const std::string& name) const {
    std::vector<std::size_t> out;
    if (auto it = model_.element_sets.find(name); it != model_.element_sets.end()) {
      for (std::int64_t id : it->second)
        if (auto e = index_.find(id); e != index_.end()) out.push_back(e->second);
    } else {
      for (std::size_t i = 0; i < model_.elements.size(); ++i)
        if (model_.elements[i].elset == name) out.push_back(i);
    }
    return out;
  }
  // Assigns property `p` (card at `where`, kind `what`) to every member of `elset`.
  void assign(PropertyMap& map, const std::string& elset, int p, const SourceLocation& where,
              const char* what, Diagnostics& diag) const {
    const auto elems = members(elset);
    if (elems.empty())
      diag.error(where, fmt::format("{}: ELSET={} has no elements", what, elset));
    for (std::size_t e : elems) {
      if (map.of_element[e] >= 0 && map.of_element[e] != p) {
        diag.error(where, fmt::format("{}: element {} already has one, given at {}", what,
                                      model_.elements[e].id, map.where[e]->str()));
        continue;
      }
      map.of_element[e] = p;
      map.where[e] = &where;
    }
  }

 private:
  const meshio::Model& model_;
  std::unordered_map<std::int64_t, std::size_t> index_;
};

template <class Vec>
PropertyMap map_properties(const meshio::Model& m, const ElementSets& sets, const Vec& cards,
                           const char* what, Diagnostics& diag) {
  PropertyMap map{std::vector<int>(m.elements.size(), -1),
                  std::vector<const SourceLocation*>(m.elements.size(), nullptr)};
  for (std::size_t p = 0; p < cards.size(); ++p)
    sets.assign(map, cards[p].elset, static_cast<int>(p), cards[p].where, what, diag);
  return map;
}

bool lumped_mass(const meshio::Element& e, const SectionProperties& s, const AssemblyOptions& o) {
  switch (o.mass) {
    case AssemblyOptions::Mass::Consistent: return false;
    case AssemblyOptions::Mass::Lumped: return true;
    case AssemblyOptions::Mass::Auto: break;
  }
  // Abaqus/Standard: LUMPED= concerns only the linear Timoshenko beams (default YES); the others
  // use their consistent mass.
  return e.kind == ElementKind::Beam2Timoshenko && (!s.lumped_given || s.lumped);
}

}  // namespace

int FeSystem::node_index(std::int64_t id) const {
  for (std::size_t i = 0; i < node_ids.size(); ++i)
    if (node_ids[i] == id) return static_cast<int>(i);
  return -1;
}

Eigen::VectorXd rigid_body_vector(const FeSystem& sys, int direction, const Eigen::Vector3d& ref) {
  const int n = sys.num_nodes();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(6 * n);
  if (direction < 3) {
    for (int i = 0; i < n; ++i) r(6 * i + direction) = 1;
    return r;
  }
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e(direction - 3) = 1;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d x = sys.coords.row(i).transpose() - ref;
    r.segment<3>(6 * i) = e.cross(x);
    r.segment<3>(6 * i + 3) = e;
  }
  return r;
}

FeSystem assemble(const meshio::Model& model, const AssemblyOptions& options) {
  const auto t0 = Clock::now();
  Diagnostics diag;
  FeSystem sys;
  if (model.elements.empty()) {
    // Nothing carries stiffness or mass: say so about the deck instead of a solver's
    // "at most -1 modes" later.
    diag.error(SourceLocation{model.source, 0, 0},
               fmt::format("the deck has no elements ({} nodes, no *ELEMENT): there is nothing to assemble",
                           model.nodes.size()));
    diag.throw_if_errors();
  }
  const int n_nodes = static_cast<int>(model.nodes.size());
  sys.node_ids.reserve(model.nodes.size());
  sys.coords.resize(n_nodes, 3);
  for (int i = 0; i < n_nodes; ++i) {
    const auto& nd = model.nodes[static_cast<std::size_t>(i)];
    sys.node_ids.push_back(nd.id);
    sys.coords.row(i) << nd.x[0], nd.x[1], nd.x[2];
  }

  // Sections and properties per element.
  std::vector<SectionProperties> sections;
  sections.reserve(model.beam_sections.size());
  for (const auto& s : model.beam_sections) {
    try {
      sections.push_back(section_properties(s, model));
      // (An explicit DENSITY=0.0 of a general section is the user's statement: no warning.)
      const bool explicit_zero = s.shape == meshio::SectionShape::General && s.density && *s.density == 0.0;
      if (sections.back().density == 0 && !explicit_zero)
        sys.warnings.push_back({Severity::Warning, s.where,
                                fmt::format("beam section for ELSET={} has no density: its "
                                            "elements are massless",
                                            s.elset)});
    } catch (const SourceError& e) {
      for (const auto& d : e.diagnostics()) diag.error(d.where, d.message);
      sections.emplace_back();
    }
  }
  const ElementSets sets(model);
  // The importer records each beam's section (Element::section); models built in code may not.
  bool importer_sections = !model.elements.empty();
  for (const auto& el : model.elements)
    if (is_beam(el.kind) && el.section < 0) importer_sections = false;
  PropertyMap section_of;
  if (importer_sections) {
    section_of.of_element.reserve(model.elements.size());
    for (const auto& el : model.elements) section_of.of_element.push_back(is_beam(el.kind) ? el.section : -1);
    for (int s : section_of.of_element)
      if (s >= static_cast<int>(model.beam_sections.size()))
        throw std::logic_error("assemble: Element::section out of range");
  } else {
    section_of = map_properties(model, sets, model.beam_sections, "*BEAM SECTION", diag);
  }
  const auto mass_of = map_properties(model, sets, model.point_masses, "*MASS", diag);
  const auto rotary_of = map_properties(model, sets, model.rotary_inertias, "*ROTARY INERTIA", diag);
  const auto spring_of = map_properties(model, sets, model.springs, "*SPRING", diag);

  // Element connectivity as node indices; validation.
  const std::size_t n_elem = model.elements.size();
  std::vector<std::array<int, 3>> conn(n_elem, {-1, -1, -1});
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(3 * n_elem);
  for (std::size_t e = 0; e < n_elem; ++e) {
    const auto& el = model.elements[e];
    const int need = expected_nodes(el.kind);
    if (static_cast<int>(el.nodes.size()) != need) {
      diag.error(el.where, fmt::format("element {} ({}) has {} nodes, expected {}", el.id,
                                       el.type_name, el.nodes.size(), need));
      continue;
    }
    bool ok = true;
    for (int k = 0; k < need; ++k) {
      const meshio::Node* p = model.find_node(el.nodes[static_cast<std::size_t>(k)]);
      if (!p) {
        diag.error(el.where, fmt::format("element {}: node {} is not defined", el.id,
                                         el.nodes[static_cast<std::size_t>(k)]));
        ok = false;
      } else {
        conn[e][static_cast<std::size_t>(k)] = static_cast<int>(p - model.nodes.data());
      }
    }
    if (!ok) continue;
    const char* missing = nullptr;
    if (is_beam(el.kind) && section_of.of_element[e] < 0) missing = "*BEAM SECTION";
    if (el.kind == ElementKind::PointMass && mass_of.of_element[e] < 0) missing = "*MASS";
    if (el.kind == ElementKind::RotaryInertia && rotary_of.of_element[e] < 0) missing = "*ROTARY INERTIA";
    if ((el.kind == ElementKind::Spring1 || el.kind == ElementKind::Spring2 ||
         el.kind == ElementKind::SpringA) && spring_of.of_element[e] < 0)
      missing = "*SPRING";
    if (missing) {
      diag.error(el.where, fmt::format("element {} ({}) has no {} (ELSET={})", el.id, el.type_name,
                                       missing, el.elset));
      continue;
    }
    for (int a = 0; a < need; ++a)
      for (int b = a + 1; b < need; ++b) pairs.emplace_back(conn[e][a], conn[e][b]);
  }
  diag.throw_if_errors();

  const detail::BlockAssembler pattern(n_nodes, std::move(pairs));
  sys.K_full = pattern.make_matrix();
  sys.M_full = pattern.make_matrix();

  const BeamMassChoice base_mass{false, options.beam_rotary_inertia};
  std::vector<BeamRigidity> rigidity;
  rigidity.reserve(sections.size());
  for (const auto& s : sections) rigidity.push_back(beam_rigidity(s));
  Mat12 K12, M12;
  Mat18 K18, M18;
  for (std::size_t e = 0; e < n_elem; ++e) {
    const auto& el = model.elements[e];
    const auto& c = conn[e];
    const Eigen::Vector3d x0 = sys.coords.row(c[0]).transpose();
    switch (el.kind) {
      case ElementKind::Beam2Timoshenko:
      case ElementKind::Beam2Euler:
      case ElementKind::Beam3Timoshenko: {
        const auto si = static_cast<std::size_t>(section_of.of_element[e]);
        const auto& sec = sections[si];
        const int last = el.kind == ElementKind::Beam3Timoshenko ? 2 : 1;
        const Eigen::Vector3d x1 = sys.coords.row(c[static_cast<std::size_t>(last)]).transpose();
        const auto frame = beam_frame(x0, x1, sec);
        if (!frame) {
          diag.error(el.where,
                     (x1 - x0).norm() == 0
                         ? fmt::format("element {} ({}) has zero length", el.id, el.type_name)
                         : fmt::format("element {} ({}) is parallel to the n1 direction ({}, {}, {}) "
                                       "of its section (ELSET={}): give another n1 on the section's "
                                       "second data line",
                                       el.id, el.type_name, sec.n1_approx.x(), sec.n1_approx.y(),
                                       sec.n1_approx.z(), model.beam_sections[si].elset));
          continue;
        }
        BeamMassChoice mc = base_mass;
        mc.lumped = lumped_mass(el, sec, options);
        if (el.kind == ElementKind::Beam3Timoshenko) {
          const Eigen::Vector3d xm = sys.coords.row(c[1]).transpose() - x0;
          const Eigen::Vector3d t = frame->R.row(0).transpose();
          const double s_mid = xm.dot(t);
          if ((xm - s_mid * t).norm() > tol::kMidNodeOffChordRel * frame->length ||
              std::abs(s_mid / frame->length - 0.5) > 0.2) {
            diag.error(el.where, fmt::format("element {} (B32): the middle node {} is not near the "
                                             "middle of the straight line between the end nodes "
                                             "(curved B32 elements are not supported)",
                                             el.id, el.nodes[1]));
            continue;
          }
          beam3_matrices(*frame, rigidity[si], s_mid, mc, K18, M18);
          const int nodes[3] = {c[0], c[1], c[2]};
          pattern.add(sys.K_full, nodes, K18);
          pattern.add(sys.M_full, nodes, M18);
        } else {
          beam2_matrices(*frame, rigidity[si], el.kind == ElementKind::Beam2Timoshenko, mc, K12, M12);
          const int nodes[2] = {c[0], c[1]};
          pattern.add(sys.K_full, nodes, K12);
          pattern.add(sys.M_full, nodes, M12);
        }
        break;
      }
      case ElementKind::PointMass: {
        const double m = model.point_masses[static_cast<std::size_t>(mass_of.of_element[e])].mass;
        Eigen::Matrix<double, 6, 6> M6 = Eigen::Matrix<double, 6, 6>::Zero();
        M6.diagonal().head<3>().setConstant(m);
        const int nodes[1] = {c[0]};
        pattern.add(sys.M_full, nodes, M6);
        break;
      }
      case ElementKind::RotaryInertia: {
        const auto& ri = model.rotary_inertias[static_cast<std::size_t>(rotary_of.of_element[e])];
        Eigen::Matrix<double, 6, 6> M6 = Eigen::Matrix<double, 6, 6>::Zero();
        M6.bottomRightCorner<3, 3>() << ri.I11, ri.I12, ri.I13, ri.I12, ri.I22, ri.I23, ri.I13,
            ri.I23, ri.I33;
        const int nodes[1] = {c[0]};
        pattern.add(sys.M_full, nodes, M6);
        break;
      }
      case ElementKind::Spring1:
      case ElementKind::Spring2:
      case ElementKind::SpringA: {
        const auto& sp = model.springs[static_cast<std::size_t>(spring_of.of_element[e])];
        const double k = sp.stiffness;
        if (el.kind == ElementKind::Spring1) {
          if (sp.dof1 < 1 || sp.dof1 > 6) {
            diag.error(sp.where, fmt::format("*SPRING for SPRING1: DOF {} is not within 1..6", sp.dof1));
            continue;
          }
          Eigen::Matrix<double, 6, 6> K6 = Eigen::Matrix<double, 6, 6>::Zero();
          K6(sp.dof1 - 1, sp.dof1 - 1) = k;
          const int nodes[1] = {c[0]};
          pattern.add(sys.K_full, nodes, K6);
          break;
        }
        K12.setZero();
        if (el.kind == ElementKind::Spring2) {
          if (sp.dof1 < 1 || sp.dof1 > 6 || sp.dof2 < 1 || sp.dof2 > 6) {
            diag.error(sp.where, fmt::format("*SPRING for SPRING2: DOFs {} and {} must be within 1..6",
                                             sp.dof1, sp.dof2));
            continue;
          }
          // Force k (u_i(node 1) − u_j(node 2)).
          const int i = sp.dof1 - 1, j = 6 + sp.dof2 - 1;
          K12(i, i) = k;
          K12(j, j) = k;
          K12(i, j) = -k;
          K12(j, i) = -k;
        } else {
          const Eigen::Vector3d d = sys.coords.row(c[1]).transpose() - x0;
          if (d.norm() == 0) {
            diag.error(el.where, fmt::format("element {} (SPRINGA) has zero length: its axis is "
                                             "undefined",
                                             el.id));
            continue;
          }
          const Eigen::Vector3d n = d.normalized();
          const Eigen::Matrix3d kn = k * n * n.transpose();
          K12.block<3, 3>(0, 0) = kn;
          K12.block<3, 3>(6, 6) = kn;
          K12.block<3, 3>(0, 6) = -kn;
          K12.block<3, 3>(6, 0) = -kn;
        }
        const int nodes[2] = {c[0], c[1]};
        pattern.add(sys.K_full, nodes, K12);
        break;
      }
    }
  }
  diag.throw_if_errors();
  // Exact zeros of the block pattern (lumped masses, axis-aligned beams) go: every later product
  // and the factorisation see only real entries. Values are exactly symmetric, so is the pattern.
  sys.K_full.prune(0.0);
  sys.M_full.prune(0.0);
  // prune() keeps the pattern's allocation (2 x 36 MB for the 10x deck, the lumped M_full using
  // 2 MB of it); both matrices live as long as the FeSystem, through the whole solve.
  sys.K_full.data().squeeze();
  sys.M_full.data().squeeze();
  sys.timings.elements_s = seconds_since(t0);

  // Rigid-body masses and the mass centre (first moments from RY, RZ about the origin, so that
  // translation–rotation coupling of consistent masses is counted exactly).
  {
    const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::VectorXd r[3], Mr[3];
    for (int d = 0; d < 3; ++d) {
      r[d] = rigid_body_vector(sys, d, origin);
      Mr[d] = sys.M_full * r[d];
      sys.rigid_body_mass(d) = r[d].dot(Mr[d]);
    }
    sys.total_mass = sys.rigid_body_mass(0);
    if (sys.total_mass > 0) {
      sys.mass_centre << Mr[1].dot(rigid_body_vector(sys, 5, origin)) / sys.rigid_body_mass(1),
          Mr[2].dot(rigid_body_vector(sys, 3, origin)) / sys.rigid_body_mass(2),
          Mr[0].dot(rigid_body_vector(sys, 4, origin)) / sys.rigid_body_mass(0);
    }
    for (int d = 3; d < 6; ++d) {
      const Eigen::VectorXd rr = rigid_body_vector(sys, d, sys.mass_centre);
      sys.rigid_body_mass(d) = rr.dot(sys.M_full * rr);
    }
  }

  // Constraints.
  const auto t1 = Clock::now();
  std::vector<char> alive(static_cast<std::size_t>(6 * n_nodes), 0);
  for (int g = 0; g < 6 * n_nodes; ++g)
    alive[static_cast<std::size_t>(g)] = sys.K_full.coeff(g, g) != 0 || sys.M_full.coeff(g, g) != 0;
  ConstraintTransform ct = build_constraint_transform(model, sys.coords, alive);
  sys.T = std::move(ct.T);
  sys.reduced_index = std::move(ct.reduced_index);
  sys.num_fixed_dofs = ct.num_fixed;
  sys.num_dependent_dofs = ct.num_dependent;
  sys.num_unconnected_dofs = ct.num_unconnected;
  sys.timings.constraints_s = seconds_since(t1);

  const auto t2 = Clock::now();
  sys.K = detail::congruence(sys.K_full, sys.T, sys.reduced_index);
  sys.M = detail::congruence(sys.M_full, sys.T, sys.reduced_index);
  sys.timings.reduction_s = seconds_since(t2);
  return sys;
}

}  // namespace wvbi::modal
