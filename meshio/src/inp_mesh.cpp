// .inp reader: *NODE, *ELEMENT, *NSET, *ELSET.
#include <algorithm>
#include <cstdint>

#include "meshio/huge_pages.hpp"
#include "inp_reader_impl.hpp"

namespace wvbi::meshio::inp {

namespace {

// The most members a *NSET / *ELSET may hold (GENERATE ranges count one per id): ten times the
// largest bridge model of the benchmarks' family, far below what fills the memory.
constexpr std::uint64_t kMaxSetMembers = 10000000;

struct ElementType {
  const char* name;
  ElementKind kind;
  std::size_t nodes;
};

constexpr ElementType element_types[] = {
    {"B31", ElementKind::Beam2Timoshenko, 2}, {"B31H", ElementKind::Beam2Timoshenko, 2},
    {"B33", ElementKind::Beam2Euler, 2},      {"B33H", ElementKind::Beam2Euler, 2},
    {"B32", ElementKind::Beam3Timoshenko, 3}, {"B32H", ElementKind::Beam3Timoshenko, 3},
    // CalculiX's reduced-integration names (ccx allows SECTION=BOX only on B32R): wvbi's B31 is
    // the exact Timoshenko element and its B32 integrates shear at 2 points, neither locks.
    {"B31R", ElementKind::Beam2Timoshenko, 2}, {"B32R", ElementKind::Beam3Timoshenko, 3},
    {"MASS", ElementKind::PointMass, 1},      {"ROTARYI", ElementKind::RotaryInertia, 1},
    {"SPRING1", ElementKind::Spring1, 1},     {"SPRING2", ElementKind::Spring2, 2},
    {"SPRINGA", ElementKind::SpringA, 2},
};

const ElementType* find_type(const std::string& name) {
  for (const auto& t : element_types)
    if (name == t.name) return &t;
  return nullptr;
}

std::string type_list() {
  std::string s;
  for (const auto& t : element_types) s += (s.empty() ? "" : ", ") + std::string(t.name);
  return s;
}

}  // namespace

void Reader::on_node(const KeywordLine& k) {
  check_params(k, {"NSET", "SYSTEM"});
  if (const Param* sys = k.find("SYSTEM"); sys && upper(sys->value) != "R")
    diag.error(k.line.at(sys->value_column),
               "only SYSTEM=R (rectangular global coordinates) is supported, got SYSTEM=" +
                   sys->value);
  std::vector<std::int64_t>* nset = nullptr;
  if (k.find("NSET")) {
    const std::string name = required_name(k, "NSET");
    if (!name.empty()) {
      nset = &model.node_sets[scoped(name)];
      node_set_where.emplace(scoped(name), k.at());
    }
  }
  const std::size_t ahead = stream.data_lines_ahead();
  reserve_huge(model.nodes, model.nodes.size() + ahead);
  reserve_huge(node_lines, node_lines.size() + ahead);
  if (nset) reserve_huge(*nset, nset->size() + ahead);
  Line line;
  while (next_data(line)) {
    std::int64_t id = 0;
    if (!get_int(line, 0, "a node id (an integer)", id)) continue;
    if (id <= 0) {
      diag.error(line.at(fields[0].column), "node ids must be positive, got " + std::to_string(id));
      continue;
    }
    Vec3 x{};
    bool ok = true;
    static const char* const coordinate[] = {"the X coordinate (a number)",
                                             "the Y coordinate (a number)",
                                             "the Z coordinate (a number)"};
    if (fields.size() < 2) {
      ok = get_double(line, 1, coordinate[0], x[0]);
    }
    // Blank or omitted Y, Z are zero (the Abaqus rule for node coordinates).
    for (std::size_t i = 1; i < 4 && i < fields.size(); ++i)
      if (!fields[i].text.empty()) ok = get_double(line, i, coordinate[i - 1], x[i - 1]) && ok;
    const std::int64_t gid = scoped_id(id);
    std::size_t extra = 4;
    while (extra < fields.size() && fields[extra].text.empty()) ++extra;
    if (extra < fields.size()) {
      diag.error(line.at(fields[extra].column),
                 "node normals (fields 5-7 of *NODE) are not supported; give n1 on the beam "
                 "section instead");
      ok = false;
    }
    if (!ok) {
      failed_nodes.push_back(gid);
      continue;
    }
    model.nodes.push_back({gid, scope.place(x)});
    node_lines.emplace_back(line.file, line.number);
    if (nset) nset->push_back(gid);
  }
}

void Reader::on_element(const KeywordLine& k) {
  check_params(k, {"TYPE", "ELSET"});
  const Param* type_param = k.find("TYPE");
  if (!type_param || type_param->value.empty()) {
    diag.error(k.at(), "*ELEMENT needs TYPE=<element type> (one of " + type_list() + ")");
    return skip_data();
  }
  const std::string type_name = upper(type_param->value);
  const ElementType* type = find_type(type_name);
  if (!type) {
    diag.error(k.line.at(type_param->value_column),
               "element type " + type_name + " is not supported (beam models only: " +
                   type_list() + ")");
    return skip_data();
  }
  std::string elset;
  std::vector<std::int64_t>* eset = nullptr;
  if (k.find("ELSET")) {
    elset = required_name(k, "ELSET");
    if (!elset.empty()) {
      elset = scoped(elset);
      eset = &model.element_sets[elset];
      element_set_where.emplace(elset, k.at());
    }
  }
  const std::size_t ahead = stream.data_lines_ahead();
  reserve_huge(model.elements, model.elements.size() + ahead);
  if (eset) reserve_huge(*eset, eset->size() + ahead);
  Line line;
  while (next_data(line)) {
    Element e;
    std::int64_t id = 0;
    if (!get_int(line, 0, "an element id (an integer)", id)) continue;
    if (id <= 0) {
      diag.error(line.at(fields[0].column),
                 "element ids must be positive, got " + std::to_string(id));
      continue;
    }
    e.id = scoped_id(id);
    e.kind = type->kind;
    e.type_name = type_name;
    e.elset = elset;
    e.where = line.at(fields[0].column);
    e.nodes.reserve(type->nodes);
    bool ok = true;
    std::size_t first = 1;
    while (true) {
      for (std::size_t i = first; i < fields.size() && ok; ++i) {
        if (e.nodes.size() == type->nodes) {
          diag.error(line.at(fields[i].column),
                     "too many nodes for element " + std::to_string(id) + ": type " + type_name +
                         " has " + std::to_string(type->nodes));
          ok = false;
          break;
        }
        std::int64_t n = 0;
        if (parse_int(fields[i].text, n)) {
          e.nodes.push_back(scoped_id(n));
          continue;
        }
        NodeRef ref;
        if (!looks_numeric(fields[i].text) && scope.in_assembly && node_ref(line, fields[i], ref) &&
            ref.set.empty()) {
          e.nodes.push_back(ref.id);  // "Instance.id" in an assembly-level element
          continue;
        }
        diag.error(line.at(fields[i].column),
                   "expected a node id (an integer) for element " + std::to_string(id) +
                       ", got '" + std::string(fields[i].text) + "'");
        ok = false;
      }
      // A line ending with a comma continues on the next line (long connectivity lists).
      if (!ok || e.nodes.size() >= type->nodes || !ended_with_comma) break;
      Line more;
      if (!next_data(more)) break;
      line = more;
      first = 0;
    }
    if (!ok) continue;
    if (e.nodes.size() < type->nodes) {
      diag.error(line.at(static_cast<std::uint32_t>(line.text.size() + 1)),
                 "element " + std::to_string(id) + " of type " + type_name + " needs " +
                     std::to_string(type->nodes) + " nodes, found " +
                     std::to_string(e.nodes.size()));
      continue;
    }
    if (eset) eset->push_back(e.id);
    model.elements.push_back(std::move(e));
  }
}

void Reader::on_set(const KeywordLine& k, bool node_set) {
  const char* const kind = node_set ? "NSET" : "ELSET";
  check_params(k, {kind, "GENERATE", "INSTANCE", "INTERNAL", "UNSORTED"});
  const std::string raw = required_name(k, kind);
  if (raw.empty()) return skip_data();
  // INSTANCE= (assembly level): the ids and set names in the data lines are the instance's.
  std::string prefix = scope.prefix;
  std::int64_t offset = scope.id_offset;
  if (const Param* inst = k.find("INSTANCE")) {
    const std::string iname = upper(inst->value);
    const auto it = instance_offsets.find(iname);
    if (!scope.in_assembly || it == instance_offsets.end()) {
      diag.error(k.line.at(inst->value_column),
                 "unknown instance '" + iname + "' (INSTANCE= names an earlier *INSTANCE of "
                 "this assembly)");
      return skip_data();
    }
    prefix = iname + ".";
    offset = it->second;
  }
  const std::string name = scoped(raw);
  auto& sets = node_set ? model.node_sets : model.element_sets;
  auto& where = node_set ? node_set_where : element_set_where;
  std::vector<std::int64_t>& members = sets[name];
  where.emplace(name, k.at());
  const bool generate = k.find("GENERATE") != nullptr;
  Line line;
  while (next_data(line)) {
    if (generate) {
      std::int64_t a = 0, b = 0, step = 1;
      if (!get_int(line, 0, "the first id of the GENERATE range (an integer)", a) ||
          !get_int(line, 1, "the last id of the GENERATE range (an integer)", b))
        continue;
      if (fields.size() > 2 && !get_int(line, 2, "the GENERATE increment (an integer)", step))
        continue;
      no_extra_fields(line, 3, "a GENERATE line (first, last, increment)");
      if (step <= 0 || b < a) {
        diag.error(line.at(fields[step <= 0 ? 2 : 1].column),
                   "GENERATE needs first <= last and a positive increment, got " +
                       std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(step));
        continue;
      }
      // The count in unsigned arithmetic (b − a may not fit an int64, and i += step could wrap
      // past b), and a bound: a 5-line deck asking for ids 1..2e9 took 75 s and 17 GB.
      const std::uint64_t count =
          (static_cast<std::uint64_t>(b) - static_cast<std::uint64_t>(a)) / static_cast<std::uint64_t>(step) + 1;
      if (count > kMaxSetMembers - std::min<std::uint64_t>(members.size(), kMaxSetMembers)) {
        diag.error(line.at(fields[1].column),
                   "GENERATE " + std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(step) +
                       " gives " + std::to_string(count) + " ids: a set holds at most " +
                       std::to_string(kMaxSetMembers) + " members");
        continue;
      }
      members.reserve(members.size() + count);
      for (std::uint64_t j = 0; j < count; ++j)
        members.push_back(a + static_cast<std::int64_t>(j) * step + offset);
      continue;
    }
    for (const Field& f : fields) {
      if (f.text.empty()) continue;
      std::int64_t id = 0;
      if (parse_int(f.text, id)) {
        members.push_back(id + offset);
        continue;
      }
      if (looks_numeric(f.text)) {
        diag.error(line.at(f.column), std::string("expected an ") +
                                          (node_set ? "node" : "element") +
                                          " id (an integer) or a set name, got '" +
                                          std::string(f.text) + "'");
        continue;
      }
      // A set made of sets: the named set's members, as defined so far.
      const std::string sub = prefix + upper(f.text);
      const auto it = sets.find(sub);
      if (it == sets.end() || sub == name) {
        std::vector<std::string> names;
        for (const auto& [n, v] : sets) if (n != name) names.push_back(n);
        std::string msg = std::string("unknown ") + (node_set ? "node" : "element") + " set '" +
                          sub + "'";
        const std::string close = closest_match(sub, names);
        if (!close.empty()) msg += " (did you mean '" + close + "'?)";
        msg += "; a set must be defined before a set that uses it";
        diag.error(line.at(f.column), msg);
        continue;
      }
      members.insert(members.end(), it->second.begin(), it->second.end());
    }
  }
}

}  // namespace wvbi::meshio::inp
