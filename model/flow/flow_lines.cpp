#include "model/flow/flow_lines.h"

#include <ostream>

#include "model/io/file_access.h"

namespace tc {

void FlowLines::clear() {
  points.clear();
  speedMmS.clear();
  timeMs.clear();
  lineStart.assign(1, 0);
  lineClass.clear();
}

namespace {

template <class Values, class Put>
void dataArray(std::ostream& o, const char* type, const char* name, int components, const Values& values, Put put) {
  o << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components << "\" format=\"ascii\">\n";
  std::size_t k = 0;
  for (const auto& v : values) {
    put(o, v);
    o << (++k % 8 ? ' ' : '\n');
  }
  o << "\n        </DataArray>\n";
}

}  // namespace

void writeLinesVtp(const std::string& path, const FlowLines& lines) {
  writeFileAtomically(path, [&](std::ostream& o) {
    o.precision(7);
    o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << lines.points.size() << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << lines.lineCount()
      << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n      <Points>\n";
    dataArray(o, "Float32", "Points", 3, lines.points, [](std::ostream& s, const glm::vec3& p) { s << p.x << ' ' << p.y << ' ' << p.z; });
    o << "      </Points>\n      <PointData Scalars=\"speed\">\n";
    dataArray(o, "Float32", "speed", 1, lines.speedMmS, [](std::ostream& s, float v) { s << v; });
    dataArray(o, "Float32", "time", 1, lines.timeMs, [](std::ostream& s, float v) { s << v; });
    std::vector<int> cls(lines.points.size());
    for (std::size_t l = 0; l < lines.lineCount(); ++l)
      for (std::uint32_t i = lines.lineStart[l]; i < lines.lineStart[l + 1]; ++i) cls[i] = static_cast<int>(lines.lineClass[l]);
    dataArray(o, "UInt8", "class", 1, cls, [](std::ostream& s, int v) { s << v; });
    o << "      </PointData>\n      <Lines>\n";
    std::vector<std::uint32_t> conn(lines.points.size());
    for (std::size_t i = 0; i < conn.size(); ++i) conn[i] = static_cast<std::uint32_t>(i);
    dataArray(o, "Int64", "connectivity", 1, conn, [](std::ostream& s, std::uint32_t v) { s << v; });
    const std::vector<std::uint32_t> offsets(lines.lineStart.begin() + 1, lines.lineStart.end());
    dataArray(o, "Int64", "offsets", 1, offsets, [](std::ostream& s, std::uint32_t v) { s << v; });
    o << "      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  });
}

}  // namespace tc
