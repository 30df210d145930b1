// .inp reader: *MATERIAL (*ELASTIC, *DENSITY), beam sections, *TRANSVERSE SHEAR STIFFNESS,
// and the point properties *MASS, *ROTARY INERTIA, *SPRING.
#include <cmath>

#include "inp_reader_impl.hpp"

namespace wvbi::meshio::inp {

namespace {

struct ShapeInfo {
  const char* name;
  SectionShape shape;
  std::size_t dimensions;
  const char* layout;
};

constexpr ShapeInfo shapes[] = {
    {"RECT", SectionShape::Rect, 2, "a, b"},
    {"BOX", SectionShape::Box, 6, "a, b, t1, t2, t3, t4"},
    {"PIPE", SectionShape::Pipe, 2, "r, t"},
    {"CIRC", SectionShape::Circ, 1, "r"},
    {"I", SectionShape::I, 7, "l, h, b1, b2, t1, t2, t3"},
};

const ShapeInfo* find_shape(const std::string& name) {
  for (const auto& s : shapes)
    if (name == s.name) return &s;
  return nullptr;
}

}  // namespace

void Reader::on_material(const KeywordLine& k) {
  check_params(k, {"NAME"});
  const std::string name = required_name(k, "NAME");
  skip_data();
  if (name.empty()) return;
  if (const Material* m = model.find_material(name)) {
    diag.error(k.at(), "material '" + name + "' is defined twice (first at " + m->where.str() +
                           ")");
    return;
  }
  Material m;
  m.name = name;
  m.where = k.at();
  model.materials.push_back(m);
  current_material = static_cast<int>(model.materials.size()) - 1;
}

void Reader::on_elastic(const KeywordLine& k) {
  check_params(k, {"TYPE"});
  if (const Param* t = k.find("TYPE"); t && upper(t->value) != "ISOTROPIC") {
    diag.error(k.line.at(t->value_column),
               "only isotropic elasticity is supported, got TYPE=" + t->value);
    return skip_data();
  }
  if (current_material < 0) {
    diag.error(k.at(), "*ELASTIC outside a *MATERIAL block");
    return skip_data();
  }
  Material& m = model.materials[static_cast<std::size_t>(current_material)];
  Line line;
  int lines = 0;
  while (next_data(line)) {
    if (++lines > 1) {
      diag.error(line.at(1), "temperature-dependent *ELASTIC is not supported (one data line: "
                             "E, nu)");
      continue;
    }
    double E = 0, nu = 0;
    if (!get_double(line, 0, "Young's modulus E in Pa (a number)", E)) continue;
    if (!get_double(line, 1, "Poisson's ratio nu (a number)", nu)) continue;
    no_extra_fields(line, 3, "*ELASTIC (E, nu, temperature)");
    if (E <= 0) diag.error(line.at(fields[0].column), "Young's modulus must be positive");
    else if (nu <= -1 || nu >= 0.5)
      diag.error(line.at(fields[1].column), "Poisson's ratio must lie in (-1, 0.5)");
    else {
      m.E = E;
      m.nu = nu;
    }
  }
  if (lines == 0) diag.error(k.at(), "*ELASTIC needs a data line: E, nu");
}

void Reader::on_density(const KeywordLine& k) {
  check_params(k, {});
  if (current_material < 0) {
    diag.error(k.at(), "*DENSITY outside a *MATERIAL block");
    return skip_data();
  }
  Material& m = model.materials[static_cast<std::size_t>(current_material)];
  Line line;
  int lines = 0;
  while (next_data(line)) {
    if (++lines > 1) {
      diag.error(line.at(1), "temperature-dependent *DENSITY is not supported (one data line)");
      continue;
    }
    double rho = 0;
    if (!get_double(line, 0, "the density in kg/m^3 (a number)", rho)) continue;
    no_extra_fields(line, 2, "*DENSITY (density, temperature)");
    if (rho <= 0) diag.error(line.at(fields[0].column), "the density must be positive");
    else m.density = rho;
  }
  if (lines == 0) diag.error(k.at(), "*DENSITY needs a data line: the density");
}

void Reader::on_beam_section(const KeywordLine& k, bool general) {
  if (general) check_params(k, {"ELSET", "SECTION", "DENSITY", "POISSON", "LUMPED"});
  else check_params(k, {"ELSET", "SECTION", "MATERIAL", "POISSON", "LUMPED", "TEMPERATURE"});
  BeamSection s;
  s.where = k.at();
  const std::string elset = required_name(k, "ELSET");
  if (!elset.empty()) s.elset = scoped(elset);
  const Param* sec = k.find("SECTION");
  std::string shape_name = sec ? upper(sec->value) : std::string(general ? "GENERAL" : "");
  const ShapeInfo* shape = nullptr;
  if (shape_name != "GENERAL" || !general) {
    shape = find_shape(shape_name);
    if (!shape) {
      if (shape_name.empty())
        diag.error(k.at(), "*BEAM SECTION needs SECTION=<shape> (RECT, BOX, PIPE, CIRC or I)");
      else
        diag.error(k.line.at(sec->value_column),
                   "section shape " + shape_name + " is not supported (RECT, BOX, PIPE, CIRC, I" +
                       std::string(general ? ", GENERAL" : "") + ")");
      failed_section_elsets.push_back(s.elset);
      return skip_data();
    }
    s.shape = shape->shape;
  } else {
    s.shape = SectionShape::General;
  }
  if (!general) {
    const std::string mat = required_name(k, "MATERIAL");
    s.material = mat;
  }
  if (const Param* p = k.find("POISSON")) {
    double nu = 0;
    if (!parse_double(p->value, nu) || nu < -1 || nu > 0.5)
      diag.error(k.line.at(p->value_column),
                 "expected POISSON=<effective Poisson's ratio in [-1, 0.5]>, got '" + p->value + "'");
    else s.poisson = nu;
  }
  if (const Param* p = k.find("LUMPED")) {
    const std::string v = upper(p->value);
    if (v == "YES") s.lumped = true;
    else if (v == "NO") s.lumped = false;
    else diag.error(k.line.at(p->value_column), "expected LUMPED=YES or LUMPED=NO, got '" +
                                                    p->value + "'");
  }
  if (const Param* p = k.find("DENSITY")) {
    double rho = 0;
    // DENSITY=0.0 is an explicit massless section (lumped-mass verification decks put all the
    // mass on MASS elements): accepted, unlike a negative or non-finite value.
    if (!parse_double(p->value, rho) || !(rho >= 0) || !std::isfinite(rho))
      diag.error(k.line.at(p->value_column),
                 "expected DENSITY=<mass density in kg/m^3, zero (massless) or positive>, got '" + p->value + "'");
    else s.density = rho;
  }

  Line line;
  int lines = 0;
  bool ok = true;
  while (next_data(line)) {
    ++lines;
    if (lines == 1 && shape) {
      const std::string layout = std::string(shape->name) + " dimensions: " + shape->layout;
      if (!want_fields(line, shape->dimensions, layout.c_str())) {
        ok = false;
        continue;
      }
      no_extra_fields(line, shape->dimensions, layout.c_str());
      for (std::size_t i = 0; i < shape->dimensions; ++i) {
        double d = 0;
        if (!get_double(line, i, "a section dimension in m (a number)", d)) {
          ok = false;
          continue;
        }
        // The I section's first value is the offset of the reference point: any sign.
        if (d <= 0 && !(s.shape == SectionShape::I && i == 0)) {
          diag.error(line.at(fields[i].column), "section dimensions must be positive, got '" +
                                                    std::string(fields[i].text) + "'");
          ok = false;
        }
        s.dimensions.push_back(d);
      }
    } else if (lines == 1) {  // GENERAL: A, I11, I12, I22, J
      static const char* const what[] = {"the area A in m^2 (a number)",
                                         "I11 in m^4 (a number)", "I12 in m^4 (a number)",
                                         "I22 in m^4 (a number)", "the torsion constant J in m^4 (a number)"};
      double v[5] = {};
      for (std::size_t i = 0; i < 5; ++i) ok = get_double(line, i, what[i], v[i]) && ok;
      if (!ok) continue;
      for (std::size_t i = 5; i < fields.size(); ++i) {
        double w = 0;
        if (!parse_double(fields[i].text, w) || w != 0) {
          diag.error(line.at(fields[i].column),
                     "warping constants (fields 6-7) are not supported: open-section beams are "
                     "not modelled");
          ok = false;
        }
      }
      for (std::size_t i : {0u, 1u, 3u, 4u})
        if (v[i] <= 0) {
          diag.error(line.at(fields[i].column),
                     std::string("expected ") + what[i] + " to be positive");
          ok = false;
        }
      s.A = v[0];
      s.I11 = v[1];
      s.I12 = v[2];
      s.I22 = v[3];
      s.J = v[4];
    } else if (lines == 2) {  // approximate n1 direction
      Vec3 n{};
      bool good = true;
      for (std::size_t i = 0; i < 3; ++i)
        good = get_double(line, i, "a component of the n1 direction (a number)", n[i]) && good;
      no_extra_fields(line, 3, "the n1 direction line");
      if (!good) {
        ok = false;
        continue;
      }
      if (n[0] == 0 && n[1] == 0 && n[2] == 0) {
        diag.error(line.at(fields[0].column), "the n1 direction must not be zero");
        ok = false;
        continue;
      }
      s.n1 = scope.rotate(n);
    } else if (lines == 3 && general) {  // E, G (and thermal expansion, not needed)
      double E = 0, G = 0;
      bool good = get_double(line, 0, "Young's modulus E in Pa (a number)", E);
      good = get_double(line, 1, "the shear modulus G in Pa (a number)", G) && good;
      no_extra_fields(line, 3, "the E, G line");
      if (good && (E <= 0 || G <= 0)) {
        diag.error(line.at(fields[E <= 0 ? 0 : 1].column), "E and G must be positive");
        good = false;
      }
      ok = ok && good;
      s.E = E;
      s.G = G;
    } else if (lines == 3) {
      // *BEAM SECTION line 3: section integration points; no effect on a linear modal model.
    } else {
      diag.error(line.at(1), "unexpected data line: *" + k.name + " takes at most 3");
      ok = false;
    }
  }
  if (lines == 0) {
    diag.error(k.at(), "*" + k.name + " needs a data line: " +
                           std::string(shape ? shape->layout : "A, I11, I12, I22, J"));
    ok = false;
  } else if (general && lines < 3) {
    diag.error(k.at(), "*BEAM GENERAL SECTION needs three data lines: " +
                           std::string(shape ? shape->layout : "A, I11, I12, I22, J") +
                           " / n1 direction / E, G");
    ok = false;
  }
  if (!ok || s.elset.empty()) {
    failed_section_elsets.push_back(s.elset);
    return;
  }
  model.beam_sections.push_back(std::move(s));
  last_section = static_cast<int>(model.beam_sections.size()) - 1;
}

void Reader::on_transverse_shear(const KeywordLine& k) {
  check_params(k, {});
  if (last_section < 0) {
    diag.error(k.at(), "*" + k.name + " must follow a *BEAM SECTION or *BEAM GENERAL SECTION");
    return skip_data();
  }
  BeamSection& s = model.beam_sections[static_cast<std::size_t>(last_section)];
  Line line;
  int lines = 0;
  while (next_data(line)) {
    if (++lines > 1) {
      diag.error(line.at(1), "*TRANSVERSE SHEAR STIFFNESS takes one data line: K23, K13");
      continue;
    }
    double k23 = 0, k13 = 0;
    if (!get_double(line, 0, "K23 in N (a number)", k23) ||
        !get_double(line, 1, "K13 in N (a number)", k13))
      continue;
    no_extra_fields(line, 3, "*TRANSVERSE SHEAR STIFFNESS (K23, K13, slenderness factor)");
    if (k23 <= 0 || k13 <= 0) {
      diag.error(line.at(fields[k23 <= 0 ? 0 : 1].column), "shear stiffnesses must be positive");
      continue;
    }
    s.k23 = k23;
    s.k13 = k13;
  }
  if (lines == 0) diag.error(k.at(), "*TRANSVERSE SHEAR STIFFNESS needs a data line: K23, K13");
}

namespace {

// *MASS and *ROTARY INERTIA have one layout: ELSET= and exactly one data line, whose values
// `read_line(line, ok)` takes (clearing `ok` on an error; it sees `ok` so far, e.g. a missing
// ELSET). `data` describes that line in messages. Returns the scoped ELSET if the property is
// valid, nothing if it must be dropped (everything wrong already reported).
template <class ReadLine>
std::optional<std::string> one_line_elset_property(Reader& r, const KeywordLine& k,
                                                   const std::string& keyword,
                                                   const std::string& data, ReadLine read_line) {
  r.check_params(k, {"ELSET"});
  const std::string elset = r.required_name(k, "ELSET");
  Line line;
  int lines = 0;
  bool ok = !elset.empty();
  while (r.next_data(line)) {
    if (++lines > 1) {
      r.diag.error(line.at(1), keyword + " takes one data line: " + data);
      ok = false;
      continue;
    }
    read_line(line, ok);
  }
  if (lines == 0) {
    r.diag.error(k.at(), keyword + " needs a data line: " + data);
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  return r.scoped(elset);
}

}  // namespace

void Reader::on_mass(const KeywordLine& k) {
  PointMassProperty p;
  p.where = k.at();
  const auto elset = one_line_elset_property(*this, k, "*MASS", "the mass in kg",
                                             [&](const Line& line, bool& ok) {
    if (!get_double(line, 0, "the mass in kg (a number)", p.mass)) {
      ok = false;
      return;
    }
    no_extra_fields(line, 1, "*MASS (isotropic mass)");
    if (p.mass <= 0) {
      diag.error(line.at(fields[0].column), "the mass must be positive");
      ok = false;
    }
  });
  if (!elset) return;
  p.elset = *elset;
  model.point_masses.push_back(p);
}

void Reader::on_rotary_inertia(const KeywordLine& k) {
  RotaryInertiaProperty p;
  p.where = k.at();
  const auto elset = one_line_elset_property(*this, k, "*ROTARY INERTIA",
                                             "I11, I22, I33, I12, I13, I23",
                                             [&](const Line& line, bool& ok) {
    double* v[6] = {&p.I11, &p.I22, &p.I33, &p.I12, &p.I13, &p.I23};
    for (std::size_t i = 0; i < 3; ++i)
      ok = get_double(line, i, "a rotary inertia in kg m^2 (I11, I22, I33)", *v[i]) && ok;
    // Products of inertia may be left out: they are zero (the Abaqus rule).
    for (std::size_t i = 3; i < 6 && i < fields.size(); ++i)
      if (!fields[i].text.empty())
        ok = get_double(line, i, "a product of inertia in kg m^2 (a number)", *v[i]) && ok;
    no_extra_fields(line, 6, "*ROTARY INERTIA");
    // Checked only when everything read (and ELSET given), so one mistake is reported once.
    if (ok && (p.I11 < 0 || p.I22 < 0 || p.I33 < 0)) {
      diag.error(line.at(fields[0].column), "rotary inertias must not be negative");
      ok = false;
    }
  });
  if (!elset) return;
  p.elset = *elset;
  model.rotary_inertias.push_back(p);
}

void Reader::on_spring(const KeywordLine& k) {
  check_params(k, {"ELSET"});
  SpringProperty p;
  p.where = k.at();
  const std::string elset = required_name(k, "ELSET");
  // Two data lines (DOFs; stiffness) for SPRING1/SPRING2; SPRINGA's first line is blank, so it
  // arrives here as the stiffness line alone.
  Line line;
  int lines = 0;
  bool ok = !elset.empty();
  std::vector<std::pair<Line, std::vector<Field>>> rows;
  while (next_data(line)) {
    if (++lines > 2) {
      diag.error(line.at(1), "*SPRING takes at most two data lines: DOFs, then the stiffness");
      ok = false;
      continue;
    }
    rows.emplace_back(line, fields);
  }
  if (rows.empty()) {
    diag.error(k.at(), "*SPRING needs data lines: the DOFs (SPRING1/SPRING2), then the stiffness");
    return;
  }
  if (rows.size() == 2) {
    fields = rows[0].second;
    ok = get_dof(rows[0].first, 0, p.dof1) && ok;
    if (fields.size() > 1 && !fields[1].text.empty()) ok = get_dof(rows[0].first, 1, p.dof2) && ok;
    no_extra_fields(rows[0].first, 2, "the *SPRING DOF line");
  }
  fields = rows.back().second;
  if (!get_double(rows.back().first, 0, "the spring stiffness in N/m or N m/rad (a number)",
                  p.stiffness))
    return;
  no_extra_fields(rows.back().first, 1, "the *SPRING stiffness line (linear springs only)");
  if (p.stiffness <= 0) {
    diag.error(rows.back().first.at(fields[0].column), "the spring stiffness must be positive");
    return;
  }
  if (!ok) return;
  p.elset = scoped(elset);
  model.springs.push_back(p);
}

}  // namespace wvbi::meshio::inp
