// The .inp reader on well-formed decks: every supported keyword, the lexical rules (case, CRLF,
// comments, continuation), includes, parts/instances, warnings, and the two example models.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "inp_test_decks.hpp"

using namespace wvbi;
using namespace wvbi::meshio;
using wvbi::test::error_of;
using wvbi::test::near;
using wvbi::test::steel_beam;

BOOST_AUTO_TEST_SUITE(inp_reader)

BOOST_AUTO_TEST_CASE(reads_nodes_elements_material_section) {
  const Model m = parse_inp_string(steel_beam);
  BOOST_TEST(m.nodes.size() == 3u);
  BOOST_TEST(m.elements.size() == 2u);
  BOOST_TEST(m.find_node(3)->x[0] == 2.0);
  BOOST_TEST(m.find_node(4) == nullptr);
  BOOST_TEST(m.elements[1].nodes == (std::vector<std::int64_t>{2, 3}));
  BOOST_TEST(m.elements[0].type_name == "B31");
  BOOST_TEST((m.elements[0].kind == ElementKind::Beam2Timoshenko));
  BOOST_TEST(m.elements[0].elset == "BEAM");
  BOOST_TEST(m.elements[0].section == 0);
  BOOST_TEST(m.elements[0].where.line == 6u);
  BOOST_TEST(m.node_sets.at("ALL").size() == 3u);
  BOOST_TEST(m.element_sets.at("BEAM") == (std::vector<std::int64_t>{1, 2}));
  const Material* steel = m.find_material("STEEL");
  BOOST_REQUIRE(steel);
  BOOST_TEST(*steel->E == 210e9);
  BOOST_TEST(*steel->nu == 0.3);
  BOOST_TEST(*steel->density == 7850.0);
  BOOST_REQUIRE(m.beam_sections.size() == 1u);
  const BeamSection& s = m.beam_sections[0];
  BOOST_TEST((s.shape == SectionShape::Rect));
  BOOST_TEST(s.dimensions == (std::vector<double>{0.1, 0.2}), boost::test_tools::per_element());
  BOOST_TEST(s.material == "STEEL");
  BOOST_TEST((*s.n1 == Vec3{0, 0, -1}));
  BOOST_TEST(!s.lumped.has_value());
  BOOST_TEST(m.warnings.empty());
}

BOOST_AUTO_TEST_CASE(lexical_rules_case_crlf_comments_continuation) {
  const std::string deck =
      "** a comment\r\n"
      "*node, nset=Chain\r\n"
      "   \r\n"
      "1, 0., 0., 0.\r\n"
      "2,0.5,,\r\n"        // blank Y, Z are zero
      "** comment between data lines\r\n"
      "3, 1.0D0, 0, 0\r\n"  // Fortran exponent
      "*Element, Type=b32, ElSet=Quad\r\n"
      "7, 1, 2,\r\n"        // trailing comma: the connectivity continues
      "   3\r\n"
      "*material, name=Steel\r\n*elastic\r\n2.1E+11, 0.3\r\n*density\r\n7850.\r\n"
      "*beam section, elset=quad, material=steel, section=circ, lumped=no\r\n0.05\r\n";
  const Model m = parse_inp_string(deck);
  BOOST_TEST(m.nodes.size() == 3u);
  BOOST_TEST(m.find_node(2)->x[1] == 0.0);
  BOOST_TEST(m.find_node(3)->x[0] == 1.0);
  BOOST_REQUIRE(m.elements.size() == 1u);
  BOOST_TEST(m.elements[0].nodes == (std::vector<std::int64_t>{1, 2, 3}));
  BOOST_TEST((m.elements[0].kind == ElementKind::Beam3Timoshenko));
  BOOST_TEST(m.node_sets.count("CHAIN") == 1u);
  BOOST_TEST(*m.beam_sections[0].lumped == false);
  BOOST_TEST(!m.beam_sections[0].n1.has_value());  // Abaqus default, decided by modal/
}

