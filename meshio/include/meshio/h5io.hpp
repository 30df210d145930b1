#pragma once
// Small HDF5 helpers over the HDF5 C++ API: Eigen vectors/matrices in and out, with attributes.
// Matrices are stored row-major with shape (rows, cols), so h5py sees exactly the Eigen shape.
// Every file written by wvbi carries provenance attributes on its root group (write_provenance).

#include <H5Cpp.h>

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

namespace wvbi::h5 {

// Debian's serial HDF5 is not thread-safe, and the pipeline's local executor runs tasks as
// threads of one process. Every HDF5 call, object destructors included, must therefore hold
// this one process-wide lock: take `auto lock = h5::lock();` before the first HDF5 object of a
// scope so that it outlives them. Recursive, so the helpers below can take it too.
std::recursive_mutex& library_mutex();
[[nodiscard]] inline std::unique_lock<std::recursive_mutex> lock() {
  return std::unique_lock<std::recursive_mutex>(library_mutex());
}

using AttrValue = std::variant<double, std::int64_t, std::string>;
using Attrs = std::map<std::string, AttrValue>;

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using IntVector = Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1>;

// Creates (truncating) a file; errors become std::runtime_error with the path.
// For tests and scratch files only: HDF5 reports some write errors only from destructors, and a
// file whose close failed crashes the library at exit. Outputs use OutputFile.
H5::H5File create_file(const std::string& path);

// An output HDF5 file built in memory (core driver, no backing store) and published by
// commit() through meshio/atomic_file.hpp: every byte reaches the disk through checked writes,
// then fsync and one rename. A full disk gives a clean error naming the file, never a partial or
// corrupt file, and the previous file at `path` stays whole. Not committed: nothing is written.
// The driver's buffer is allocated through file-image callbacks and kept when the file closes,
// so commit() writes it in place: no second copy of the image (133 MB for 100 modes of a
// 166,000-DOF deck) is ever made.
class OutputFile {
 public:
  explicit OutputFile(std::string path);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();
  H5::H5File& file() { return file_; }
  void commit();  // flush, close, write the driver's buffer atomically; throws naming the file
  struct Image {  // the core driver's buffer, owned through the callbacks
    void* data = nullptr;
    std::size_t size = 0;
    bool driver_closed = false;  // the driver has let go of `data`
    bool orphaned = false;       // the OutputFile is gone: the driver's close frees all
  };
 private:
  std::string path_;
  std::unique_ptr<Image> image_;  // declared before file_: outlives the driver that fills it
  H5::H5File file_;
};
H5::H5File open_file(const std::string& path);  // read-only

// Opens the group at `path` ("a/b/c"), creating missing parents.
H5::Group ensure_group(H5::Group& parent, const std::string& path);
bool exists(const H5::Group& parent, const std::string& path);

void set_attr(H5::H5Object& obj, const std::string& name, const AttrValue& value);
void set_attrs(H5::H5Object& obj, const Attrs& attrs);
double attr_double(const H5::H5Object& obj, const std::string& name);
std::int64_t attr_int(const H5::H5Object& obj, const std::string& name);
std::string attr_string(const H5::H5Object& obj, const std::string& name);
bool has_attr(const H5::H5Object& obj, const std::string& name);

// Datasets. `units` (if non-empty) is stored as the attribute "units".
void write_vector(H5::Group& g, const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& v,
                  const std::string& units = "", const Attrs& attrs = {});
void write_ints(H5::Group& g, const std::string& name, const std::vector<std::int64_t>& v,
                const Attrs& attrs = {});
void write_matrix(H5::Group& g, const std::string& name, const RowMatrix& m,
                  const std::string& units = "", const Attrs& attrs = {});
void write_strings(H5::Group& g, const std::string& name, const std::vector<std::string>& v);

// Rank-3 dataset of shape dims = (d0, d1, d2), `data` in C order (last index fastest), e.g.
// mode shapes (modes, nodes, 6). Same untimed creation as every other dataset.
void write_tensor3(H5::Group& g, const std::string& name, const double* data,
                   const std::array<std::size_t, 3>& dims, const std::string& units = "",
                   const Attrs& attrs = {});

Eigen::VectorXd read_vector(const H5::Group& g, const std::string& name);
std::vector<std::int64_t> read_ints(const H5::Group& g, const std::string& name);
RowMatrix read_matrix(const H5::Group& g, const std::string& name);
std::vector<std::string> read_strings(const H5::Group& g, const std::string& name);
// Reads a rank-3 dataset (throws if the rank differs); its shape goes to `dims`, data C order.
std::vector<double> read_tensor3(const H5::Group& g, const std::string& name,
                                 std::array<std::size_t, 3>& dims);

// Root attributes: tool = "wvbi", tool_version, git_revision, plus `extra` (the parameters).
// No timestamps anywhere: identical inputs give identical bytes (the pipeline relies on it).
struct Provenance {
  std::string tool_version;
  std::string git_revision;
  Attrs extra;
};
void write_provenance(H5::H5File& f, const Provenance& p);

// Every HDF5 format wvbi writes names itself and its layout version in the root attributes
// `schema` (e.g. "wvbi-modal-basis") and `schema_version`. Each format has one writer and one
// reader, in the library of the stage that produces it (docs/architecture.md); the reader checks
// the schema first, so a wrong or outdated file is refused with a clear message instead of being
// misread. Bump the version whenever a dataset is renamed, reshaped or changes meaning.
struct Schema {
  std::string name;
  std::int64_t version = 1;
};
void write_schema(H5::H5File& f, const Schema& s);
// Throws std::runtime_error naming `path` unless the file has exactly schema `s`.
void check_schema(const H5::H5File& f, const std::string& path, const Schema& s);

}  // namespace wvbi::h5
