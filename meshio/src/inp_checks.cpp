// .inp reader, end of input: expands set references in constraints and checks that everything
// referenced exists (nodes, sets, materials, sections), reporting the card that refers to it.
#include <algorithm>

#include "meshio/huge_pages.hpp"
#include "inp_reader_impl.hpp"

namespace wvbi::meshio::inp {

namespace {

// id -> position of its first definition. Deck ids are usually dense (1..n), so a direct table
// is used when max id <= 4 n (O(1) look-ups, one pass); otherwise sorted (id, position) pairs.
// Duplicates are collected while building, as (position of the repeat, position of the first).
class IdIndex {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  template <class Items>
  explicit IdIndex(const Items& items) {
    std::int64_t max_id = 0;
    for (const auto& it : items) max_id = std::max(max_id, it.id);
    const std::size_t n = items.size();
    dense_ = max_id >= 0 && static_cast<std::uint64_t>(max_id) <= 4 * static_cast<std::uint64_t>(n) + 1024;
    if (dense_) {
      reserve_huge(table_, static_cast<std::size_t>(max_id) + 1);
      table_.assign(static_cast<std::size_t>(max_id) + 1, npos);
      for (std::size_t i = 0; i < n; ++i) {
        std::size_t& slot = table_[static_cast<std::size_t>(items[i].id)];
        if (slot == npos) slot = i;
        else duplicates_.emplace_back(i, slot);
      }
      return;
    }
    reserve_huge(pairs_, n);
    for (std::size_t i = 0; i < n; ++i) pairs_.emplace_back(items[i].id, i);
    std::sort(pairs_.begin(), pairs_.end());
    for (std::size_t i = 1, first = 0; i < pairs_.size(); ++i) {
      if (pairs_[i].first != pairs_[first].first) first = i;
      else duplicates_.emplace_back(pairs_[i].second, pairs_[first].second);
    }
    std::sort(duplicates_.begin(), duplicates_.end());
  }

  std::size_t find(std::int64_t id) const {
    if (dense_) {
      return id >= 0 && static_cast<std::size_t>(id) < table_.size()
                 ? table_[static_cast<std::size_t>(id)]
                 : npos;
    }
    const auto it = std::lower_bound(pairs_.begin(), pairs_.end(),
                                     std::pair<std::int64_t, std::size_t>{id, 0});
    return it != pairs_.end() && it->first == id ? it->second : npos;
  }
  const std::vector<std::pair<std::size_t, std::size_t>>& duplicates() const { return duplicates_; }