BOOST_AUTO_TEST_CASE(sets_generate_and_sets_of_sets) {
  const Model m = parse_inp_string(std::string(steel_beam) +
                                   "*NSET, NSET=ODD, GENERATE\n1, 3, 2\n"
                                   "*NSET, NSET=MIDDLE\n2\n"
                                   "*NSET, NSET=BOTH\nODD, middle\n"
                                   "*ELSET, ELSET=FIRST\n1,\n"
                                   "*ELSET, ELSET=EVERY, GENERATE\n1, 2\n");
  BOOST_TEST(m.node_sets.at("ODD") == (std::vector<std::int64_t>{1, 3}));
  BOOST_TEST(m.node_sets.at("BOTH") == (std::vector<std::int64_t>{1, 2, 3}));
  BOOST_TEST(m.element_sets.at("FIRST") == (std::vector<std::int64_t>{1}));
  BOOST_TEST(m.element_sets.at("EVERY") == (std::vector<std::int64_t>{1, 2}));
}

BOOST_AUTO_TEST_CASE(boundary_ranges_and_named_types) {
  const Model m = parse_inp_string(std::string(steel_beam) +
                                   "*NSET, NSET=ENDS\n1, 3\n"
                                   "*BOUNDARY\n"
                                   "ENDS, XSYMM\n"
                                   "2, 1, 3, 0.0\n"
                                   "2, 6\n"
                                   "*Boundary, op=MOD\n3, encastre\n");
  // XSYMM on nodes 1 and 3: (1), (5-6) each; then 2: 1-3; 2: 6; 3: 1-6.
  BOOST_REQUIRE(m.boundaries.size() == 7u);
  BOOST_TEST(m.boundaries[0].node == 1);
  BOOST_TEST(m.boundaries[0].first_dof == 1);
  BOOST_TEST(m.boundaries[0].last_dof == 1);
  BOOST_TEST(m.boundaries[1].node == 3);
  BOOST_TEST(m.boundaries[2].first_dof == 5);
  BOOST_TEST(m.boundaries[2].last_dof == 6);
  BOOST_TEST(m.boundaries[4].first_dof == 1);
  BOOST_TEST(m.boundaries[4].last_dof == 3);
  BOOST_TEST(m.boundaries[5].first_dof == 6);
  BOOST_TEST(m.boundaries[5].last_dof == 6);
  BOOST_TEST(m.boundaries[6].node == 3);
  BOOST_TEST(m.boundaries[6].last_dof == 6);
  BOOST_TEST(m.boundaries[6].where.line == 23u);
}

BOOST_AUTO_TEST_CASE(every_named_boundary_type) {
  const std::pair<const char*, std::vector<int>> cases[] = {
      {"ENCASTRE", {1, 2, 3, 4, 5, 6}}, {"PINNED", {1, 2, 3}}, {"XSYMM", {1, 5, 6}},
      {"YSYMM", {2, 4, 6}},             {"ZSYMM", {3, 4, 5}},  {"XASYMM", {2, 3, 4}},
      {"YASYMM", {1, 3, 5}},            {"ZASYMM", {1, 2, 6}}};
  for (const auto& [name, dofs] : cases) {
    const Model m = parse_inp_string("*NODE\n1, 0, 0, 0\n*BOUNDARY\n1, " + std::string(name) + "\n");
    std::vector<int> got;
    for (const auto& b : m.boundaries)
      for (int d = b.first_dof; d <= b.last_dof; ++d) got.push_back(d);
    BOOST_TEST_CONTEXT(name) { BOOST_TEST(got == dofs); }
  }
}

