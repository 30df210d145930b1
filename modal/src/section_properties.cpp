#include "modal/section_properties.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wvbi::modal {

namespace {

using meshio::SectionShape;

const char* shape_name(SectionShape s) {
  switch (s) {
    case SectionShape::Rect: return "RECT";
    case SectionShape::Box: return "BOX";
    case SectionShape::Pipe: return "PIPE";
    case SectionShape::Circ: return "CIRC";
    case SectionShape::I: return "I";
    case SectionShape::General: return "GENERAL";
  }
  return "?";
}

// An axis-aligned rectangle of the section, for composing BOX and I sections exactly.
struct Rect {
  double c1, c2;  // centre in section axes
  double w1, w2;  // widths along x1, x2
  double area() const { return w1 * w2; }
};

// Adds (sign = +1) or removes (sign = −1) a rectangle: area, first and second moments about
// the section origin.
struct Moments {
  double A = 0, S1 = 0, S2 = 0, I11o = 0, I22o = 0, I12o = 0;
  void add(const Rect& r, double sign = 1.0) {
    const double a = sign * r.area();
    A += a;
    S1 += a * r.c1;
    S2 += a * r.c2;
    I11o += a * (r.w2 * r.w2 / 12.0 + r.c2 * r.c2);
    I22o += a * (r.w1 * r.w1 / 12.0 + r.c1 * r.c1);
    I12o += a * r.c1 * r.c2;
  }
  // Moves the inertias to the centroid (parallel-axis theorem).
  void to_centroid(SectionProperties& p) const {
    p.A = A;
    p.centroid = {S1 / A, S2 / A};
    p.I11 = I11o - A * p.centroid.y() * p.centroid.y();
    p.I22 = I22o - A * p.centroid.x() * p.centroid.x();
    p.I12 = I12o - A * p.centroid.x() * p.centroid.y();
  }
};

// Cowper (1966) shear coefficients, the ones Abaqus adopts for its library sections.
double cowper_rectangle(double nu) { return 10.0 * (1 + nu) / (12.0 + 11.0 * nu); }
double cowper_hollow_circle(double nu, double m) {  // m = inner / outer radius
  const double m2 = m * m, q = (1 + m2) * (1 + m2);
  return 6.0 * (1 + nu) * q / ((7.0 + 6.0 * nu) * q + (20.0 + 12.0 * nu) * m2);
}

}  // namespace

double rectangle_torsion_constant(double a, double b) {
  // Exact St Venant series (Timoshenko & Goodier, Theory of Elasticity, §109):
  // J = p q³/3 [1 − (192/π⁵)(q/p) Σ_{n odd} tanh(nπp/2q)/n⁵]; 20 terms leave < 1e-9 relative.
  const double p = std::max(a, b), q = std::min(a, b);
  double sum = 0;
  for (int n = 1; n < 40; n += 2) sum += std::tanh(n * std::numbers::pi * p / (2 * q)) / std::pow(n, 5);
  return p * q * q * q / 3 * (1 - 192 / std::pow(std::numbers::pi, 5) * (q / p) * sum);
}

