// Coefficient tables from CSV and inline YAML through the `aero` block parser: the same table
// from both, located errors for bad tables, and the aero.h5 round trip.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "aero_test_util.hpp"
#include "wvbi/aero/aero_config.hpp"
#include "wvbi/aero/aero_file.hpp"
#include "wvbi/aero/table_sources.hpp"

using namespace wvbi;
using namespace wvbi::aero;
using namespace aero_test;

namespace {

const char* kCsv =
    "# section A, illustrative\n"
    "alpha_deg, CD, CL, CM\n"
    "-4, 1.30, -0.52, -0.060\n"
    "-2, 1.22, -0.31, -0.030\n"
    " 0, 1.20, -0.10,  0.000\n"
    " 2, 1.23,  0.12,  0.028\n"
    " 4, 1.31,  0.33,  0.055\n";

std::string block(const std::string& section_source) {
  return "alpha_s_deg: 0\n"
         "sections:\n"
         "  - name: A\n"
         "    B_m: 20\n"
         "    D_m: 3\n" +
         section_source +
         "deck:\n"
         "  - {section: A, x_m: [0, 100]}\n";
}

AeroConfig parse(const std::string& yaml, Diagnostics& diag, const std::string& name = "a.yaml") {
  const auto path = write_file(name, yaml);
  return parse_aero_config(YAML::LoadFile(path.string()), path.string(), scratch(), diag);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(aero_tables)

BOOST_AUTO_TEST_CASE(csv_and_inline_yaml_give_the_same_table_and_coefficients) {
  write_file("A.csv", kCsv);
  Diagnostics d1, d2;
  const AeroConfig from_csv = parse(block("    csv: A.csv\n"), d1);
  const AeroConfig from_yaml = parse(block("    table:\n"
                                           "      alpha_deg: [-4, -2, 0, 2, 4]\n"
                                           "      CD: [1.30, 1.22, 1.20, 1.23, 1.31]\n"
                                           "      CL: [-0.52, -0.31, -0.10, 0.12, 0.33]\n"
                                           "      CM: [-0.060, -0.030, 0.000, 0.028, 0.055]\n"),
                                     d2);
  BOOST_TEST_MESSAGE(all_text(d1) << all_text(d2));
  BOOST_REQUIRE(!d1.has_errors());
  BOOST_REQUIRE(!d2.has_errors());
  const Section& a = from_csv.model.sections.at(0);
  const Section& b = from_yaml.model.sections.at(0);
  BOOST_TEST(a.table.alpha_deg == b.table.alpha_deg);
  BOOST_TEST(a.table.CD == b.table.CD);
  BOOST_TEST(a.table.CL == b.table.CL);
  BOOST_TEST(a.table.CM == b.table.CM);
  BOOST_TEST(a.at_alpha_s.dCL == b.at_alpha_s.dCL);
  // The 5 points fit a quadratic in ±4°: the slope at 0 is the regression slope Σαc/Σα².
  const double k = 180.0 / 3.14159265358979323846;
  const double expected = (-4 * -0.52 - 2 * -0.31 + 2 * 0.12 + 4 * 0.33) / 40.0 * k;
  BOOST_TEST_MESSAGE("dCL/dalpha at 0: " << a.at_alpha_s.dCL << " per rad, closed form "
                                         << expected);
  BOOST_TEST(std::abs(a.at_alpha_s.dCL - expected) < 1e-12);
  BOOST_TEST(a.fit_points == 5);
  BOOST_TEST(from_csv.input_files.size() == 1u);
}

BOOST_AUTO_TEST_CASE(csv_columns_are_found_by_name_in_any_order) {
  write_file("reordered.csv",
             "CM;alpha_deg;CL;CD\n"
             "-0.06;-4;-0.52;1.30\n-0.03;-2;-0.31;1.22\n0;0;-0.10;1.20\n");
  Diagnostics d;
  const CoefficientTable t =
      read_table_csv(scratch() / "reordered.csv", false, {"a.yaml", 1, 1}, d);
  BOOST_TEST(!d.has_errors());
  BOOST_TEST(t.alpha_deg == (std::vector<double>{-4, -2, 0}));
  BOOST_TEST(t.CD == (std::vector<double>{1.30, 1.22, 1.20}));
  BOOST_TEST(t.CM == (std::vector<double>{-0.06, -0.03, 0}));
}

BOOST_AUTO_TEST_CASE(bad_csv_tables_are_located_errors) {
  const auto p = write_file("bad.csv",
                            "alpha_deg,CD,CL,CM\n"
                            "-2,1.2,-0.3,-0.03\n"
                            "0,nan,-0.1,0\n"
                            "0,1.2,-0.1,0\n"
                            "-1,1.2,-0.1,0\n"
                            "3,1.2,x,0\n");
  Diagnostics d;
  parse(block("    csv: bad.csv\n"), d);
  const std::string all = all_text(d);
  BOOST_TEST_MESSAGE(all);
  BOOST_TEST(contains(all, p.string() + ":3:1: error: coefficient table: CD is not a finite number"));
  BOOST_TEST(contains(all, p.string() + ":4:1: error: coefficient table: duplicate angle alpha = 0"));
  BOOST_TEST(contains(all, p.string() + ":5:1: error: coefficient table: alpha not increasing: -1 deg after 0 deg"));
  BOOST_TEST(contains(all, p.string() + ":6:7: error: CL: 'x' is not a number"));
}

BOOST_AUTO_TEST_CASE(header_problems_and_missing_files_are_located) {
  write_file("hdr.csv", "alpha_deg,CD,Cl_x,CM\n0,1,2,3\n");
  Diagnostics d1;
  parse(block("    csv: hdr.csv\n"), d1);
  const std::string a = all_text(d1);
  BOOST_TEST_MESSAGE(a);
  BOOST_TEST(contains(a, "hdr.csv:1:14: error: unknown column 'Cl_x', did you mean 'CL'?"));
  BOOST_TEST(contains(a, "hdr.csv:1:1: error: header has no column 'CL'"));

  Diagnostics d2;
  parse(block("    csv: nowhere.csv\n"), d2, "m.yaml");
  const std::string b = all_text(d2);
  BOOST_TEST_MESSAGE(b);
  BOOST_TEST(contains(b, "m.yaml:6:10: error: cannot open coefficient table"));
}

BOOST_AUTO_TEST_CASE(too_few_angles_and_alpha_s_outside_the_table) {
  Diagnostics d1;
  parse(block("    table: {alpha_deg: [0, 2], CD: [1, 1], CL: [0, 0.1], CM: [0, 0]}\n"), d1);
  const std::string a = all_text(d1);
  BOOST_TEST_MESSAGE(a);
  BOOST_TEST(contains(a, "a.yaml:3:5: error: coefficient table: 2 angle(s); at least 3 are needed"));

  write_file("A.csv", kCsv);
  Diagnostics d2;
  parse("sections:\n"
        "  - name: A\n"
        "    B_m: 20\n"
        "    D_m: 3\n"
        "    alpha_s_deg: 6\n"
        "    csv: A.csv\n"
        "deck: [{section: A, x_m: [0, 1]}]\n",
        d2, "s.yaml");
  const std::string b = all_text(d2);
  BOOST_TEST_MESSAGE(b);
  BOOST_TEST(contains(b, "s.yaml:5:18: error: section 'A': alpha = 6 deg is outside the table [-4, 4] deg"));
}

BOOST_AUTO_TEST_CASE(unknown_keys_missing_alpha_s_and_bad_rules_are_reported_together) {
  write_file("A.csv", kCsv);
  Diagnostics d;
  parse("sections:\n"
        "  - name: A\n"
        "    B_m: 20\n"
        "    D_m: 3\n"
        "    csv: A.csv\n"
        "    slop: {half_width_deg: 3}\n"
        "deck:\n"
        "  - {section: Aa, x_m: [0, 1]}\n"
        "  - {section: A, to: A, node_set: S}\n",
        d, "k.yaml");
  const std::string a = all_text(d);
  BOOST_TEST_MESSAGE(a);
  BOOST_TEST(contains(a, "k.yaml:6:5: error: section: unknown key 'slop' (did you mean 'slope'?)"));
  BOOST_TEST(contains(a, "no static angle"));
  BOOST_TEST(contains(a, "k.yaml:8:15: error: deck rule: 'section': no section 'Aa', did you mean 'A'?"));
  BOOST_TEST(contains(a, "interpolation (`to:`) runs along x"));
}

BOOST_AUTO_TEST_CASE(aero_file_round_trip_and_schema_check) {
  write_file("A.csv", kCsv);
  Diagnostics d;
  AeroConfig c = parse(block("    csv: A.csv\n"), d);
  BOOST_REQUIRE(!d.has_errors());
  c.model.deck.push_back({false, 0, 0, "PIERS", "A", ""});
  const std::string path = (scratch() / "aero.h5").string();
  write_aero_file(c.model, path, {"test", "none", {}});
  const AeroModel m = read_aero_file(path);
  BOOST_REQUIRE(m.sections.size() == 1u);
  const Section& s = m.sections[0];
  const Section& o = c.model.sections[0];
  BOOST_TEST(s.table.CL == o.table.CL);
  BOOST_TEST(s.at_alpha_s.dCM == o.at_alpha_s.dCM);
  BOOST_TEST(s.at_alpha_s.B_m == 20.0);
  BOOST_TEST(s.fit[1].value == o.fit[1].value);
  BOOST_TEST(s.fit[2].slope_per_rad == o.fit[2].slope_per_rad);
  BOOST_TEST(s.slope.degree == 2);
  BOOST_REQUIRE(m.deck.size() == 2u);
  BOOST_TEST(m.deck[0].has_x_range);
  BOOST_TEST(m.deck[0].x_max_m == 100.0);
  BOOST_TEST(m.deck[1].node_set == "PIERS");
  BOOST_TEST(m.config_yaml == c.model.config_yaml);

  // A file of another kind is refused with its name.
  {
    auto lock = h5::lock();
    H5::H5File f = h5::create_file((scratch() / "other.h5").string());
  }
  try {
    read_aero_file((scratch() / "other.h5").string());
    BOOST_FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(contains(e.what(), "other.h5: not a wvbi-aero file"));
  }
  // Non-finite values are never written.
  AeroModel bad = c.model;
  bad.sections[0].at_alpha_s.dCL = std::nan("");
  BOOST_CHECK_THROW(write_aero_file(bad, (scratch() / "bad.h5").string(), {"test", "none", {}}),
                    std::runtime_error);
}

BOOST_AUTO_TEST_CASE(csv_summaries_have_their_headers_and_round_trip_digits) {
  write_file("A.csv", kCsv);
  Diagnostics d;
  const AeroConfig c = parse(block("    csv: A.csv\n"), d);
  BOOST_REQUIRE(!d.has_errors());
  const std::string t = format_table_csv(c.model);
  BOOST_TEST(contains(t, "section,alpha_deg,CD,CL,CM,CD_std,CL_std,CM_std\nA,-4,1.3,-0.52,-0.06,,,\n"));
  const std::string f = format_fit_csv(c.model);
  BOOST_TEST(contains(f, "section,alpha_deg,CD,CL,CM,dCD_per_rad,dCL_per_rad,dCM_per_rad\nA,-4,"));
  const std::string s = format_alpha_s_csv(c.model);
  BOOST_TEST(contains(s, "\nA,0,20,3,"));
}

BOOST_AUTO_TEST_SUITE_END()