 private:
  bool dense_ = false;
  std::vector<std::size_t> table_;
  std::vector<std::pair<std::int64_t, std::size_t>> pairs_;
  std::vector<std::pair<std::size_t, std::size_t>> duplicates_;
};

bool is_beam(ElementKind k) {
  return k == ElementKind::Beam2Timoshenko || k == ElementKind::Beam2Euler ||
         k == ElementKind::Beam3Timoshenko;
}

}  // namespace

bool Reader::node_failed(std::int64_t id) const {
  return std::binary_search(failed_nodes.begin(), failed_nodes.end(), id);
}

void Reader::finish() {
  std::sort(failed_nodes.begin(), failed_nodes.end());
  for (auto& [name, ids] : model.node_sets) {
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  }
  for (auto& [name, ids] : model.element_sets) {
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  }
  for (const auto& [name, part] : parts)
    if (!part.instanced && !model.instances.empty())
      diag.warning(part.where, "part '" + name + "' is never instanced: it is not in the model");
  if (!parts.empty() && !saw_instance && !diag.has_errors())
    diag.error(parts.begin()->second.where,
               "the deck defines *PART but no *ASSEMBLY/*INSTANCE: nothing would be analysed");

  model.index();
  auto node_exists = [&](std::int64_t id, const SourceLocation& where) {
    if (model.find_node(id)) return true;
    if (!node_failed(id)) diag.error(where, "node " + std::to_string(id) + " is not defined");
    return false;
  };

  std::vector<std::int64_t> ids;
  for (const auto& b : boundaries) {
    if (!expand_node_ref(b.ref, ids)) continue;
    for (const std::int64_t id : ids)
      if (node_exists(id, b.ref.where))
        model.boundaries.push_back({id, b.first_dof, b.last_dof, b.value, b.ref.where});
  }

  // Terms given as node sets apply member by member (sets of equal size, sorted by id);
  // a single node in a term applies to every member equation.
  for (const auto& eq : equations) {
    std::vector<std::vector<std::int64_t>> members(eq.terms.size());
    std::size_t count = 1;
    bool ok = true;
    for (std::size_t t = 0; t < eq.terms.size(); ++t) {
      ok = expand_node_ref(eq.terms[t].first, members[t]) && ok;
      if (!ok) continue;
      const std::size_t m = members[t].size();
      if (m == 0) {
        diag.error(eq.terms[t].first.where, "node set '" + eq.terms[t].first.set + "' is empty");
        ok = false;
      } else if (m != 1 && count != 1 && m != count) {
        diag.error(eq.terms[t].first.where, "node sets in one *EQUATION must have the same size (" +
                                                std::to_string(count) + " and " +
                                                std::to_string(m) + ")");
        ok = false;
      } else if (m != 1) {
        count = m;
      }
    }
    if (!ok) continue;
    for (std::size_t j = 0; j < count; ++j) {
      Equation e;
      e.where = eq.where;
      for (std::size_t t = 0; t < eq.terms.size(); ++t) {
        const std::int64_t id = members[t].size() == 1 ? members[t][0] : members[t][j];
        ok = node_exists(id, eq.terms[t].first.where) && ok;
        e.terms.push_back({id, eq.terms[t].second.first, eq.terms[t].second.second});
      }
      if (ok) model.equations.push_back(std::move(e));
    }
  }

  for (const auto& m : mpcs) {
    std::vector<std::int64_t> dep, ind;
    if (!expand_node_ref(m.dependent, dep) || !expand_node_ref(m.independent, ind)) continue;
    if (ind.size() != 1 && ind.size() != dep.size()) {
      diag.error(m.independent.where, "the MPC node sets differ in size (" +
                                          std::to_string(dep.size()) + " and " +
                                          std::to_string(ind.size()) + ")");
      continue;
    }
    for (std::size_t j = 0; j < dep.size(); ++j) {
      const std::int64_t a = dep[j], b = ind.size() == 1 ? ind[0] : ind[j];
      // Both checked (not &&): each missing node gets its own error.
      const bool a_ok = node_exists(a, m.dependent.where);
      const bool b_ok = node_exists(b, m.independent.where);
      const bool ok = a_ok && b_ok;
      if (ok && a == b) {
        diag.error(m.dependent.where, "an MPC ties node " + std::to_string(a) + " to itself");
        continue;
      }
      if (ok) model.mpcs.push_back({m.kind, a, b, m.where});
    }
  }
  check_model();
}

void Reader::check_model() {
  // Duplicate ids: the second definition is the error, pointing at the first.
  const IdIndex node_index(model.nodes);
  auto node_where = [&](std::size_t i) {
    return SourceLocation{node_lines[i].first->path, node_lines[i].second, 1};
  };
  for (std::size_t d = 0; d < node_index.duplicates().size() && d < 10; ++d) {
    const auto [again, first] = node_index.duplicates()[d];
    diag.error(node_where(again), "node " + std::to_string(model.nodes[again].id) +
                                      " is defined twice (first at " + node_where(first).str() +
                                      ")");
  }
  const IdIndex element_index(model.elements);
  // Elements not to report again: second definitions, and those of sections with errors.
  std::vector<bool> excused(model.elements.size(), false);
  for (const auto& [again, first] : element_index.duplicates()) {
    const Element& e = model.elements[again];
    diag.error(e.where, "element " + std::to_string(e.id) + " is defined twice (first at " +
                            model.elements[first].where.str() + ")");
    excused[again] = true;
  }
  for (const Element& e : model.elements) {
    for (const std::int64_t n : e.nodes)
      if (node_index.find(n) == IdIndex::npos && !node_failed(n))
        diag.error(e.where, "element " + std::to_string(e.id) + " uses node " +
                                std::to_string(n) + ", which is not defined");
    if (e.nodes.size() >= 2 && e.nodes[0] == e.nodes[1] && e.kind != ElementKind::Spring2)
      diag.error(e.where, "element " + std::to_string(e.id) + " connects node " +
                              std::to_string(e.nodes[0]) + " to itself");
  }

  auto elset_members = [&](const std::string& name,
                           const SourceLocation& where) -> const std::vector<std::int64_t>* {
    const auto it = model.element_sets.find(name);
    if (it != model.element_sets.end()) return &it->second;
    std::vector<std::string> names;
    for (const auto& [n, v] : model.element_sets) names.push_back(n);
    std::string msg = "unknown element set '" + name + "'";
    const std::string close = closest_match(name, names);
    if (!close.empty()) msg += " (did you mean '" + close + "'?)";
    diag.error(where, msg);
    return nullptr;
  };
  auto element_at = [&](std::int64_t id, const SourceLocation& where) -> Element* {
    const std::size_t pos = element_index.find(id);
    if (pos != IdIndex::npos) return &model.elements[pos];
    diag.error(where, "element set member " + std::to_string(id) + " is not a defined element");
    return nullptr;
  };

  for (const std::string& name : failed_section_elsets)
    if (const auto it = model.element_sets.find(name); it != model.element_sets.end())
      for (const std::int64_t id : it->second)
        if (const std::size_t pos = element_index.find(id); pos != IdIndex::npos)
          excused[pos] = true;

  for (std::size_t s = 0; s < model.beam_sections.size(); ++s) {
    const BeamSection& sec = model.beam_sections[s];
    if (!sec.material.empty()) {
      const Material* m = model.find_material(sec.material);
      if (!m) {
        std::vector<std::string> names;
        for (const auto& mm : model.materials) names.push_back(mm.name);
        std::string msg = "unknown material '" + sec.material + "'";
        const std::string close = closest_match(sec.material, names);
        if (!close.empty()) msg += " (did you mean '" + close + "'?)";
        diag.error(sec.where, msg);
      } else if (!m->E) {
        diag.error(sec.where, "material '" + m->name + "' (" + m->where.str() +
                                  ") has no *ELASTIC, needed by this section");
      } else if (!m->density) {
        diag.warning(sec.where, "material '" + m->name + "' has no *DENSITY: the elements of "
                                "this section are massless");
      }
    } else if (sec.shape == SectionShape::General && !sec.density) {
      diag.warning(sec.where, "no DENSITY= on this *BEAM GENERAL SECTION: its elements are "
                              "massless");
    }
    const auto* members = elset_members(sec.elset, sec.where);
    if (!members) continue;
    for (const std::int64_t id : *members) {
      Element* e = element_at(id, sec.where);
      if (!e) continue;
      if (!is_beam(e->kind)) {
        diag.error(sec.where, "this beam section covers element " + std::to_string(id) +
                                  " of type " + e->type_name + ", which is not a beam");
      } else if (e->section >= 0) {
        diag.error(sec.where, "element " + std::to_string(id) + " already has a section (" +
                                  model.beam_sections[static_cast<std::size_t>(e->section)]
                                      .where.str() + ")");
      } else {
        e->section = static_cast<int>(s);
      }
    }
  }

  // Point properties: each element of the kind has exactly one, of the right kind. `mismatch`
  // returns why the property cannot apply to an element ("" if it can).
  std::vector<int> property_count(model.elements.size(), 0);
  auto cover = [&](const std::string& elset, const SourceLocation& where, const char* keyword,
                   auto mismatch) {
    const auto* members = elset_members(elset, where);
    if (!members) return;
    for (const std::int64_t id : *members) {
      Element* e = element_at(id, where);
      if (!e) continue;
      const std::size_t i = element_index.find(id);
      if (++property_count[i] > 1) {
        diag.error(where, "element " + std::to_string(id) + " already has a " + keyword);
        continue;
      }
      const std::string why = mismatch(*e);
      if (!why.empty()) diag.error(where, why);
    }
  };
  auto element_name = [](const Element& e) {
    return "element " + std::to_string(e.id) + " of type " + e.type_name;
  };
  for (const auto& p : model.point_masses)
    cover(p.elset, p.where, "*MASS", [&](const Element& e) {
      return e.kind == ElementKind::PointMass
                 ? std::string()
                 : "*MASS applies to MASS elements, but set '" + p.elset + "' holds " +
                       element_name(e);
    });
  for (const auto& p : model.rotary_inertias)
    cover(p.elset, p.where, "*ROTARY INERTIA", [&](const Element& e) {
      return e.kind == ElementKind::RotaryInertia
                 ? std::string()
                 : "*ROTARY INERTIA applies to ROTARYI elements, but set '" + p.elset +
                       "' holds " + element_name(e);
    });
  for (const auto& p : model.springs)
    cover(p.elset, p.where, "*SPRING", [&](const Element& e) -> std::string {
      switch (e.kind) {
        case ElementKind::Spring1:
          if (p.dof1 > 0 && p.dof2 == 0) return {};
          return "*SPRING for " + element_name(e) + " needs two data lines: the DOF, then the "
                 "stiffness";
        case ElementKind::Spring2:
          if (p.dof1 > 0 && p.dof2 > 0) return {};
          return "*SPRING for " + element_name(e) + " needs two data lines: the DOF at each "
                 "node, then the stiffness";
        case ElementKind::SpringA:
          if (p.dof1 == 0) return {};
          return "*SPRING for " + element_name(e) + " takes the stiffness only (SPRINGA acts "
                 "along the line between its nodes)";
        default:
          return "*SPRING applies to SPRING1, SPRING2 and SPRINGA elements, but set '" +
                 p.elset + "' holds " + element_name(e);
      }
    });

  for (std::size_t i = 0; i < model.elements.size(); ++i) {
    const Element& e = model.elements[i];
    if (excused[i]) continue;
    if (is_beam(e.kind) && e.section < 0)
      diag.error(e.where, "beam element " + std::to_string(e.id) + " has no section (no *BEAM "
                          "SECTION or *BEAM GENERAL SECTION covers " +
                          (e.elset.empty() ? std::string("it") : "its set '" + e.elset + "'") +
                          ")");
    else if (!is_beam(e.kind) && property_count[i] == 0)
      diag.error(e.where, "element " + std::to_string(e.id) + " of type " + e.type_name +
                              " has no " +
                              (e.kind == ElementKind::PointMass       ? "*MASS"
                               : e.kind == ElementKind::RotaryInertia ? "*ROTARY INERTIA"
                                                                      : "*SPRING") +
                              " property");
  }
}

}  // namespace wvbi::meshio::inp
