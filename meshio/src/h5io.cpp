#include "meshio/h5io.hpp"

#include <fmt/format.h>

#include "meshio/atomic_file.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace wvbi::h5 {

std::recursive_mutex& library_mutex() {
  static std::recursive_mutex m;
  return m;
}

namespace {
// The C++ API throws H5::Exception, which carries little context; callers get the path instead.
template <class F>
auto guarded(const std::string& what, F&& f) {
  try {
    return f();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("HDF5: {}: {}", what, e.getDetailMsg()));
  }
}

struct SilenceHdf5 {
  SilenceHdf5() { H5::Exception::dontPrint(); }
};
const SilenceHdf5 silence_hdf5_stack_traces;

// Object modification times would make two runs with the same inputs differ in bytes; the
// pipeline promises bit-identical outputs, so every object is created without them.
H5::Group create_untimed_group(H5::Group& parent, const std::string& name) {
  const hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(gcpl, false);
  const hid_t id = H5Gcreate2(parent.getId(), name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  if (id < 0) throw std::runtime_error("HDF5: cannot create group '" + name + "'");
  H5::Group g(id);
  H5Gclose(id);  // H5::Group(id) took its own reference
  return g;
}

H5::DSetCreatPropList untimed_dataset() {
  H5::DSetCreatPropList plist;
  H5Pset_obj_track_times(plist.getId(), false);
  return plist;
}
}  // namespace

H5::H5File create_file(const std::string& path) {
  return guarded("cannot create '" + path + "'", [&] { return H5::H5File(path, H5F_ACC_TRUNC); });
}

namespace {
// File-image callbacks of the core driver (H5Pset_file_image_callbacks): the buffer is plain
// malloc/realloc memory whose address and size OutputFile::Image tracks; at the driver's close
// it is kept (not freed) for commit() to write. udata is the Image itself, shared, never copied.
void* image_malloc(std::size_t size, H5FD_file_image_op_t, void* udata) {
  auto* image = static_cast<OutputFile::Image*>(udata);
  void* p = std::malloc(size);
  if (p) image->data = p, image->size = size;  // the driver allocates its buffer once, at open
  return p;
}
void* image_memcpy(void* dest, const void* src, std::size_t size, H5FD_file_image_op_t, void*) {
  return std::memcpy(dest, src, size);
}
void* image_realloc(void* ptr, std::size_t size, H5FD_file_image_op_t, void* udata) {
  auto* image = static_cast<OutputFile::Image*>(udata);
  void* p = std::realloc(ptr, size);
  if (p && (ptr == image->data || ptr == nullptr)) image->data = p, image->size = size;
  return p;
}
herr_t image_free(void* ptr, H5FD_file_image_op_t op, void* udata) {
  auto* image = static_cast<OutputFile::Image*>(udata);
  if (ptr == image->data && op == H5FD_FILE_IMAGE_OP_FILE_CLOSE) {
    image->driver_closed = true;
    if (!image->orphaned) return 0;  // kept: ~OutputFile frees it
    std::free(ptr);  // the OutputFile is gone and left this to the driver's close
    delete image;
    return 0;
  }
  if (ptr == image->data) image->data = nullptr, image->size = 0;
  std::free(ptr);
  return 0;
}
void* image_udata_copy(void* udata) { return udata; }
herr_t image_udata_free(void*) { return 0; }
}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)), image_(std::make_unique<Image>()) {
  file_ = guarded("cannot create '" + path_ + "'", [&] {
    H5::FileAccPropList fapl;
    if (H5Pset_fapl_core(fapl.getId(), std::size_t{1} << 20, /*backing_store=*/0) < 0)
      throw std::runtime_error("HDF5: cannot set the in-memory driver for '" + path_ + "'");
    H5FD_file_image_callbacks_t callbacks{image_malloc,     image_memcpy,     image_realloc, image_free,
                                          image_udata_copy, image_udata_free, image_.get()};
    if (H5Pset_file_image_callbacks(fapl.getId(), &callbacks) < 0)
      throw std::runtime_error("HDF5: cannot set the in-memory image callbacks for '" + path_ + "'");
    // commit() closes the file for real, open groups and datasets included (their C++ handles
    // then hold invalid ids, which their destructors skip): the buffer then holds the closed
    // file, superblock flags cleared, and nothing writes to it afterwards.
    if (H5Pset_fclose_degree(fapl.getId(), H5F_CLOSE_STRONG) < 0)
      throw std::runtime_error("HDF5: cannot set the close degree for '" + path_ + "'");
    return H5::H5File(path_, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, fapl);
  });
}