SectionProperties section_properties(const meshio::BeamSection& s, const meshio::Model& model) {
  const auto fail = [&](const std::string& msg) {
    throw SourceError(s.where, fmt::format("{} section for ELSET={}: {}", shape_name(s.shape),
                                           s.elset, msg));
  };
  SectionProperties p;
  if (s.n1) p.n1_approx = {(*s.n1)[0], (*s.n1)[1], (*s.n1)[2]};
  if (s.lumped) {
    p.lumped_given = true;
    p.lumped = *s.lumped;
  }

  // Material: E and G (from ν), density.
  double nu = 0;
  if (s.shape == SectionShape::General && s.material.empty()) {
    if (!s.E || !s.G) fail("a general section without MATERIAL= needs E and G on its third data line");
    p.E = *s.E;
    p.G = *s.G;
    nu = p.E / (2 * p.G) - 1;
    p.density = s.density.value_or(0.0);
  } else {
    if (s.material.empty()) fail("no MATERIAL= given");
    const meshio::Material* m = model.find_material(s.material);
    if (!m) fail(fmt::format("material '{}' is not defined", s.material));
    if (!m->E) fail(fmt::format("material '{}' has no *ELASTIC modulus", s.material));
    if (!m->nu) fail(fmt::format("material '{}' has no Poisson's ratio on *ELASTIC", s.material));
    p.E = *m->E;
    nu = *m->nu;
    p.G = p.E / (2 * (1 + nu));
    // For a general section with MATERIAL=, Abaqus ignores DENSITY= in favour of the material's.
    p.density = m->density.value_or(0.0);
  }
  if (!(p.E > 0) || !(p.G > 0)) fail(fmt::format("non-positive modulus (E = {}, G = {})", p.E, p.G));
  // A modulus far beyond any material (diamond: 1.2e12 Pa) makes EA/L, 12EI/L³ overflow or
  // swamp every other stiffness in double precision (E = 1e308 gave inf in K). Rigid links are
  // *EQUATION / *MPC; a stiff beam of 1e3 x steel (2e14 Pa) is far inside this bound.
  constexpr double kMaxModulus = 1e18;
  if (!(p.E <= kMaxModulus) || !(p.G <= kMaxModulus))
    fail(fmt::format("modulus out of range (E = {:.6g} Pa, G = {:.6g} Pa; at most {:.0e} Pa): the element "
                     "stiffness would overflow or swamp every other term in double precision; model rigid "
                     "connections with *EQUATION or *MPC instead",
                     p.E, p.G, kMaxModulus));
  if (p.density < 0) fail("negative density");

  const auto& d = s.dimensions;
  const auto need = [&](std::size_t n, const char* names) {
    if (d.size() < n) fail(fmt::format("expected {} dimensions ({}), got {}", n, names, d.size()));
    for (std::size_t i = 0; i < n; ++i)
      if (!(d[i] > 0) && !(s.shape == SectionShape::I && i == 0))  // I: l is an offset
        fail(fmt::format("dimension {} ({}) must be positive, got {}", i + 1, names, d[i]));
  };
  double k1 = 0, k2 = 0;  // shear areas along 1 and 2 before *TRANSVERSE SHEAR STIFFNESS
  switch (s.shape) {
    case SectionShape::Rect: {  // a along 1, b along 2, origin at the centre
      need(2, "a b");
      const double a = d[0], b = d[1];
      p.A = a * b;
      p.I11 = a * b * b * b / 12.0;
      p.I22 = b * a * a * a / 12.0;
      p.J = rectangle_torsion_constant(a, b);
      k1 = k2 = cowper_rectangle(nu) * p.A;
      break;
    }
    case SectionShape::Box: {  // outer a x b; t1 wall at +x1, t2 at +x2, t3 at −x1, t4 at −x2
      need(6, "a b t1 t2 t3 t4");
      const double a = d[0], b = d[1], t1 = d[2], t2 = d[3], t3 = d[4], t4 = d[5];
      if (t1 + t3 >= a || t2 + t4 >= b) fail("the walls fill the box (t1 + t3 >= a or t2 + t4 >= b)");
      Moments mo;
      mo.add({0, 0, a, b});
      mo.add({(t3 - t1) / 2, (t4 - t2) / 2, a - t1 - t3, b - t2 - t4}, -1.0);
      mo.to_centroid(p);
      // Bredt–Batho on the wall mid-lines: J = 4 Am² / ∮ ds/t.
      const double am = a - (t1 + t3) / 2, bm = b - (t2 + t4) / 2;
      p.J = 4 * am * am * bm * bm / (bm / t1 + am / t2 + bm / t3 + am / t4);
      k1 = (t2 + t4) * am;  // the flanges carry shear along 1
      k2 = (t1 + t3) * bm;  // the webs carry shear along 2
      break;
    }
    case SectionShape::Pipe: {  // r = outer radius, t = wall thickness
      need(2, "r t");
      const double r = d[0], t = d[1];
      if (t > r) fail("wall thickness t exceeds the outer radius r");
      const double ri = r - t;
      p.A = std::numbers::pi * (r * r - ri * ri);
      p.I11 = p.I22 = std::numbers::pi / 4 * (std::pow(r, 4) - std::pow(ri, 4));
      p.J = 2 * p.I11;
      k1 = k2 = cowper_hollow_circle(nu, ri / r) * p.A;
      break;
    }
    case SectionShape::Circ: {
      need(1, "r");
      const double r = d[0];
      p.A = std::numbers::pi * r * r;
      p.I11 = p.I22 = std::numbers::pi / 4 * std::pow(r, 4);
      p.J = 2 * p.I11;
      k1 = k2 = cowper_hollow_circle(nu, 0.0) * p.A;
      break;
    }
    case SectionShape::I: {  // l = origin above the bottom face; flanges centred on the web
      need(7, "l h b1 b2 t1 t2 t3");
      const double l = d[0], h = d[1], b1 = d[2], b2 = d[3], t1 = d[4], t2 = d[5], t3 = d[6];
      const double hw = h - t1 - t2;  // clear web height
      if (!(hw > 0)) fail("the flanges fill the height (t1 + t2 >= h)");
      if (t3 > b1 || t3 > b2) fail("the web is wider than a flange");
      Moments mo;
      mo.add({0, t1 / 2 - l, b1, t1});
      mo.add({0, h - t2 / 2 - l, b2, t2});
      mo.add({0, t1 + hw / 2 - l, t3, hw});
      mo.to_centroid(p);
      p.J = (b1 * t1 * t1 * t1 + b2 * t2 * t2 * t2 + hw * t3 * t3 * t3) / 3.0;  // open section
      k1 = 5.0 / 6.0 * (b1 * t1 + b2 * t2);                                   // the flanges
      k2 = t3 * (h - (t1 + t2) / 2);                                           // the web
      break;
    }
    case SectionShape::General: {
      if (!s.A || !s.I11 || !s.I22 || !s.J)
        fail("a general section needs A, I11, I12, I22, J on its first data line");
      p.A = *s.A;
      p.I11 = *s.I11;
      p.I12 = s.I12.value_or(0.0);
      p.I22 = *s.I22;
      p.J = *s.J;
      if (!(p.A > 0) || !(p.I11 > 0) || !(p.I22 > 0) || !(p.J > 0))
        fail("A, I11, I22 and J must be positive");
      if (p.I12 * p.I12 >= p.I11 * p.I22) fail("I12² >= I11 I22: the inertia is not positive definite");
      k1 = k2 = p.A;  // shear correction 1 unless *TRANSVERSE SHEAR STIFFNESS says otherwise
      break;
    }
  }
  p.K13 = s.k13 ? *s.k13 : p.G * k1;
  p.K23 = s.k23 ? *s.k23 : p.G * k2;
  if (!(p.K13 > 0) || !(p.K23 > 0)) fail("non-positive transverse shear stiffness");
  return p;
}

}  // namespace wvbi::modal
