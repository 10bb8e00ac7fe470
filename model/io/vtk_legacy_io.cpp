// Legacy VTK (.vtk), ASCII or BINARY (big-endian): POLYDATA polylines with a radius point array
// become a tree (lines that start at a point of an earlier line are its children);
// STRUCTURED_POINTS scalars become a volume (VECTORS kept as its vector field).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "../centerline_tree_builder.h"
#include "../input_error.h"
#include "file_access.h"
#include "text_parsing.h"
#include "tree_io.h"
#include "vtk_arrays.h"

namespace tc {

namespace {

class VtkCursor {
 public:
  VtkCursor(const std::string& bytes, const std::string& name) : b_(bytes), name_(name) {}
  bool atEnd() {
    skipSpace();
    return pos_ >= b_.size();
  }
  std::string where() const { return name_ + ": byte " + std::to_string(pos_); }
  std::string_view line() {
    const std::size_t end = std::min(b_.find('\n', pos_), b_.size());
    const std::string_view l(b_.data() + pos_, end - pos_);
    pos_ = std::min(end + 1, b_.size());
    return trim(l);
  }
  std::string_view word() {
    skipSpace();
    const std::size_t start = pos_;
    while (pos_ < b_.size() && !std::isspace(static_cast<unsigned char>(b_[pos_]))) ++pos_;
    return std::string_view(b_).substr(start, pos_ - start);
  }
  std::string_view requireWord(const std::string& what) {
    const auto w = word();
    if (w.empty()) throw InputError(where() + ": file ends where " + what + " was expected");
    return w;
  }
  std::int64_t integer(const std::string& what) { return parseInteger(requireWord(what), where() + ": " + what); }
  std::uint64_t count(const std::string& what) {
    const std::int64_t n = integer(what);
    if (n < 0) throw InputError(where() + ": " + what + ": " + std::to_string(n) + ", expected >= 0");
    return static_cast<std::uint64_t>(n);
  }
  // `n` values of `type`, ASCII or big-endian binary.
  std::vector<double> values(std::uint64_t n, const std::string& typeName, bool binary, const std::string& what) {
    const VtkScalarType t = vtkScalarType(typeName, where() + ": " + what);
    std::vector<double> out;
    if (binary) {
      // Binary data begin after the newline that ends the header line.
      if (pos_ < b_.size() && b_[pos_] == '\r') ++pos_;
      if (pos_ < b_.size() && b_[pos_] == '\n') ++pos_;
      const std::uint64_t bytes = n * t.bytes;
      if (n > b_.size() || bytes > b_.size() - pos_)
        throw InputError(where() + ": " + what + ": truncated: " + std::to_string(n) + " " + typeName + " values need " +
                         std::to_string(bytes) + " bytes, " + std::to_string(b_.size() - pos_) + " remain");
      appendAsDoubles(reinterpret_cast<const std::uint8_t*>(b_.data() + pos_), n, t, true, out);
      pos_ += bytes;
      return out;
    }
    if (n > b_.size()) throw InputError(where() + ": " + what + ": " + std::to_string(n) + " values cannot fit in the file");
    out.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) out.push_back(parseDouble(requireWord(what), where() + ": " + what));
    return out;
  }

 private:
  void skipSpace() {
    while (pos_ < b_.size() && std::isspace(static_cast<unsigned char>(b_[pos_]))) ++pos_;
  }
  const std::string& b_;
  std::string name_;
  std::size_t pos_ = 0;
};

std::string upper(std::string_view s) {
  std::string o(s);
  for (char& c : o) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return o;
}

}  // namespace