BOOST_AUTO_TEST_CASE(equations_over_lines_and_sets) {
  const Model m = parse_inp_string(std::string(steel_beam) +
                                   "*NODE, NSET=TOPS\n11, 0, 0, -1\n13, 2, 0, -1\n"
                                   "*NSET, NSET=DECKS\n1, 3\n"
                                   "*EQUATION\n"
                                   "5\n"
                                   "1, 1, 1.0, 2, 1, -0.25, 3, 1, -0.25, 11, 1, -0.25\n"
                                   "13, 1, -0.25\n"
                                   "2\n"
                                   "DECKS, 3, 1.0, TOPS, 3, -1.0\n");
  BOOST_REQUIRE(m.equations.size() == 3u);
  BOOST_TEST(m.equations[0].terms.size() == 5u);
  BOOST_TEST(m.equations[0].terms[4].node == 13);
  BOOST_TEST(m.equations[0].terms[4].coefficient == -0.25);
  // The set equation applies member by member: (1, 11) and (3, 13).
  BOOST_TEST(m.equations[1].terms[0].node == 1);
  BOOST_TEST(m.equations[1].terms[1].node == 11);
  BOOST_TEST(m.equations[2].terms[0].node == 3);
  BOOST_TEST(m.equations[2].terms[1].node == 13);
  BOOST_TEST(m.equations[2].terms[1].dof == 3);
}

BOOST_AUTO_TEST_CASE(mpc_beam_and_tie) {
  const Model m = parse_inp_string(std::string(steel_beam) +
                                   "*NODE\n10, 1.0, 0.0, -2.0\n11, 1.0, 0.0, -2.0\n"
                                   "*MPC\nBEAM, 10, 2\ntie, 11, 10\n");
  BOOST_REQUIRE(m.mpcs.size() == 2u);
  BOOST_TEST((m.mpcs[0].kind == MpcKind::Beam));
  BOOST_TEST(m.mpcs[0].dependent == 10);
  BOOST_TEST(m.mpcs[0].independent == 2);
  BOOST_TEST((m.mpcs[1].kind == MpcKind::Tie));
}

BOOST_AUTO_TEST_CASE(frequency_request_for_each_eigensolver) {
  Model m = parse_inp_string(std::string(steel_beam) +
                             "*STEP, NAME=Modes\n*FREQUENCY, EIGENSOLVER=LANCZOS\n20, 0.1, 5.0, "
                             "0.25\n*END STEP\n");
  BOOST_REQUIRE(m.frequency.has_value());
  BOOST_TEST(*m.frequency->num_modes == 20);
  BOOST_TEST(*m.frequency->min_frequency_hz == 0.1);
  BOOST_TEST(*m.frequency->max_frequency_hz == 5.0);
  BOOST_TEST(*m.frequency->shift_point == 0.25);
  m = parse_inp_string(std::string(steel_beam) +
                       "*STEP\n*FREQUENCY, EIGENSOLVER=SUBSPACE\n8, 3.5, 0.01\n*END STEP\n");
  BOOST_TEST(*m.frequency->num_modes == 8);
  BOOST_TEST(*m.frequency->max_frequency_hz == 3.5);
  BOOST_TEST(!m.frequency->min_frequency_hz.has_value());
  BOOST_TEST(*m.frequency->shift_point == 0.01);
  m = parse_inp_string(std::string(steel_beam) + "*STEP\n*FREQUENCY\n, , 2.0\n*END STEP\n");
  BOOST_TEST(!m.frequency->num_modes.has_value());
  BOOST_TEST(*m.frequency->max_frequency_hz == 2.0);
}

BOOST_AUTO_TEST_CASE(output_requests_warn_once_with_their_line) {
  const Model m = parse_inp_string(std::string(steel_beam) +
                                   "*STEP\n*FREQUENCY\n5\n*OUTPUT, FIELD\n*NODE OUTPUT\nU\n"
                                   "*EL PRINT\nS\n*RESTART, WRITE\n*CLOAD\n2, 3, -1000.0\n"
                                   "*END STEP\n",
                                   "deck.inp");
  BOOST_REQUIRE(m.warnings.size() == 5u);
  BOOST_TEST(m.warnings[0].str() == "deck.inp:19:1: warning: *OUTPUT ignored: it does not change "
                                    "the modes");
  BOOST_TEST(m.warnings[1].str().find("*NODE OUTPUT") != std::string::npos);
  BOOST_TEST(m.warnings[2].where.line == 22u);
  BOOST_TEST(m.warnings[4].str() == "deck.inp:25:1: warning: *CLOAD ignored: loads do not change "
                                    "the modes of a *FREQUENCY step");
}

