#pragma once
// Decoding VTK data arrays (legacy and XML) into doubles, with type names as VTK writes them.
#include <cstdint>
#include <string>
#include <vector>

namespace tc {

struct VtkScalarType {
  std::size_t bytes = 0;
  bool isFloat = false;
  bool isSigned = false;
};

// XML names (Float32, Int64, ...) and legacy names (float, unsigned_char, vtktypeint64, ...);
// throws InputError "<context>: type 'x' is not supported".
VtkScalarType vtkScalarType(const std::string& name, const std::string& context);

// Converts `count` elements of `type` at `bytes` into doubles; bigEndian as the file says.
void appendAsDoubles(const std::uint8_t* bytes, std::size_t count, VtkScalarType type, bool bigEndian,
                     std::vector<double>& out);

}  // namespace tc
