#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <iterator>
#include <limits>
#include <thread>
#include <unistd.h>

#include "meshio/h5io.hpp"

namespace fs = std::filesystem;
using namespace wvbi;

namespace {
fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() / ("wvbi_test_" + std::to_string(::getpid()) + "_" + name);
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void write_sample(const fs::path& p) {
  auto f = h5::create_file(p.string());
  h5::write_provenance(f, {"0.1.0", "abc123", {{"beta_deg", 45.0}, {"record", std::int64_t{3}}}});
  H5::Group root = f.openGroup("/");
  H5::Group g = h5::ensure_group(root, "modes/shapes");
  Eigen::VectorXd v(3);
  v << 1.5, -2.0, 3.25;
  h5::write_vector(g, "frequency_hz", v, "Hz", {{"note", std::string("lowest first")}});
  h5::RowMatrix m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  h5::write_matrix(g, "phi", m, "m/sqrt(kg)");
  h5::write_ints(root, "node_id", {10, 20, 30});
  h5::write_strings(root, "sets", {"DECK", "PIERS"});
}
}  // namespace

BOOST_AUTO_TEST_SUITE(h5io)

BOOST_AUTO_TEST_CASE(round_trip_keeps_shapes_values_and_attributes) {
  const fs::path p = temp_path("rt.h5");
  write_sample(p);
  auto f = h5::open_file(p.string());
  H5::Group root = f.openGroup("/");
  BOOST_TEST(h5::attr_string(root, "tool") == "wvbi");
  BOOST_TEST(h5::attr_double(root, "beta_deg") == 45.0);
  BOOST_TEST(h5::attr_int(root, "record") == 3);
  BOOST_TEST(h5::exists(root, "modes/shapes/phi"));
  BOOST_TEST(!h5::exists(root, "modes/nothing/phi"));
  H5::Group g = root.openGroup("modes/shapes");
  const Eigen::VectorXd v = h5::read_vector(g, "frequency_hz");
  BOOST_TEST(v.size() == 3);
  BOOST_TEST(v(2) == 3.25);
  const h5::RowMatrix m = h5::read_matrix(g, "phi");
  BOOST_TEST(m.rows() == 2);
  BOOST_TEST(m.cols() == 3);
  BOOST_TEST(m(1, 0) == 4.0);  // row-major on disk = Eigen shape
  BOOST_TEST(h5::attr_string(g.openDataSet("phi"), "units") == "m/sqrt(kg)");
  BOOST_TEST(h5::read_ints(root, "node_id")[1] == 20);
  BOOST_TEST(h5::read_strings(root, "sets")[1] == "PIERS");
  fs::remove(p);
}

BOOST_AUTO_TEST_CASE(non_finite_values_are_refused_in_every_dataset_and_attribute) {
  // The one place every format's datasets go through refuses NaN and infinities, so that no
  // writer can publish a failed computation as a result.
  const fs::path p = temp_path("nonfinite.h5");
  auto f = h5::create_file(p.string());
  H5::Group root = f.openGroup("/");
  const auto refused = [](auto&& write, const std::string& name) {
    try {
      write();
    } catch (const std::runtime_error& e) {
      BOOST_TEST_MESSAGE(e.what());
      return std::string(e.what()).find("'" + name + "'") != std::string::npos &&
             std::string(e.what()).find("non-finite") != std::string::npos;
    }
    return false;
  };
  Eigen::VectorXd v = Eigen::VectorXd::Ones(5);
  v(3) = std::nan("");
  BOOST_TEST(refused([&] { h5::write_vector(root, "v", v); }, "v"));
  h5::RowMatrix m = h5::RowMatrix::Zero(2, 2);
  m(1, 1) = -std::numeric_limits<double>::infinity();
  BOOST_TEST(refused([&] { h5::write_matrix(root, "m", m); }, "m"));
  const double t[8] = {0, 1, 2, 3, 4, 5, std::numeric_limits<double>::infinity(), 7};
  BOOST_TEST(refused([&] { h5::write_tensor3(root, "t", t, {2, 2, 2}); }, "t"));
  BOOST_TEST(refused([&] { h5::set_attr(root, "a", std::nan("")); }, "a"));
  BOOST_TEST(!h5::exists(root, "v"));
  BOOST_TEST(!h5::exists(root, "m"));
  BOOST_TEST(!h5::exists(root, "t"));
  v(3) = 0.0;
  BOOST_CHECK_NO_THROW(h5::write_vector(root, "v", v));  // finite values are written as before
  fs::remove(p);
}

BOOST_AUTO_TEST_CASE(same_content_gives_identical_bytes) {
  const fs::path a = temp_path("a.h5"), b = temp_path("b.h5");
  write_sample(a);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a timestamp would now differ
  write_sample(b);
  BOOST_TEST((slurp(a) == slurp(b)));
  fs::remove(a);
  fs::remove(b);
}

// Readers check the schema first: the right one passes, anything else is a clear error.
BOOST_AUTO_TEST_CASE(schema_is_checked_on_read) {
  const fs::path p = temp_path("schema.h5");
  const h5::Schema ours{"wvbi-test-format", 2};
  {
    auto lock = h5::lock();
    H5::H5File f = h5::create_file(p.string());
    h5::write_schema(f, ours);
  }
  auto lock = h5::lock();
  const H5::H5File f = h5::open_file(p.string());
  BOOST_CHECK_NO_THROW(h5::check_schema(f, p.string(), ours));
  auto message = [&](const h5::Schema& s) {
    try {
      h5::check_schema(f, p.string(), s);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string other = message({"wvbi-other-format", 2});
  BOOST_TEST_MESSAGE(other);
  BOOST_TEST(other.find("a wvbi-test-format file, expected wvbi-other-format") != std::string::npos);
  const std::string older = message({"wvbi-test-format", 3});
  BOOST_TEST_MESSAGE(older);
  BOOST_TEST(older.find("schema version 2, this wvbi reads version 3") != std::string::npos);
  fs::remove(p);
}

BOOST_AUTO_TEST_CASE(file_without_schema_is_refused) {
  const fs::path p = temp_path("noschema.h5");
  write_sample(p);
  auto lock = h5::lock();
  const H5::H5File f = h5::open_file(p.string());
  try {
    h5::check_schema(f, p.string(), {"wvbi-modal-basis", 1});
    BOOST_FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    BOOST_TEST_MESSAGE(e.what());
    BOOST_TEST(std::string(e.what()).find("not a wvbi-modal-basis file") != std::string::npos);
  }
  fs::remove(p);
}

BOOST_AUTO_TEST_CASE(missing_file_is_a_clear_error) {
  try {
    h5::open_file("/nonexistent/dir/x.h5");
    BOOST_FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find("/nonexistent/dir/x.h5") != std::string::npos);
  }
}

BOOST_AUTO_TEST_SUITE_END()