BOOST_AUTO_TEST_CASE(reports_every_error_at_once) {
  const std::string msg = error_of("*NODE\n1, x, 0, 0\n2, 0, 0, y\n*FOO\n*BOUNDARY\n1, 9\n");
  BOOST_TEST(msg == "deck.inp:2:4: error: expected the X coordinate (a number), got 'x'\n"
                    "deck.inp:3:10: error: expected the Z coordinate (a number), got 'y'\n"
                    "deck.inp:4:1: error: unknown keyword *FOO\n"
                    "deck.inp:6:4: error: expected a degree of freedom (1 to 6), got 9");
}

BOOST_AUTO_TEST_CASE(includes_resolve_relative_to_the_including_file) {
  const Model m = read_inp(std::string(WVBI_TEST_DATA) + "/inp/include/main.inp");
  BOOST_TEST(m.nodes.size() == 3u);
  BOOST_TEST(m.node_sets.at("ALL").size() == 3u);  // the included data lines continue *NODE
  BOOST_TEST(m.elements.size() == 2u);
  BOOST_TEST(m.heading == "Include test");
  BOOST_TEST((m.beam_sections.at(0).shape == SectionShape::Pipe));
}

BOOST_AUTO_TEST_CASE(parts_and_instances_are_scoped_and_placed) {
  // One girder part, instanced twice: once moved 10 m along X, once rotated 90 degrees about the
  // global Z axis through the origin (after a 5 m translation along X).
  const std::string deck = R"(*PART, NAME=Girder
*NODE
1, 0.0, 0.0, 0.0
2, 4.0, 0.0, 0.0
*ELEMENT, TYPE=B31, ELSET=BEAM
1, 1, 2
*NSET, NSET=LEFT
1
*BEAM SECTION, ELSET=BEAM, MATERIAL=STEEL, SECTION=RECT
0.1, 0.2
0.0, 1.0, 0.0
*END PART
*ASSEMBLY, NAME=Bridge
*INSTANCE, NAME=G1, PART=Girder
10.0, 0.0, 0.0
*END INSTANCE
*INSTANCE, NAME=G2, PART=GIRDER
5.0, 0.0, 0.0
0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 90.0
*END INSTANCE
*NODE
1, 0.0, 0.0, 9.0
*NSET, NSET=RIGHTS, INSTANCE=G1
2
*NSET, NSET=LEFTS
G1.LEFT, G2.Left
*EQUATION
2
G1.2, 1, 1.0, G2.1, 1, -1.0
*END ASSEMBLY
*MATERIAL, NAME=STEEL
*ELASTIC
210e9, 0.3
*DENSITY
7850
*BOUNDARY
LEFTS, ENCASTRE
)";
  const Model m = parse_inp_string(deck);
  BOOST_REQUIRE(m.instances.size() == 2u);
  BOOST_TEST(m.instances[0].name == "G1");
  BOOST_TEST(m.instances[0].id_offset == 10);  // stride: smallest power of 10 above the part ids
  BOOST_TEST(m.instances[1].id_offset == 20);
  BOOST_REQUIRE(m.nodes.size() == 5u);
  BOOST_TEST(m.find_node(11)->x[0] == 10.0);
  BOOST_TEST(m.find_node(12)->x[0] == 14.0);
  // G2: translated to x = 5 then rotated 90 degrees about Z: (5, 0) -> (0, 5), (9, 0) -> (0, 9).
  const Vec3 a = m.find_node(21)->x, b = m.find_node(22)->x;
  BOOST_TEST(near(a[0], 0.0));
  BOOST_TEST(near(a[1], 5.0));
  BOOST_TEST(near(b[1], 9.0));
  BOOST_TEST(m.find_node(1)->x[2] == 9.0);  // assembly-level node keeps its id
  BOOST_TEST(m.elements.at(1).id == 21);
  BOOST_TEST(m.elements.at(1).nodes == (std::vector<std::int64_t>{21, 22}));
  BOOST_TEST(m.elements.at(1).elset == "G2.BEAM");
  BOOST_TEST(m.node_sets.at("G1.LEFT") == (std::vector<std::int64_t>{11}));
  BOOST_TEST(m.node_sets.at("RIGHTS") == (std::vector<std::int64_t>{12}));
  BOOST_TEST(m.node_sets.at("LEFTS") == (std::vector<std::int64_t>{11, 21}));
  BOOST_REQUIRE(m.beam_sections.size() == 2u);
  BOOST_TEST(m.beam_sections[1].elset == "G2.BEAM");
  // n1 = +Y in the part is rotated with the instance: -X globally.
  BOOST_TEST(near((*m.beam_sections[1].n1)[0], -1.0));
  BOOST_TEST(near((*m.beam_sections[1].n1)[1], 0.0));
  BOOST_TEST(m.equations.at(0).terms[0].node == 12);
  BOOST_TEST(m.equations.at(0).terms[1].node == 21);
  BOOST_TEST(m.boundaries.size() == 2u);
  BOOST_TEST(m.elements[0].section == 0);
  BOOST_TEST(m.elements[1].section == 1);
}

