// Zero-frequency modes explained (modal/zero_modes.hpp): rigid-body modes of a free model,
// mechanisms (untied bearing torsion) located by DOF and nodes, disconnected parts counted.
#include <boost/test/unit_test.hpp>

#include <string>

#include "meshio/inp_reader.hpp"
#include "modal/eigensolver.hpp"
#include "modal/fe_system.hpp"
#include "modal/zero_modes.hpp"
#include "viaduct_generator.hpp"

using namespace wvbi::modal;

namespace {

struct Solved {
  FeSystem sys;
  EigenResult eig;
  ZeroModeReport report;
};

Solved solve(const wvbi::bench::ViaductSpec& spec, int modes) {
  Solved s;
  s.sys = assemble(wvbi::meshio::parse_inp_string(wvbi::bench::viaduct_inp(spec), "deck.inp"));
  EigenOptions o;
  o.num_modes = modes;
  s.eig = solve_eigenproblem(s.sys.K, s.sys.M, o);
  s.report = diagnose_zero_modes(s.sys, s.eig);
  for (const auto& m : s.report.messages) BOOST_TEST_MESSAGE(m);
  BOOST_TEST_MESSAGE("ω² = " << s.eig.omega2.transpose() << ", zero level " << s.report.zero_level_omega2);
  return s;
}

wvbi::bench::ViaductSpec coarse(int spans) {
  wvbi::bench::ViaductSpec s;
  s.spans = spans;
  s.element_length_m = 6.0;
  s.pier_elements = 4;
  return s;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(zero_modes)

BOOST_AUTO_TEST_CASE(free_free_model_has_six_rigid_body_modes_and_no_mechanism) {
  auto spec = coarse(3);
  spec.free_free = true;
  const Solved s = solve(spec, 8);
  BOOST_TEST(s.report.parts.size() == 1u);
  BOOST_TEST(!s.report.parts[0].grounded);
  BOOST_TEST(s.report.zero_modes == 6);
  BOOST_TEST(s.report.parts[0].rigid_body_modes == 6);
  BOOST_TEST(s.report.parts[0].mechanisms == 0);
}

BOOST_AUTO_TEST_CASE(untied_torsion_is_a_mechanism_located_in_rx) {
  // Three girders whose torsion no bearing restrains: three mechanisms, in RX, at the girder
  // nodes (ids below 5,000,000; the piers are 5,000,000 + …).
  auto spec = coarse(3);
  spec.torsion_mechanism = true;
  const Solved s = solve(spec, 6);
  BOOST_TEST(s.report.parts.size() == 1u);
  BOOST_TEST(s.report.parts[0].grounded);
  BOOST_TEST(s.report.zero_modes == 3);
  BOOST_TEST(s.report.parts[0].mechanisms == 3);
  BOOST_TEST(s.report.parts[0].mechanism_dof == "RX");
  BOOST_TEST(s.report.parts[0].mechanism_last_node < 5000000);
}

BOOST_AUTO_TEST_CASE(twin_uncoupled_bridges_are_two_parts) {
  auto spec = coarse(2);
  spec.copies = 2;
  const Solved s = solve(spec, 4);
  BOOST_TEST(s.report.parts.size() == 2u);
  BOOST_TEST(s.report.parts[0].grounded);
  BOOST_TEST(s.report.parts[1].grounded);
  BOOST_TEST(s.report.zero_modes == 0);
  BOOST_TEST(!s.report.messages.empty());
}

BOOST_AUTO_TEST_SUITE_END()
