// The format-neutral VTK XML writer (meshio/vtu.hpp): what it writes can be parsed back to the
// same numbers in both encodings, and bad grids are refused naming what is wrong. The read-back
// with VTK's own reader is tests/workflows/test_export_cli.cpp.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "meshio/vtu.hpp"

namespace {
using namespace wvbi;

vtk::Grid two_lines() {
  vtk::Grid g;
  g.points = {0, 0, 0, 1, 0, 0, 2, 0.5, 0, 3, 0, 1};
  g.add_cell(vtk::kLine, {0, 1});
  g.add_cell(vtk::kQuadraticEdge, {1, 3, 2});
  g.point_data.push_back({"displacement", 3, {0.1, 0, 0, 0.2, 1e-300, 0, -0.3, 0, 0, 1.0 / 3.0, 0, 0}, {"UX", "UY", "UZ"}});
  g.point_ids.push_back({"node_id", {11, 12, 13, 14}});
  g.field_data.push_back({"frequency_hz", 1, {0.5, 1.25}, {}});
  g.active_vectors = "displacement";
  return g;
}

// The numbers between the opening tag of array `name` and its </DataArray> (ASCII encoding).
std::vector<double> ascii_array(const std::string& xml, const std::string& name) {
  const auto at = xml.find("Name=\"" + name + "\"");
  BOOST_REQUIRE(at != std::string::npos);
  const auto start = xml.find('>', at) + 1, end = xml.find("</DataArray>", at);
  std::istringstream in(xml.substr(start, end - start));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

// The block of array `name` in the appended section: UInt64 byte count, then the bytes.
template <class T>
std::vector<T> raw_array(const std::string& xml, const std::string& name) {
  const auto at = xml.find("Name=\"" + name + "\"");
  BOOST_REQUIRE(at != std::string::npos);
  const auto off_at = xml.find("offset=\"", at) + 8;
  const std::size_t offset = std::stoull(xml.substr(off_at));
  const std::size_t base = xml.find("encoding=\"raw\">") ;
  BOOST_REQUIRE(base != std::string::npos);
  const std::size_t data = xml.find('_', base) + 1 + offset;
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, xml.data() + data, sizeof bytes);
  std::vector<T> v(bytes / sizeof(T));
  std::memcpy(v.data(), xml.data() + data + sizeof bytes, bytes);
  return v;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(vtu_writer)

BOOST_AUTO_TEST_CASE(ascii_values_read_back_exactly) {
  const vtk::Grid g = two_lines();
  const std::string xml = vtk::format_vtu(g, vtk::Encoding::ascii);
  BOOST_TEST(xml.find("<PointData Vectors=\"displacement\">") != std::string::npos);
  BOOST_TEST(xml.find("NumberOfPoints=\"4\" NumberOfCells=\"2\"") != std::string::npos);
  BOOST_TEST(ascii_array(xml, "displacement") == g.point_data[0].values);  // 17 digits: exact
  BOOST_TEST(ascii_array(xml, "frequency_hz") == g.field_data[0].values);
  BOOST_TEST(ascii_array(xml, "offsets") == (std::vector<double>{2, 5}));
  BOOST_TEST(ascii_array(xml, "types") == (std::vector<double>{3, 21}));
  BOOST_TEST(ascii_array(xml, "connectivity") == (std::vector<double>{0, 1, 1, 3, 2}));
}

BOOST_AUTO_TEST_CASE(appended_raw_blocks_hold_the_same_numbers) {
  const vtk::Grid g = two_lines();
  const std::string xml = vtk::format_vtu(g, vtk::Encoding::appended_raw);
  BOOST_TEST(xml.find("header_type=\"UInt64\"") != std::string::npos);
  BOOST_TEST(raw_array<double>(xml, "displacement") == g.point_data[0].values);
  BOOST_TEST(raw_array<double>(xml, "Points") == g.points);
  BOOST_TEST(raw_array<std::int64_t>(xml, "node_id") == g.point_ids[0].values);
  BOOST_TEST(raw_array<std::int64_t>(xml, "offsets") == g.offsets);
  BOOST_TEST(raw_array<std::uint8_t>(xml, "types") == g.types);
}

BOOST_AUTO_TEST_CASE(non_finite_values_and_bad_sizes_are_refused) {
  vtk::Grid g = two_lines();
  g.point_data[0].values[4] = std::numeric_limits<double>::quiet_NaN();
  try {
    (void)vtk::format_vtu(g, vtk::Encoding::ascii);
    BOOST_FAIL("a NaN was written");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("'displacement'") != std::string::npos);
    BOOST_TEST(std::string(e.what()).find("index 4") != std::string::npos);
  }
  g = two_lines();
  g.point_data[0].values.pop_back();
  BOOST_CHECK_THROW((void)vtk::format_vtu(g, vtk::Encoding::ascii), std::invalid_argument);
  g = two_lines();
  g.connectivity[1] = 4;  // no point 4
  BOOST_CHECK_THROW((void)vtk::format_vtu(g, vtk::Encoding::ascii), std::invalid_argument);
  BOOST_CHECK_THROW((void)vtk::format_pvd({{std::numeric_limits<double>::infinity(), "a.vtu"}}),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(files_are_published_whole) {
  const auto dir = std::filesystem::temp_directory_path() / "wvbi_test_vtu";
  std::filesystem::create_directories(dir);
  vtk::write_vtu(dir / "a.vtu", two_lines(), vtk::Encoding::appended_raw);
  vtk::write_pvd(dir / "a.pvd", {{0.0, "a.vtu"}, {0.5, "a.vtu"}});
  std::ifstream in(dir / "a.pvd");
  const std::string pvd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BOOST_TEST(pvd.find("timestep=\"0.5\" group=\"\" part=\"0\" file=\"a.vtu\"") != std::string::npos);
  BOOST_TEST(std::filesystem::file_size(dir / "a.vtu") > 200u);
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(numbered_names_sort_in_order) {
  BOOST_TEST(vtk::numbered_name("mode", 7, 84, ".vtu") == "mode_007.vtu");
  BOOST_TEST(vtk::numbered_name("response", 12, 12001, ".vtu") == "response_00012.vtu");
}

BOOST_AUTO_TEST_SUITE_END()
