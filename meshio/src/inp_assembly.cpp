// .inp reader: *PART (skimmed, then replayed per instance), *ASSEMBLY and *INSTANCE placement.
#include <algorithm>
#include <cmath>
#include <limits>

#include "inp_reader_impl.hpp"

namespace wvbi::meshio::inp {

void Reader::on_part(const KeywordLine& k) {
  check_params(k, {"NAME"});
  if (scope.in_assembly || scope.in_part) {
    diag.error(k.at(), "*PART inside " + std::string(scope.in_part ? "*PART" : "*ASSEMBLY") +
                           " (close it first)");
  }
  const std::string name = required_name(k, "NAME");
  PartInfo part;
  part.body = stream.position();
  part.where = k.at();
  // Skim the body now (it is parsed for real once per *INSTANCE): find *END PART and the largest
  // node/element id, which sets the id stride between instances.
  Line line;
  bool in_ids = false;
  bool closed = false;
  while (stream.next(line)) {
    if (line.is_keyword) {
      const KeywordLine kk = parse_keyword_line(line);
      if (kk.name == "END PART") {
        closed = true;
        break;
      }
      if (kk.name == "PART" || kk.name == "ASSEMBLY" || kk.name == "STEP") {
        stream.unread(line);
        break;
      }
      in_ids = kk.name == "NODE" || kk.name == "ELEMENT";
      continue;
    }
    if (!in_ids) continue;
    const std::size_t comma = line.text.find(',');
    std::size_t lead = 0;
    std::string_view first = line.text.substr(0, comma);
    while (lead < first.size() && (first[lead] == ' ' || first[lead] == '\t')) ++lead;
    first.remove_prefix(lead);
    while (!first.empty() && (first.back() == ' ' || first.back() == '\t')) first.remove_suffix(1);
    std::int64_t id = 0;
    if (parse_int(first, id)) part.max_id = std::max(part.max_id, id);
  }
  if (!closed) diag.error(k.at(), "missing *END PART for this *PART");
  if (name.empty()) return;
  if (parts.count(name)) {
    diag.error(k.at(), "part '" + name + "' is defined twice (first at " +
                           parts[name].where.str() + ")");
    return;
  }
  parts.emplace(name, std::move(part));
}

void Reader::on_assembly(const KeywordLine& k) {
  check_params(k, {"NAME"});
  if (scope.in_assembly || scope.in_part) {
    diag.error(k.at(), "*ASSEMBLY inside another block");
    return skip_data();
  }
  skip_data();
  scope.in_assembly = true;
  run_until("END ASSEMBLY", k.at());
  scope.in_assembly = false;
}

void Reader::on_instance(const KeywordLine& k) {
  check_params(k, {"NAME", "PART"});
  saw_instance = true;
  // After an error, read past this instance's block so its *END INSTANCE is not reported too.
  auto abandon = [&] {
    Line l;
    while (stream.next(l)) {
      if (!l.is_keyword) continue;
      const std::string name = parse_keyword_line(l).name;
      if (name == "END INSTANCE") return;
      if (name == "END ASSEMBLY" || name == "INSTANCE") return stream.unread(l);
    }
  };
  if (!scope.in_assembly || !scope.prefix.empty()) {
    diag.error(k.at(), "*INSTANCE outside *ASSEMBLY (or inside another instance)");
    return abandon();
  }
  const std::string name = required_name(k, "NAME");
  const std::string part_name = required_name(k, "PART");
  if (name.empty() || part_name.empty()) return abandon();
  const auto part = parts.find(part_name);
  if (part == parts.end()) {
    std::vector<std::string> names;
    for (const auto& [n, p] : parts) names.push_back(n);
    std::string msg = "unknown part '" + part_name + "'";
    const std::string close = closest_match(part_name, names);
    if (!close.empty()) msg += " (did you mean '" + close + "'?)";
    diag.error(k.line.at(k.find("PART")->value_column), msg);
    return abandon();
  }
  if (instance_offsets.count(name)) {
    diag.error(k.line.at(k.find("NAME")->value_column), "instance '" + name + "' defined twice");
    return abandon();
  }
  if (instance_stride == 0) {
    std::int64_t max_id = 0;
    for (const auto& [n, p] : parts) max_id = std::max(max_id, p.max_id);
    instance_stride = 10;
    while (instance_stride <= max_id) {
      if (instance_stride > std::numeric_limits<std::int64_t>::max() / 10) {  // x 10 would overflow
        diag.error(k.at(), "part ids up to " + std::to_string(max_id) +
                               " leave no room to number the nodes and elements of instances "
                               "(instance i adds i * 10^k to a part's ids; ids must stay below 9.2e18)");
        return abandon();
      }
      instance_stride *= 10;
    }
  }
  // Instance i's ids reach (i + 1) * stride - 1: that must fit in 64 bits.
  const auto index = static_cast<std::int64_t>(instance_offsets.size() + 1);
  if (index >= std::numeric_limits<std::int64_t>::max() / instance_stride) {
    diag.error(k.at(), "too many instances for the parts' id range (instance " + std::to_string(index) +
                           " would number its ids from " + std::to_string(instance_stride) + " x " +
                           std::to_string(index) + ", beyond 64 bits)");
    return abandon();
  }
  Instance inst;
  inst.name = name;
  inst.part = part_name;
  inst.id_offset = instance_stride * index;
  inst.where = k.at();
  // Data lines: translation; then rotation as axis point a, axis point b, angle in degrees.
  // Abaqus applies the translation first, then the rotation.
  Line line;
  Vec3 t{};
  int data_lines = 0;
  while (next_data(line)) {
    ++data_lines;
    if (data_lines == 1) {
      for (int i = 0; i < 3; ++i) get_double(line, i, "the instance translation (a number)", t[i]);
      no_extra_fields(line, 3, "the *INSTANCE translation line");
    } else if (data_lines == 2) {
      std::array<double, 7> r{};
      bool ok = true;
      for (int i = 0; i < 7; ++i)
        ok = get_double(line, i, "the instance rotation: axis point a, point b, angle in degrees",
                        r[i]) && ok;
      no_extra_fields(line, 7, "the *INSTANCE rotation line");
      if (!ok) continue;
      Vec3 axis{r[3] - r[0], r[4] - r[1], r[5] - r[2]};
      const double len = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
      if (len == 0) {
        if (r[6] != 0) diag.error(line.at(fields[3].column),
                                  "the rotation axis points a and b coincide");
        continue;
      }
      for (auto& c : axis) c /= len;
      // Rodrigues' rotation formula.
      const double th = r[6] * M_PI / 180.0, c = std::cos(th), s = std::sin(th), v = 1 - c;
      const double x = axis[0], y = axis[1], z = axis[2];
      inst.rotation = {c + x * x * v,     x * y * v - z * s, x * z * v + y * s,
                       y * x * v + z * s, c + y * y * v,     y * z * v - x * s,
                       z * x * v - y * s, z * y * v + x * s, c + z * z * v};
      // x' = a + R (x + t - a)  =>  x' = R x + (a + R (t - a))
      const Vec3 a{r[0], r[1], r[2]};
      const Vec3 rt = mat_vec(inst.rotation, {t[0] - a[0], t[1] - a[1], t[2] - a[2]});
      t = {a[0] + rt[0], a[1] + rt[1], a[2] + rt[2]};
    } else {
      diag.error(line.at(1), "*INSTANCE takes at most two data lines (translation, rotation)");
    }
  }
  inst.translation = t;
  instance_offsets.emplace(name, inst.id_offset);
  model.instances.push_back(inst);
  part->second.instanced = true;

  const Scope assembly = scope;
  scope.prefix = name + ".";
  scope.id_offset = inst.id_offset;
  scope.rotation = inst.rotation;
  scope.translation = inst.translation;
  scope.transformed = true;
  scope.in_part = true;
  const LineStream::Position resume = stream.position();
  stream.seek(part->second.body);
  run_until("END PART", part->second.where);
  stream.seek(resume);
  run_until("END INSTANCE", k.at());  // instance-level additions, in the instance's scope
  scope = assembly;
}

}  // namespace wvbi::meshio::inp