OutputFile::~OutputFile() {
  const auto held = lock();
  try {
    file_.close();  // the last open object closes the file; then the driver is done with its buffer
  } catch (...) {
  }
  if (image_->driver_closed) {
    std::free(image_->data);
  } else {
    image_->orphaned = true;  // an object of the file outlives us: its close frees the buffer
    image_.release();
  }
}

void OutputFile::commit() {
  std::size_t size = 0;
  guarded("cannot write '" + path_ + "'", [&] {
    file_.flush(H5F_SCOPE_GLOBAL);
    const ssize_t n = H5Fget_file_image(file_.getId(), nullptr, 0);  // its size only, no copy
    if (n < 0) throw std::runtime_error("HDF5: cannot get the file image of '" + path_ + "'");
    size = static_cast<std::size_t>(n);
    file_.close();
    return 0;
  });
  if (!image_->data || image_->size < size)
    throw std::runtime_error(fmt::format("HDF5: the in-memory image of '{}' holds {} bytes, its file needs {}",
                                         path_, image_->data ? image_->size : 0, size));
  if (!image_->driver_closed)
    throw std::runtime_error(fmt::format("HDF5: '{}' did not close (its in-memory image is incomplete)", path_));
  write_file_atomically(path_, std::string_view(static_cast<const char*>(image_->data), size));
}

H5::H5File open_file(const std::string& path) {
  return guarded("cannot open '" + path + "'", [&] { return H5::H5File(path, H5F_ACC_RDONLY); });
}

bool exists(const H5::Group& parent, const std::string& path) {
  std::string partial;
  std::size_t pos = 0;
  while (pos <= path.size()) {
    const std::size_t next = path.find('/', pos);
    partial += (partial.empty() ? "" : "/") + path.substr(pos, next - pos);
    if (!H5Lexists(parent.getId(), partial.c_str(), H5P_DEFAULT)) return false;
    if (next == std::string::npos) break;
    pos = next + 1;
  }
  return true;
}

H5::Group ensure_group(H5::Group& parent, const std::string& path) {
  return guarded("group '" + path + "'", [&] {
    H5::Group g = parent;
    std::size_t pos = 0;
    while (pos < path.size()) {
      const std::size_t next = path.find('/', pos);
      const std::string part = path.substr(pos, next - pos);
      if (!part.empty()) {
        g = H5Lexists(g.getId(), part.c_str(), H5P_DEFAULT) ? g.openGroup(part)
                                                             : create_untimed_group(g, part);
      }
      if (next == std::string::npos) break;
      pos = next + 1;
    }
    return g;
  });
}

void set_attr(H5::H5Object& obj, const std::string& name, const AttrValue& value) {
  guarded("attribute '" + name + "'", [&] {
    if (obj.attrExists(name)) obj.removeAttr(name);
    H5::DataSpace scalar(H5S_SCALAR);
    if (const auto* d = std::get_if<double>(&value)) {
      if (!std::isfinite(*d))
        throw std::runtime_error(fmt::format("refusing to write the non-finite value {} into "
                                             "attribute '{}'", *d, name));
      obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, scalar)
          .write(H5::PredType::NATIVE_DOUBLE, d);
    } else if (const auto* i = std::get_if<std::int64_t>(&value)) {
      obj.createAttribute(name, H5::PredType::NATIVE_INT64, scalar)
          .write(H5::PredType::NATIVE_INT64, i);
    } else {
      const auto& s = std::get<std::string>(value);
      H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
      type.setCset(H5T_CSET_UTF8);
      obj.createAttribute(name, type, scalar).write(type, s);
    }
    return 0;
  });
}

void set_attrs(H5::H5Object& obj, const Attrs& attrs) {
  for (const auto& [k, v] : attrs) set_attr(obj, k, v);
}

bool has_attr(const H5::H5Object& obj, const std::string& name) { return obj.attrExists(name); }

double attr_double(const H5::H5Object& obj, const std::string& name) {
  return guarded("attribute '" + name + "'", [&] {
    double v = 0;
    obj.openAttribute(name).read(H5::PredType::NATIVE_DOUBLE, &v);
    return v;
  });
}

