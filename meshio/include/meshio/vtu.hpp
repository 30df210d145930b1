#pragma once
// A format-neutral writer of VTK XML files for ParaView and VTK: UnstructuredGrid (.vtu, file
// format version 1.0) with point data and field data, and ParaView's .pvd collection (a time
// series or a mode sequence). It knows nothing about bridges: modal/ and the response areas fill
// a `vtk::Grid` with their own data (docs/interop.md).
//
// Encodings: ASCII (numbers with 17 significant digits, so a read-back is exact) or appended raw
// binary (little-endian, UInt64 block headers; about 3x smaller and much faster for VTK to read).
// Every file is published atomically (meshio/atomic_file.hpp); a non-finite value is refused,
// naming the array, so nothing non-finite is written as a success.

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace wvbi::vtk {

// VTK cell type codes (vtkCellType.h) used by wvbi.
inline constexpr std::uint8_t kVertex = 1;          // one point (monitor nodes, lone masses)
inline constexpr std::uint8_t kLine = 3;            // 2-node beam (B31, B33)
inline constexpr std::uint8_t kQuadraticEdge = 21;  // 3-node beam (B32): end, end, middle

enum class Encoding { ascii, appended_raw };

// One array of point or field data: `components` values per tuple, tuples contiguous
// (values.size() = tuples * components).
struct Array {
  std::string name;
  int components = 1;
  std::vector<double> values;
  std::vector<std::string> component_names;  // optional, e.g. {"UX", "UY", "UZ"}
};
struct IntArray {
  std::string name;
  std::vector<std::int64_t> values;  // one component
};

struct Grid {
  std::vector<double> points;               // 3 per point (x, y, z), m
  std::vector<std::int64_t> connectivity;   // point indices (0-based) of every cell, in order
  std::vector<std::int64_t> offsets;        // end of each cell in `connectivity` (VTK's convention)
  std::vector<std::uint8_t> types;          // VTK cell type per cell
  std::vector<Array> point_data;            // tuples = number of points
  std::vector<IntArray> point_ids;          // tuples = number of points (e.g. "node_id")
  std::vector<Array> field_data;            // any number of tuples (e.g. frequencies)
  std::string active_vectors;               // point-data array ParaView picks for Warp By Vector

  std::size_t num_points() const { return points.size() / 3; }
  void add_cell(std::uint8_t type, std::initializer_list<std::int64_t> point_indices);
};

// The file's text. Throws std::invalid_argument naming the array if a value is not finite or a
// size does not match.
std::string format_vtu(const Grid& grid, Encoding encoding);
void write_vtu(const std::filesystem::path& path, const Grid& grid, Encoding encoding);

// One entry of a .pvd collection: `file` relative to the .pvd's directory.
struct PvdEntry {
  double timestep = 0;
  std::string file;
};
std::string format_pvd(const std::vector<PvdEntry>& entries);
void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries);

// "mode_007.vtu"-style names: `index` zero-padded to the digits of `count` (at least 3).
std::string numbered_name(const std::string& stem, std::size_t index, std::size_t count,
                          const std::string& extension);

}  // namespace wvbi::vtk
