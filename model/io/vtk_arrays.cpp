#include "vtk_arrays.h"

#include <bit>
#include <cstring>
#include <map>

#include "../input_error.h"

namespace tc {

VtkScalarType vtkScalarType(const std::string& name, const std::string& context) {
  static const std::map<std::string, VtkScalarType> types = {
      {"Int8", {1, false, true}},      {"UInt8", {1, false, false}},     {"Int16", {2, false, true}},
      {"UInt16", {2, false, false}},   {"Int32", {4, false, true}},      {"UInt32", {4, false, false}},
      {"Int64", {8, false, true}},     {"UInt64", {8, false, false}},    {"Float32", {4, true, true}},
      {"Float64", {8, true, true}},    {"char", {1, false, true}},       {"signed_char", {1, false, true}},
      {"unsigned_char", {1, false, false}}, {"short", {2, false, true}}, {"unsigned_short", {2, false, false}},
      {"int", {4, false, true}},       {"unsigned_int", {4, false, false}}, {"long", {8, false, true}},
      {"unsigned_long", {8, false, false}}, {"vtktypeint64", {8, false, true}}, {"vtktypeuint64", {8, false, false}},
      {"vtkIdType", {8, false, true}}, {"float", {4, true, true}},        {"double", {8, true, true}}};
  const auto it = types.find(name);
  if (it == types.end()) throw InputError(context + ": type '" + name.substr(0, 40) + "' is not supported");
  return it->second;
}

namespace {

template <typename T>
void convert(const std::uint8_t* bytes, std::size_t count, bool swap, std::vector<double>& out) {
  unsigned char tmp[sizeof(T)];
  for (std::size_t i = 0; i < count; ++i) {
    std::memcpy(tmp, bytes + i * sizeof(T), sizeof(T));
    if (swap)
      for (std::size_t a = 0, b = sizeof(T) - 1; a < b; ++a, --b) std::swap(tmp[a], tmp[b]);
    T v;
    std::memcpy(&v, tmp, sizeof(T));
    out.push_back(static_cast<double>(v));
  }
}

}  // namespace

void appendAsDoubles(const std::uint8_t* bytes, std::size_t count, VtkScalarType t, bool bigEndian,
                     std::vector<double>& out) {
  out.reserve(out.size() + count);
  const bool swap = bigEndian != (std::endian::native == std::endian::big);
  if (t.isFloat) {
    if (t.bytes == 4) convert<float>(bytes, count, swap, out);
    else convert<double>(bytes, count, swap, out);
    return;
  }
  switch (t.bytes) {
    case 1: t.isSigned ? convert<std::int8_t>(bytes, count, swap, out) : convert<std::uint8_t>(bytes, count, swap, out); break;
    case 2: t.isSigned ? convert<std::int16_t>(bytes, count, swap, out) : convert<std::uint16_t>(bytes, count, swap, out); break;
    case 4: t.isSigned ? convert<std::int32_t>(bytes, count, swap, out) : convert<std::uint32_t>(bytes, count, swap, out); break;
    default: t.isSigned ? convert<std::int64_t>(bytes, count, swap, out) : convert<std::uint64_t>(bytes, count, swap, out); break;
  }
}

}  // namespace tc
