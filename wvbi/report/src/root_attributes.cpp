#include "wvbi/report/root_attributes.hpp"

#include <H5Cpp.h>
#include <fmt/format.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "meshio/h5io.hpp"

namespace wvbi::report {

namespace {

std::string value_text(H5::Attribute& a) {
  const H5::DataSpace space = a.getSpace();
  const hssize_t n = space.getSimpleExtentNpoints();
  if (space.getSimpleExtentType() != H5S_SCALAR && n != 1) return fmt::format("(array of {})", n);
  switch (a.getTypeClass()) {
    case H5T_FLOAT: {
      double v = 0;
      a.read(H5::PredType::NATIVE_DOUBLE, &v);
      return fmt::format("{}", v);  // shortest text that reads back to the same double
    }
    case H5T_INTEGER: {
      std::int64_t v = 0;
      a.read(H5::PredType::NATIVE_INT64, &v);
      return fmt::format("{}", v);
    }
    case H5T_STRING: {
      std::string s;
      a.read(a.getStrType(), s);
      return s;
    }
    default:
      return "(not a number or text)";
  }
}

}  // namespace

std::map<std::string, std::string> read_root_attributes(const std::string& path) {
  const auto guard = h5::lock();
  try {
    H5::H5File f = h5::open_file(path);
    std::map<std::string, std::string> out;
    const int n = f.getNumAttrs();
    for (int i = 0; i < n; ++i) {
      H5::Attribute a = f.openAttribute(static_cast<unsigned>(i));
      out[a.getName()] = value_text(a);
    }
    return out;
  } catch (const H5::Exception& e) {
    throw std::runtime_error(fmt::format("{}: cannot read its root attributes: {}", path, e.getDetailMsg()));
  }
}

}  // namespace wvbi::report