std::int64_t attr_int(const H5::H5Object& obj, const std::string& name) {
  return guarded("attribute '" + name + "'", [&] {
    std::int64_t v = 0;
    obj.openAttribute(name).read(H5::PredType::NATIVE_INT64, &v);
    return v;
  });
}

std::string attr_string(const H5::H5Object& obj, const std::string& name) {
  return guarded("attribute '" + name + "'", [&] {
    H5::Attribute a = obj.openAttribute(name);
    std::string s;
    a.read(a.getStrType(), s);
    return s;
  });
}

// Nothing non-finite is written as a result (the brief's rule, enforced here for every dataset
// and attribute of every format, not per writer): a NaN or an infinity in an output means the
// computation failed, and the task must fail instead of publishing it.
static void require_finite(const double* data, std::size_t n, const H5::Group& g,
                           const std::string& name) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(data[i]))
      throw std::runtime_error(fmt::format(
          "refusing to write the non-finite value {} at index {} of {} values into dataset '{}' "
          "of {}: the computation that produced it failed", data[i], i, n, name,
          g.getFileName()));
}

static void write_dataset(H5::Group& g, const std::string& name, const H5::PredType& type,
                          const void* data, std::vector<hsize_t> dims, const std::string& units,
                          const Attrs& attrs) {
  guarded("dataset '" + name + "'", [&] {
    if (H5Lexists(g.getId(), name.c_str(), H5P_DEFAULT)) g.unlink(name);
    H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
    H5::DataSet ds = g.createDataSet(name, type, space, untimed_dataset());
    hsize_t count = dims.empty() ? 0 : 1;
    for (hsize_t d : dims) count *= d;
    if (count > 0) ds.write(data, type);
    if (!units.empty()) set_attr(ds, "units", units);
    set_attrs(ds, attrs);
    return 0;
  });
}

void write_vector(H5::Group& g, const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& v,
                  const std::string& units, const Attrs& attrs) {
  const Eigen::VectorXd copy = v;  // contiguous
  require_finite(copy.data(), static_cast<std::size_t>(copy.size()), g, name);
  write_dataset(g, name, H5::PredType::NATIVE_DOUBLE, copy.data(),
                {static_cast<hsize_t>(copy.size())}, units, attrs);
}

void write_ints(H5::Group& g, const std::string& name, const std::vector<std::int64_t>& v,
                const Attrs& attrs) {
  write_dataset(g, name, H5::PredType::NATIVE_INT64, v.data(), {v.size()}, "", attrs);
}

void write_matrix(H5::Group& g, const std::string& name, const RowMatrix& m,
                  const std::string& units, const Attrs& attrs) {
  require_finite(m.data(), static_cast<std::size_t>(m.size()), g, name);
  write_dataset(g, name, H5::PredType::NATIVE_DOUBLE, m.data(),
                {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())}, units, attrs);
}

void write_tensor3(H5::Group& g, const std::string& name, const double* data,
                   const std::array<std::size_t, 3>& dims, const std::string& units,
                   const Attrs& attrs) {
  require_finite(data, dims[0] * dims[1] * dims[2], g, name);
  write_dataset(g, name, H5::PredType::NATIVE_DOUBLE, data,
                {static_cast<hsize_t>(dims[0]), static_cast<hsize_t>(dims[1]),
                 static_cast<hsize_t>(dims[2])},
                units, attrs);
}

void write_strings(H5::Group& g, const std::string& name, const std::vector<std::string>& v) {
  guarded("dataset '" + name + "'", [&] {
    if (H5Lexists(g.getId(), name.c_str(), H5P_DEFAULT)) g.unlink(name);
    H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
    type.setCset(H5T_CSET_UTF8);
    hsize_t dims[1] = {v.size()};
    H5::DataSpace space(1, dims);
    H5::DataSet ds = g.createDataSet(name, type, space, untimed_dataset());
    std::vector<const char*> ptrs;
    for (const auto& s : v) ptrs.push_back(s.c_str());
    if (!v.empty()) ds.write(ptrs.data(), type);
    return 0;
  });
}

static std::vector<hsize_t> dims_of(const H5::DataSet& ds) {
  H5::DataSpace space = ds.getSpace();
  std::vector<hsize_t> dims(static_cast<std::size_t>(space.getSimpleExtentNdims()));
  space.getSimpleExtentDims(dims.data());
  return dims;
}