LegacyVtkContent parseLegacyVtk(const std::string& bytes, const std::string& name, const LoadLimits& limits) {
  VtkCursor cur(bytes, name);
  const std::string_view magic = cur.line();
  if (!magic.starts_with("# vtk DataFile")) throw InputError(name + ": line 1: expected '# vtk DataFile Version x.y'");
  cur.line();  // title
  const std::string format = upper(cur.line());
  if (format != "ASCII" && format != "BINARY") throw InputError(name + ": line 3: '" + format.substr(0, 20) + "', expected ASCII or BINARY");
  const bool binary = format == "BINARY";
  if (upper(cur.requireWord("DATASET")) != "DATASET") throw InputError(cur.where() + ": expected DATASET");
  const std::string dataset = upper(cur.requireWord("dataset type"));
  if (dataset != "POLYDATA" && dataset != "STRUCTURED_POINTS")
    throw InputError(name + ": DATASET " + dataset.substr(0, 30) + " is not supported (POLYDATA or STRUCTURED_POINTS)");

  LegacyVtkContent content;
  content.isVolume = dataset == "STRUCTURED_POINTS";
  std::vector<double> points, radius, scalars, vectors;
  std::vector<std::vector<double>> lines;  // point ids as parsed; checked before any conversion
  std::array<std::int64_t, 3> dims{0, 0, 0};
  glm::dvec3 spacing(1.0), origin(0.0);
  std::uint64_t pointCount = 0;
  std::string scalarType;
  std::string section;  // POINT_DATA or CELL_DATA
  const auto readLines = [&](bool keep) {
    const std::uint64_t n = cur.count("number of cells");
    const std::uint64_t size = cur.count("cell list size");
    const std::string peek = upper(cur.requireWord("cell data"));
    if (peek == "OFFSETS") {  // version 5 layout: OFFSETS type, values; CONNECTIVITY type, values
      const auto offs = cur.values(n, std::string(cur.requireWord("offset type")), binary, "OFFSETS");
      if (upper(cur.requireWord("CONNECTIVITY")) != "CONNECTIVITY") throw InputError(cur.where() + ": expected CONNECTIVITY");
      const auto conn = cur.values(size, std::string(cur.requireWord("connectivity type")), binary, "CONNECTIVITY");
      for (std::size_t c = 0; keep && c + 1 < offs.size(); ++c) {
        if (!(offs[c] >= 0 && offs[c] <= offs[c + 1] && offs[c + 1] <= static_cast<double>(conn.size())))
          throw InputError(name + ": LINES OFFSETS: entry " + std::to_string(c) + " out of range");
        lines.emplace_back(conn.begin() + static_cast<std::ptrdiff_t>(offs[c]), conn.begin() + static_cast<std::ptrdiff_t>(offs[c + 1]));
      }
      return;
    }
    // Classic layout: `size` integers, each cell "k id1 .. idk". The word read above is the first.
    std::vector<double> flat;
    if (binary) {
      throw InputError(name + ": BINARY cell lists in the classic layout are not supported");
    }
    flat.push_back(parseDouble(peek, cur.where()));
    auto rest = cur.values(size - 1, "int", false, "cell list");
    flat.insert(flat.end(), rest.begin(), rest.end());
    std::size_t at = 0;
    for (std::uint64_t c = 0; c < n; ++c) {
      if (at >= flat.size()) throw InputError(name + ": cell list: cell " + std::to_string(c) + " is missing");
      const double count = flat[at++];
      if (!(count >= 0 && count <= static_cast<double>(flat.size() - at)) || count != std::trunc(count))
        throw InputError(name + ": cell list: cell " + std::to_string(c) + " has " + std::to_string(count) +
                         " points, expected a whole number that fits in the list");
      const auto k = static_cast<std::size_t>(count);
      if (keep) lines.emplace_back(flat.begin() + static_cast<std::ptrdiff_t>(at), flat.begin() + static_cast<std::ptrdiff_t>(at + k));
      at += k;
    }
  };
  while (!cur.atEnd()) {
    const std::string key = upper(cur.requireWord("keyword"));
    if (key == "POINTS") {
      pointCount = cur.count("POINTS count");
      checkAllocation(limits, pointCount * 24, name, "POINTS");
      points = cur.values(pointCount * 3, std::string(cur.requireWord("POINTS type")), binary, "POINTS");
    } else if (key == "LINES") {
      readLines(true);
    } else if (key == "VERTICES" || key == "POLYGONS" || key == "TRIANGLE_STRIPS") {
      readLines(false);
    } else if (key == "DIMENSIONS") {
      for (auto& d : dims) {
        d = cur.integer("DIMENSIONS");
        if (d < 1) throw InputError(name + ": DIMENSIONS: " + std::to_string(d) + ", expected >= 1");
      }
    } else if (key == "SPACING" || key == "ASPECT_RATIO") {
      for (int a = 0; a < 3; ++a) {
        spacing[a] = parseDouble(cur.requireWord("SPACING"), cur.where() + ": SPACING");
        if (!(spacing[a] > 0) || !std::isfinite(spacing[a])) throw InputError(name + ": SPACING: axis " + std::to_string(a) + " is " + std::to_string(spacing[a]) + ", expected > 0");
      }
    } else if (key == "ORIGIN") {
      for (int a = 0; a < 3; ++a) origin[a] = parseDouble(cur.requireWord("ORIGIN"), cur.where() + ": ORIGIN");
    } else if (key == "POINT_DATA" || key == "CELL_DATA") {
      section = key;
      const std::uint64_t n = cur.count(key);
      if (key == "POINT_DATA") pointCount = std::max(pointCount, n);
    } else if (key == "SCALARS") {
      const std::string arrayName(cur.requireWord("SCALARS name"));
      const std::string type(cur.requireWord("SCALARS type"));
      std::string next(cur.requireWord("LOOKUP_TABLE"));
      std::int64_t comps = 1;
      if (upper(next) != "LOOKUP_TABLE") {
        comps = parseInteger(next, cur.where() + ": SCALARS components");
        next = std::string(cur.requireWord("LOOKUP_TABLE"));
      }
      if (comps < 1 || comps > 4) throw InputError(name + ": SCALARS " + arrayName + ": " + std::to_string(comps) + " components, expected 1..4");
      cur.requireWord("lookup table name");
      const std::uint64_t n = section == "POINT_DATA" ? pointCount : 0;
      if (section != "POINT_DATA") {
        throw InputError(name + ": SCALARS " + arrayName + " in CELL_DATA is not supported");
      }
      checkAllocation(limits, n * static_cast<std::uint64_t>(comps) * 8, name, "SCALARS " + arrayName);
      auto v = cur.values(n * static_cast<std::uint64_t>(comps), type, binary, "SCALARS " + arrayName);
      if (comps > 1)
        for (std::uint64_t i = 0; i < n; ++i) v[i] = v[i * static_cast<std::uint64_t>(comps)];
      v.resize(n);
      if (content.isVolume && scalars.empty()) {
        scalars = std::move(v);
        scalarType = type;
      } else if (!content.isVolume && radius.empty()) {
        radius = std::move(v);
      }
    } else if (key == "VECTORS" || key == "NORMALS") {
      const std::string arrayName(cur.requireWord("VECTORS name"));
      const std::string type(cur.requireWord("VECTORS type"));
      const std::uint64_t n = section == "POINT_DATA" ? pointCount : 0;
      checkAllocation(limits, n * 24, name, "VECTORS " + arrayName);
      auto v = cur.values(n * 3, type, binary, key + " " + arrayName);
      if (content.isVolume && key == "VECTORS" && vectors.empty()) vectors = std::move(v);
    } else if (key == "FIELD") {
      cur.requireWord("FIELD name");
      const std::uint64_t arrays = cur.count("FIELD array count");
      for (std::uint64_t a = 0; a < arrays; ++a) {
        const std::string arrayName(cur.requireWord("array name"));
        const std::uint64_t comps = cur.count("components");
        const std::uint64_t tuples = cur.count("tuples");
        const std::string type(cur.requireWord("array type"));
        checkAllocation(limits, checkedMul(comps, tuples, name, "FIELD array") * 8, name, "FIELD array " + arrayName);
        auto v = cur.values(comps * tuples, type, binary, "FIELD array " + arrayName);
        const std::string lname = lowercase(arrayName);
        if (!content.isVolume && radius.empty() && section == "POINT_DATA" && comps == 1 &&
            (lname.find("radius") != std::string::npos || lname.find("radii") != std::string::npos))
          radius = std::move(v);
      }
    } else if (key == "METADATA") {
      // VTK 9 writes "METADATA / INFORMATION n / ..." blocks, ended by an empty line.
      while (!cur.atEnd() && !cur.line().empty()) {
      }
    } else if (key == "LOOKUP_TABLE") {
      cur.requireWord("lookup table name");
      const std::uint64_t n = cur.count("lookup table size");
      cur.values(n * 4, binary ? "unsigned_char" : "float", binary, "LOOKUP_TABLE");
    } else {
      throw InputError(cur.where() + ": unknown keyword '" + key.substr(0, 30) + "'");
    }
  }

  if (content.isVolume) {
    Volume& v = content.volume;
    v.dims = dims;
    v.spacingMm = spacing;
    v.originMm = origin;
    const std::uint64_t count = v.voxelCount();
    if (count == 0) throw InputError(name + ": no DIMENSIONS");
    if (scalars.size() != count)
      throw InputError(name + ": SCALARS: " + std::to_string(scalars.size()) + " values, DIMENSIONS need " + std::to_string(count));
    // Scalars were widened to double for parsing; quantize from that copy.
    void* buffer = allocateConversionBuffer(ElementType::Float64, count);
    std::memcpy(buffer, scalars.data(), count * sizeof(double));
    std::vector<double>().swap(scalars);
    try {
      adoptAndQuantize(v, buffer, ElementType::Float64, count);
    } catch (const InputError& e) {
      throw withContext(name, e);
    }
    const VtkScalarType st = vtkScalarType(scalarType, name);
    v.sourceType = st.isFloat ? (st.bytes == 4 ? ElementType::Float32 : ElementType::Float64)
                              : (st.bytes == 1 ? (st.isSigned ? ElementType::Int8 : ElementType::UInt8)
                                 : st.bytes == 2 ? (st.isSigned ? ElementType::Int16 : ElementType::UInt16)
                                 : st.bytes == 4 ? (st.isSigned ? ElementType::Int32 : ElementType::UInt32)
                                                 : (st.isSigned ? ElementType::Int64 : ElementType::UInt64));
    if (!vectors.empty()) {
      if (vectors.size() != count * 3) throw InputError(name + ": VECTORS: " + std::to_string(vectors.size() / 3) + " vectors, expected " + std::to_string(count));
      v.vectors.assign(vectors.begin(), vectors.end());
    }
    return content;
  }
  if (points.empty()) throw InputError(name + ": no POINTS");
  if (lines.empty()) throw InputError(name + ": no LINES (a tree needs polylines)");
  if (radius.size() != points.size() / 3)
    throw InputError(name + ": no radius point array with one value per point (SCALARS or FIELD array named radius/radii)");
  std::vector<Polyline> polylines;
  for (std::size_t c = 0; c < lines.size(); ++c) {
    Polyline pl;
    for (const double value : lines[c]) {
      if (!(value >= 0 && value < static_cast<double>(points.size() / 3)) || value != std::trunc(value))
        throw InputError(name + ": LINES: cell " + std::to_string(c) + " names point " + std::to_string(value) + ", expected 0.." +
                         std::to_string(points.size() / 3 - 1));
      const auto i = static_cast<std::size_t>(value);
      const auto id = static_cast<std::int64_t>(i);
      TubePoint p{{points[3 * i], points[3 * i + 1], points[3 * i + 2]}, radius[i]};
      if (!std::isfinite(p.radiusMm) || p.radiusMm <= 0)
        throw InputError(name + ": point " + std::to_string(i) + ": radius " + std::to_string(p.radiusMm) + ", expected a finite number > 0");
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(p.positionMm[a])) throw InputError(name + ": point " + std::to_string(i) + ": position not finite");
      pl.points.push_back(p);
      pl.pointIds.push_back(id);
    }
    polylines.push_back(std::move(pl));
  }
  try {
    content.tree = buildTreeFromPolylines(polylines);
  } catch (const InputError& e) {
    throw withContext(name, e);
  }
  return content;
}

LegacyVtkContent readLegacyVtk(const std::string& path, const LoadLimits& limits) {
  return parseLegacyVtk(readWholeFile(path, limits), path, limits);
}

}  // namespace tc