BOOST_AUTO_TEST_CASE(example_simply_supported_beam) {
  const Model m = read_inp(std::string(WVBI_SOURCE_DIR) + "/examples/beam/simply_supported.inp");
  BOOST_TEST(m.nodes.size() == 21u);
  BOOST_TEST(m.elements.size() == 20u);
  BOOST_TEST(m.find_node(21)->x[0] == 10.0);
  BOOST_TEST((m.beam_sections.at(0).shape == SectionShape::Box));
  BOOST_TEST(*m.frequency->num_modes == 10);
  BOOST_TEST(m.warnings.size() == 1u);  // *NODE FILE
  for (const auto& e : m.elements) BOOST_TEST(e.section == 0);
}

BOOST_AUTO_TEST_CASE(example_three_span_deck) {
  const Model m = read_inp(std::string(WVBI_SOURCE_DIR) + "/examples/deck/three_span_deck.inp");
  BOOST_TEST(m.node_sets.at("DECK").size() == 41u);
  std::size_t beams = 0, masses = 0;
  for (const auto& e : m.elements) {
    beams += e.kind == ElementKind::Beam2Timoshenko;
    masses += e.kind == ElementKind::PointMass;
  }
  BOOST_TEST(beams == 50u);
  BOOST_TEST(masses == 41u);
  BOOST_TEST(m.equations.size() == 5u);
  BOOST_TEST(m.beam_sections.size() == 2u);
  BOOST_TEST(*m.frequency->max_frequency_hz == 5.0);
  // ENCASTRE at the two pier bases, DOFs 2-4 at the two abutments.
  BOOST_TEST(m.boundaries.size() == 4u);
  double lumped = 0;
  for (const auto& p : m.point_masses)
    lumped += p.mass * static_cast<double>(m.element_sets.at(p.elset).size());
  BOOST_TEST(lumped == 39 * 8250.0 + 2 * 4125.0);  // 3.3 t/m over 100 m
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(inp_reader_more)

BOOST_AUTO_TEST_CASE(unused_part_warns_and_assembly_elements_use_instance_nodes) {
  const Model m = parse_inp_string(R"(*PART, NAME=PIER
*NODE
1, 0, 0, 0
2, 0, 0, 5
*ELEMENT, TYPE=B31, ELSET=COLUMN
1, 1, 2
*BEAM SECTION, ELSET=COLUMN, MATERIAL=C, SECTION=CIRC
0.6
1, 0, 0
*END PART
*PART, NAME=SPARE
*END PART
*ASSEMBLY, NAME=A
*INSTANCE, NAME=P1, PART=PIER
*END INSTANCE
*NODE
7, 0, 0, 5
*ELEMENT, TYPE=SPRING2, ELSET=BEARING
7, P1.2, 7
*END ASSEMBLY
*MATERIAL, NAME=C
*ELASTIC
30e9, 0.2
*DENSITY
2400
*SPRING, ELSET=BEARING
3, 3
1e9
)", "cae.inp");
  BOOST_REQUIRE(m.warnings.size() == 1u);
  BOOST_TEST(m.warnings[0].str() == "cae.inp:11:1: warning: part 'SPARE' is never instanced: it "
                                    "is not in the model");
  BOOST_TEST(m.elements.back().id == 7);
  BOOST_TEST(m.elements.back().nodes == (std::vector<std::int64_t>{12, 7}));
}

BOOST_AUTO_TEST_CASE(nlgeom_and_second_frequency_step_are_errors) {
  BOOST_TEST(error_of(std::string(steel_beam) + "*STEP, NLGEOM\n*FREQUENCY\n5\n*END STEP\n") ==
             "deck.inp:16:8: error: NLGEOM is not supported (linear modal analysis)");
  BOOST_TEST(error_of(std::string(steel_beam) +
                      "*STEP\n*FREQUENCY\n5\n*END STEP\n*STEP\n*FREQUENCY\n6\n*END STEP\n") ==
             "deck.inp:21:1: error: a second *FREQUENCY request (first at deck.inp:17:1): one "
             "frequency step per model");
}

// Mutated decks (characters deleted, replaced, inserted; lines cut) must give a model or a
// SourceError, never a crash or another exception (run under ASan by scripts/test.sh).
BOOST_AUTO_TEST_CASE(mutated_decks_never_crash) {
  const std::string base = std::string(steel_beam) +
                           "*NSET, NSET=ENDS\n1, 3\n*BOUNDARY\nENDS, PINNED\n*EQUATION\n2\n"
                           "2, 3, 1.0, 3, 3, -1.0\n*STEP\n*FREQUENCY\n4, 0, 10\n*END STEP\n";
  const std::string alphabet = "*,=.\n-+ 0123456789eEabcXYZ\r\t";
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<std::size_t>(state >> 33);
  };
  int parsed = 0, rejected = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string deck = base;
    const int edits = 1 + static_cast<int>(next() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = next() % deck.size();
      switch (next() % 4) {
        case 0: deck.erase(pos, 1); break;
        case 1: deck[pos] = alphabet[next() % alphabet.size()]; break;
        case 2: deck.insert(pos, 1, alphabet[next() % alphabet.size()]); break;
        default: deck.resize(pos); break;
      }
      if (deck.empty()) deck = "*";
    }
    try {
      parse_inp_string(deck, "mutated.inp");
      ++parsed;
    } catch (const SourceError& e) {
      ++rejected;
      BOOST_TEST(std::string(e.what()).find("mutated.inp") == 0u);
    }
  }
  BOOST_TEST_MESSAGE("mutated decks: " << parsed << " parsed, " << rejected << " rejected");
  BOOST_TEST(rejected > 0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(inp_reader_lexical)

BOOST_AUTO_TEST_CASE(continued_keyword_lines_and_quoted_names) {
  const Model m = parse_inp_string(R"(*NODE
1, 0, 0, 0
2, 1, 0, 0
*ELEMENT, TYPE=B31,
 ELSET="Main Girder"
1, 1, 2
*MATERIAL, NAME=S
*ELASTIC
2e11, 0.3
*DENSITY
7850
*BEAM SECTION, ELSET="Main Girder", MATERIAL=S,
   SECTION=RECT
0.1, 0.2
)");
  BOOST_TEST(m.element_sets.count("MAIN GIRDER") == 1u);
  BOOST_TEST(m.elements.at(0).section == 0);
  BOOST_TEST((m.beam_sections.at(0).shape == SectionShape::Rect));
}

BOOST_AUTO_TEST_CASE(an_error_is_not_repeated_by_its_consequences) {
  // Node 2's line is malformed: the element and the boundary that use it are not reported.
  BOOST_TEST(error_of(std::string(steel_beam).replace(std::string(steel_beam).find("2, 1.0"), 6,
                                                      "2, one") +
                      "*BOUNDARY\n2, 1, 6\n") ==
             "deck.inp:3:4: error: expected the X coordinate (a number), got 'one'");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(inp_reader_cae)

// A portal frame as Abaqus/CAE writes it: parts, four instances (one rotated about the global
// Y axis), internal generated sets, assembly-level sets, an equation and an MPC across instances,
// and the usual CAE *Preprint / *Frequency / *Restart / *Output lines.
BOOST_AUTO_TEST_CASE(abaqus_cae_deck) {
  const Model m = read_inp(std::string(WVBI_TEST_DATA) + "/inp/cae_portal.inp");
  BOOST_REQUIRE(m.instances.size() == 4u);
  BOOST_TEST(m.instances[3].name == "BRACE-1");
  BOOST_TEST(m.instances[3].id_offset == 40);
  BOOST_TEST(m.nodes.size() == 12u);
  BOOST_TEST(m.elements.size() == 8u);
  // Beam-1 sits on the column tops.
  BOOST_TEST(m.find_node(33)->x[0] == 4.0);
  BOOST_TEST(m.find_node(33)->x[2] == 5.0);
  // The brace: rotated by -theta (right hand about +Y), so its far end (4, 0, 0) moves to
  // x' = 4 cos(theta), z' = 4 sin(theta).
  const double th = 51.3401917 * M_PI / 180.0;
  BOOST_TEST(std::abs(m.find_node(43)->x[0] - 4 * std::cos(th)) < 1e-12);
  BOOST_TEST(std::abs(m.find_node(43)->x[2] - 4 * std::sin(th)) < 1e-12);
  BOOST_TEST(m.node_sets.at("BASES") == (std::vector<std::int64_t>{11, 21}));
  BOOST_TEST(m.node_sets.at("KNEE") == (std::vector<std::int64_t>{31}));
  BOOST_TEST(m.element_sets.count("BRACE-1._PICKEDSET3") == 1u);
  BOOST_TEST(m.beam_sections.size() == 4u);
  for (const auto& e : m.elements) BOOST_TEST(e.section >= 0);
  BOOST_TEST(m.equations.at(0).terms[0].node == 31);
  BOOST_TEST(m.equations.at(0).terms[1].node == 13);
  BOOST_TEST(m.mpcs.at(0).dependent == 33);
  BOOST_TEST(m.mpcs.at(0).independent == 23);
  BOOST_TEST(m.boundaries.size() == 2u);
  BOOST_TEST(*m.frequency->num_modes == 12);
  // *Preprint, NORMALIZATION=DISPLACEMENT, *Restart, *Output.
  BOOST_REQUIRE(m.warnings.size() == 4u);
  BOOST_TEST(m.warnings[0].where.line == 4u);
  BOOST_TEST(m.warnings[1].message ==
             "NORMALIZATION=displacement ignored: wvbi always mass-normalises modes");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_CASE(errors_stop_at_one_hundred) {
  std::string deck = "*NODE\n";
  for (int i = 1; i <= 5000; ++i) deck += std::to_string(i) + ", x, 0, 0\n";
  try {
    parse_inp_string(deck, "bad.inp");
    BOOST_ERROR("expected SourceError");
  } catch (const SourceError& e) {
    BOOST_TEST(e.diagnostics().size() == 101u);  // 100 errors and the note saying it stopped
    BOOST_TEST((e.diagnostics().back().severity == Severity::Note));
  }
}

BOOST_AUTO_TEST_CASE(an_include_cycle_is_an_error) {
  const std::string path = std::string(WVBI_TEST_DATA) + "/inp/include/cycle.inp";
  try {
    read_inp(path);
    BOOST_ERROR("expected SourceError");
  } catch (const SourceError& e) {
    BOOST_TEST(std::string(e.what()) ==
               path + ":2:17: error: *INCLUDE nested deeper than 32 levels (does a file include "
                      "itself?)");
  }
}

BOOST_AUTO_TEST_CASE(an_instance_followed_by_a_keyword_continued_past_the_end) {
  // Found by fuzz_inp (tests/data/fuzz/inp/instance_before_trailing_keyword_comma.inp): the
  // last line '*STEP,' looks ahead for its continuation, which leaves the file, and *INSTANCE
  // then asked the stream for its position with no file open: a segfault in release builds.
  const std::string deck = "*PART, NAME=P\n*NODE\n1, 0, 0, 0\n*END PART\n*ASSEMBLY, NAME=A\n"
                           "*INSTANCE, NAME=I, PART=P\n1., 2., 3.\n*STEP,\n";
  try {
    parse_inp_string(deck, "cut.inp");
    BOOST_ERROR("expected SourceError");
  } catch (const SourceError& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("cut.inp:6:1: error: missing *END INSTANCE") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(instance_numbering_never_overflows_64_bits) {
  // Found by the fuzz_inp campaign (UBSan, tests/data/fuzz/inp/instance_part_ids_near_int64_max.inp):
  // a part with a node id of 10^18 made the instance id stride (the power of ten above the
  // largest id) overflow while it was searched for.
  for (const char* id : {"1000000000000000000", "9000000000000000000"}) {
    const std::string deck = std::string("*PART, NAME=P\n*NODE\n") + id +
                             ", 0, 0, 0\n*END PART\n*ASSEMBLY, NAME=A\n*INSTANCE, NAME=I, PART=P\n"
                             "*END INSTANCE\n*END ASSEMBLY\n";
    try {
      parse_inp_string(deck, "big.inp");
      BOOST_ERROR("expected SourceError for id " << id);
    } catch (const SourceError& e) {
      BOOST_TEST_MESSAGE(e.what());
      BOOST_TEST(std::string(e.what()).find("big.inp:6:1: error: part ids up to " + std::string(id) +
                                            " leave no room") != std::string::npos);
    }
  }
  // Ids of 10^17 leave room for 8 instances (stride 10^18): the 9th is refused, not wrapped.
  std::string deck = "*PART, NAME=P\n*NODE\n100000000000000000, 0, 0, 0\n*END PART\n*ASSEMBLY, NAME=A\n";
  for (int i = 1; i <= 9; ++i) deck += "*INSTANCE, NAME=I" + std::to_string(i) + ", PART=P\n*END INSTANCE\n";
  deck += "*END ASSEMBLY\n";
  try {
    parse_inp_string(deck, "many.inp");
    BOOST_ERROR("expected SourceError");
  } catch (const SourceError& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("error: too many instances for the parts' id range (instance 9") !=
               std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(a_generate_range_is_bounded_and_never_wraps) {
  // Found by the fuzz_inp campaign (a timeout): ids 1..2e9 took 75 s and 17 GB; a range ending
  // at INT64_MAX made `i += step` wrap past the end.
  for (const char* range : {"1, 2000000000, 1", "9223372036854775000, 9223372036854775807, 1",
                            "-9223372036854775807, 9223372036854775807, 3"}) {
    const std::string deck = std::string("*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n*NSET, NSET=ALL, GENERATE\n") + range + "\n";
    try {
      parse_inp_string(deck, "gen.inp");
      BOOST_TEST(std::string(range).starts_with("9223372036854775000"), range);  // 808 ids: accepted
    } catch (const SourceError& e) {
      BOOST_TEST_MESSAGE(e.what());
      BOOST_TEST(std::string(e.what()).find("a set holds at most 10000000 members") != std::string::npos, range);
    }
  }
}
