#include "meshio/vtu.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <iterator>
#include <type_traits>
#include <stdexcept>

#include "meshio/atomic_file.hpp"
#include "meshio/markup_escape.hpp"

namespace wvbi::vtk {

static_assert(std::endian::native == std::endian::little,
              "the appended-raw VTU writer declares byte_order=\"LittleEndian\"");

void Grid::add_cell(std::uint8_t type, std::initializer_list<std::int64_t> point_indices) {
  connectivity.insert(connectivity.end(), point_indices.begin(), point_indices.end());
  offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  types.push_back(type);
}

namespace {

void check_finite(const std::vector<double>& v, const std::string& what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw std::invalid_argument(
          fmt::format("VTU: {} has a non-finite value ({}) at index {}", what, v[i], i));
}

// Builds the XML and, for the appended encoding, the raw blocks in the order of the arrays.
class VtuBuilder {
 public:
  explicit VtuBuilder(Encoding e) : enc_(e) {}

  template <class T>
  void array(const char* type, const std::string& name, int components, const std::vector<T>& v,
             const std::string& extra_attrs = "") {
    xml_ += fmt::format("        <DataArray type=\"{}\" Name=\"{}\"", type, escape_markup(name));
    if (components > 1) xml_ += fmt::format(" NumberOfComponents=\"{}\"", components);
    xml_ += extra_attrs;
    if (enc_ == Encoding::ascii) {
      xml_ += " format=\"ascii\">\n";
      std::string line = "         ";
      for (std::size_t i = 0; i < v.size(); ++i) {
        if constexpr (std::is_floating_point_v<T>)
          fmt::format_to(std::back_inserter(line), " {:.17g}", v[i]);
        else
          fmt::format_to(std::back_inserter(line), " {}", static_cast<long long>(v[i]));
        if ((i + 1) % 6 == 0 || i + 1 == v.size()) {
          xml_ += line;
          xml_ += '\n';
          line = "         ";
        }
      }
      xml_ += "        </DataArray>\n";
    } else {
      xml_ += fmt::format(" format=\"appended\" offset=\"{}\"/>\n", raw_.size());
      const std::uint64_t bytes = v.size() * sizeof(T);
      append_bytes(&bytes, sizeof bytes);
      if (bytes != 0) append_bytes(v.data(), bytes);
    }
  }
  void text(const std::string& s) { xml_ += s; }

  std::string finish() {
    if (enc_ == Encoding::appended_raw) {
      xml_ += "  <AppendedData encoding=\"raw\">\n   _";
      xml_.append(raw_);
      xml_ += "\n  </AppendedData>\n";
    }
    xml_ += "</VTKFile>\n";
    return std::move(xml_);
  }

 private:
  void append_bytes(const void* p, std::size_t n) {
    raw_.append(static_cast<const char*>(p), n);
  }
  Encoding enc_;
  std::string xml_, raw_;
};

std::string components_attrs(const Array& a) {
  std::string s;
  for (std::size_t c = 0; c < a.component_names.size(); ++c)
    s += fmt::format(" ComponentName{}=\"{}\"", c, escape_markup(a.component_names[c]));
  return s;
}

}  // namespace

std::string format_vtu(const Grid& g, Encoding encoding) {
  if (g.points.size() % 3 != 0)
    throw std::invalid_argument("VTU: the point coordinates are not a multiple of 3");
  const std::size_t np = g.num_points(), nc = g.types.size();
  if (g.offsets.size() != nc)
    throw std::invalid_argument(fmt::format("VTU: {} cell types but {} offsets", nc, g.offsets.size()));
  if (!g.offsets.empty() && static_cast<std::size_t>(g.offsets.back()) != g.connectivity.size())
    throw std::invalid_argument("VTU: the last cell offset is not the connectivity size");
  for (std::int64_t p : g.connectivity)
    if (p < 0 || static_cast<std::size_t>(p) >= np)
      throw std::invalid_argument(fmt::format("VTU: cell point index {} outside [0, {})", p, np));
  check_finite(g.points, "Points");
  for (const Array& a : g.point_data) {
    if (a.components < 1 || a.values.size() != np * static_cast<std::size_t>(a.components))
      throw std::invalid_argument(fmt::format(
          "VTU: point-data array '{}' has {} values, not {} points x {} components", a.name,
          a.values.size(), np, a.components));
    check_finite(a.values, "point-data array '" + a.name + "'");
  }
  for (const IntArray& a : g.point_ids)
    if (a.values.size() != np)
      throw std::invalid_argument(fmt::format("VTU: point-data array '{}' has {} values, not {}",
                                              a.name, a.values.size(), np));
  for (const Array& a : g.field_data) {
    if (a.components < 1 || a.values.size() % static_cast<std::size_t>(a.components) != 0)
      throw std::invalid_argument(fmt::format("VTU: field-data array '{}' is not whole tuples", a.name));
    check_finite(a.values, "field-data array '" + a.name + "'");
  }

  VtuBuilder b(encoding);
  b.text(fmt::format("<?xml version=\"1.0\"?>\n<!-- written by wvbi (docs/interop.md) -->\n"
                     "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                     "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
                     "  <UnstructuredGrid>\n"));
  if (!g.field_data.empty()) {
    b.text("    <FieldData>\n");
    for (const Array& a : g.field_data)
      b.array("Float64", a.name, a.components, a.values,
              fmt::format(" NumberOfTuples=\"{}\"", a.values.size() / static_cast<std::size_t>(a.components)) +
                  components_attrs(a));
    b.text("    </FieldData>\n");
  }
  b.text(fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", np, nc));
  b.text(g.active_vectors.empty()
             ? std::string("      <PointData>\n")
             : fmt::format("      <PointData Vectors=\"{}\">\n", escape_markup(g.active_vectors)));
  for (const Array& a : g.point_data)
    b.array("Float64", a.name, a.components, a.values, components_attrs(a));
  for (const IntArray& a : g.point_ids) b.array("Int64", a.name, 1, a.values);
  b.text("      </PointData>\n      <Points>\n");
  b.array("Float64", "Points", 3, g.points);
  b.text("      </Points>\n      <Cells>\n");
  b.array("Int64", "connectivity", 1, g.connectivity);
  b.array("Int64", "offsets", 1, g.offsets);
  b.array("UInt8", "types", 1, g.types);
  b.text("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n");
  return b.finish();
}

void write_vtu(const std::filesystem::path& path, const Grid& grid, Encoding encoding) {
  write_file_atomically(path, format_vtu(grid, encoding), /*durable=*/false);
}

std::string format_pvd(const std::vector<PvdEntry>& entries) {
  std::string s =
      "<?xml version=\"1.0\"?>\n<!-- written by wvbi (docs/interop.md) -->\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    if (!std::isfinite(e.timestep))
      throw std::invalid_argument("PVD: a non-finite timestep for " + e.file);
    s += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                     e.timestep, escape_markup(e.file));
  }
  s += "  </Collection>\n</VTKFile>\n";
  return s;
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  write_file_atomically(path, format_pvd(entries), /*durable=*/false);
}

std::string numbered_name(const std::string& stem, std::size_t index, std::size_t count,
                          const std::string& extension) {
  int digits = 3;
  for (std::size_t c = count; c >= 1000; c /= 10) ++digits;
  return fmt::format("{}_{:0{}}{}", stem, index, digits, extension);
}

}  // namespace wvbi::vtk
