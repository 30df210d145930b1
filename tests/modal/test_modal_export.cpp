// The modal basis in other tools' formats: the beam mesh as VTK cells (modal/vtu_export.hpp)
// and the mode shapes in the CSV layout the importer reads (modal/mode_set_export.hpp), both
// checked on a small hand-made basis whose every number is known.
#include <boost/test/unit_test.hpp>

#include <filesystem>

#include "meshio/mode_set.hpp"
#include "modal/mode_set_export.hpp"
#include "modal/vtu_export.hpp"

namespace {
using namespace wvbi;

// Nodes 10, 20, 30 (a B31 from 10 to 20), 20-25-30 a B32 (end, middle, end), node 99 alone
// (a lumped mass); two modes with distinct values everywhere.
modal::ModalBasis small_basis() {
  modal::ModalBasis b;
  b.node_ids = {10, 20, 25, 30, 99};
  b.coords.resize(5, 3);
  b.coords << 0, 0, 0, 10, 0, 0, 15, 0, 0, 20, 0, 0, 5, 3, -1;
  b.node_sets["DECK"] = {10, 20, 25, 30};
  b.node_sets["END"] = {30};
  b.element_ids = {1, 2};
  b.element_types = {"B31", "B32"};
  b.element_sets = {"", ""};
  b.element_nodes = {{10, 20, -1}, {20, 25, 30}};
  b.frequency_hz.resize(2);
  b.frequency_hz << 0.8123456789012345, 1.5;
  b.omega_rad_s = b.frequency_hz * 2 * M_PI;
  b.modal_mass = Eigen::VectorXd::Ones(2);
  b.shapes.resize(2, 30);
  for (Eigen::Index i = 0; i < 2; ++i)
    for (Eigen::Index c = 0; c < 30; ++c) b.shapes(i, c) = 1e-3 * (1.0 + static_cast<double>(c)) / (1.0 + 3.0 * static_cast<double>(i)) - 0.01;
  return b;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(modal_export)

BOOST_AUTO_TEST_CASE(mesh_cells_follow_the_elements) {
  const modal::ModalBasis b = small_basis();
  const modal::MeshGrid m = modal::mesh_grid(b, "");
  BOOST_TEST(m.grid.num_points() == 5u);
  // B31 -> line (0, 1); B32 end-middle-end (20, 25, 30) -> quadratic edge (1, 3, 2); node 99 on
  // no element -> vertex (4).
  BOOST_TEST(m.grid.types == (std::vector<std::uint8_t>{vtk::kLine, vtk::kQuadraticEdge, vtk::kVertex}));
  BOOST_TEST(m.grid.connectivity == (std::vector<std::int64_t>{0, 1, 1, 3, 2, 4}));
  BOOST_TEST(m.grid.point_ids.at(0).values == b.node_ids);
  BOOST_TEST(m.grid.points[3 * 4 + 1] == 3.0);

  const modal::MeshGrid end = modal::mesh_grid(b, "END");  // one node, no whole element
  BOOST_TEST(end.grid.types == (std::vector<std::uint8_t>{vtk::kVertex}));
  BOOST_TEST(end.rows == (std::vector<Eigen::Index>{3}));
  try {
    (void)modal::mesh_grid(b, "DEKC");
    BOOST_FAIL("unknown set accepted");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("DECK, END") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(motion_arrays_are_the_shape_columns) {
  const modal::ModalBasis b = small_basis();
  modal::MeshGrid m = modal::mesh_grid(b, "DECK");
  modal::set_motion(m, b.shapes.row(1));
  BOOST_REQUIRE(m.grid.point_data.size() == 2u);
  const auto& disp = m.grid.point_data[0].values;
  const auto& rot = m.grid.point_data[1].values;
  for (std::size_t p = 0; p < 4; ++p)
    for (std::size_t d = 0; d < 3; ++d) {
      BOOST_TEST(disp[3 * p + d] == b.shapes(1, static_cast<Eigen::Index>(6 * p + d)));
      BOOST_TEST(rot[3 * p + d] == b.shapes(1, static_cast<Eigen::Index>(6 * p + 3 + d)));
    }
}

BOOST_AUTO_TEST_CASE(mode_history_is_the_modal_superposition) {
  const modal::ModalBasis b = small_basis();
  const auto dir = std::filesystem::temp_directory_path() / "wvbi_test_modal_export";
  Eigen::MatrixXd q(2, 5);
  q << 1, 2, 3, 4, 5, -1, 0, 1, 0, -1;
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(5, 0.0, 0.4);
  modal::VtuExportOptions o;
  o.stride = 2;
  const auto files = modal::export_modal_history_vtu(b, q, t, dir, "h", o);
  BOOST_TEST(files.size() == 4u);  // steps 0, 2, 4 and the .pvd
  BOOST_TEST(files.back().filename() == "h.pvd");
  BOOST_CHECK_THROW(modal::export_modal_history_vtu(b, q.topRows(1), t, dir, "h", o), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(csv_round_trip_is_exact) {
  const modal::ModalBasis b = small_basis();
  const meshio::ModeSet s = modal::to_mode_set(b, "small");
  const meshio::ModeSet r = meshio::parse_csv_modes(meshio::format_csv_modes(s), "small.csv");
  BOOST_TEST(r.node_ids == b.node_ids);
  BOOST_TEST(r.num_modes() == 2u);
  BOOST_TEST((r.frequency_hz - b.frequency_hz).cwiseAbs().maxCoeff() == 0.0);
  double err = 0;
  for (std::size_t i = 0; i < 2; ++i)
    for (Eigen::Index n = 0; n < 5; ++n)
      for (Eigen::Index d = 0; d < 6; ++d)
        err = std::max(err, std::abs(r.shapes[i](n, d) - b.shapes(static_cast<Eigen::Index>(i), 6 * n + d)));
  BOOST_TEST_MESSAGE("CSV round trip: max |read - written| = " << err);
  BOOST_TEST(err == 0.0);
  for (bool has : r.has_dof) BOOST_TEST(has);
}

BOOST_AUTO_TEST_SUITE_END()