Eigen::VectorXd read_vector(const H5::Group& g, const std::string& name) {
  return guarded("dataset '" + name + "'", [&] {
    H5::DataSet ds = g.openDataSet(name);
    const auto dims = dims_of(ds);
    hsize_t n = 1;
    for (auto d : dims) n *= d;
    Eigen::VectorXd v(static_cast<Eigen::Index>(n));
    if (n > 0) ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    return v;
  });
}

std::vector<std::int64_t> read_ints(const H5::Group& g, const std::string& name) {
  return guarded("dataset '" + name + "'", [&] {
    H5::DataSet ds = g.openDataSet(name);
    const auto dims = dims_of(ds);
    hsize_t n = 1;
    for (auto d : dims) n *= d;
    std::vector<std::int64_t> v(n);
    if (n > 0) ds.read(v.data(), H5::PredType::NATIVE_INT64);
    return v;
  });
}

RowMatrix read_matrix(const H5::Group& g, const std::string& name) {
  return guarded("dataset '" + name + "'", [&] {
    H5::DataSet ds = g.openDataSet(name);
    const auto dims = dims_of(ds);
    if (dims.size() != 2)
      throw std::runtime_error(fmt::format("dataset '{}' has rank {}, expected 2", name, dims.size()));
    RowMatrix m(static_cast<Eigen::Index>(dims[0]), static_cast<Eigen::Index>(dims[1]));
    if (m.size() > 0) ds.read(m.data(), H5::PredType::NATIVE_DOUBLE);
    return m;
  });
}

std::vector<std::string> read_strings(const H5::Group& g, const std::string& name) {
  return guarded("dataset '" + name + "'", [&] {
    H5::DataSet ds = g.openDataSet(name);
    const auto dims = dims_of(ds);
    const hsize_t n = dims.empty() ? 0 : dims[0];
    std::vector<char*> ptrs(n, nullptr);
    // Memory type with the file's character set: HDF5 refuses to convert UTF-8 to ASCII.
    H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
    type.setCset(ds.getStrType().getCset());
    if (n > 0) ds.read(ptrs.data(), type);
    std::vector<std::string> out;
    out.reserve(n);
    for (char* p : ptrs) out.emplace_back(p ? p : "");
    if (n > 0) {
      H5::DataSpace space = ds.getSpace();
      H5Dvlen_reclaim(type.getId(), space.getId(), H5P_DEFAULT, ptrs.data());
    }
    return out;
  });
}

std::vector<double> read_tensor3(const H5::Group& g, const std::string& name,
                                 std::array<std::size_t, 3>& dims) {
  return guarded("dataset '" + name + "'", [&] {
    H5::DataSet ds = g.openDataSet(name);
    const auto d = dims_of(ds);
    if (d.size() != 3)
      throw std::runtime_error(fmt::format("dataset '{}' has rank {}, expected 3", name, d.size()));
    for (std::size_t k = 0; k < 3; ++k) dims[k] = static_cast<std::size_t>(d[k]);
    std::vector<double> v(dims[0] * dims[1] * dims[2]);
    if (!v.empty()) ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    return v;
  });
}

void write_provenance(H5::H5File& f, const Provenance& p) {
  H5::Group root = f.openGroup("/");
  set_attr(root, "tool", std::string("wvbi"));
  set_attr(root, "tool_version", p.tool_version);
  set_attr(root, "git_revision", p.git_revision);
  set_attrs(root, p.extra);
}

void write_schema(H5::H5File& f, const Schema& s) {
  H5::Group root = f.openGroup("/");
  set_attr(root, "schema", s.name);
  set_attr(root, "schema_version", s.version);
}

void check_schema(const H5::H5File& f, const std::string& path, const Schema& s) {
  const H5::Group root = f.openGroup("/");
  if (!has_attr(root, "schema"))
    throw std::runtime_error(fmt::format(
        "{}: not a {} file (no 'schema' attribute; files written before wvbi recorded schemas "
        "must be written again)",
        path, s.name));
  const std::string name = attr_string(root, "schema");
  if (name != s.name)
    throw std::runtime_error(fmt::format("{}: a {} file, expected {}", path, name, s.name));
  const std::int64_t version = has_attr(root, "schema_version") ? attr_int(root, "schema_version") : 0;
  if (version != s.version)
    throw std::runtime_error(fmt::format(
        "{}: {} schema version {}, this wvbi reads version {} (write the file again with this "
        "wvbi)",
        path, s.name, version, s.version));
}

}  // namespace wvbi::h5
