// The .vtp reader on every encoding VTK writes: ascii, inline base64 ("binary") with and
// without zlib, appended raw and appended base64, UInt32 and UInt64 headers, both byte orders.
#include <algorithm>
#include <cstring>

#include <gtest/gtest.h>

#include "model/io/encoded_data.h"
#include "model/io/tree_io.h"

namespace tc {
namespace {

std::string base64(const std::string& bytes) {
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = static_cast<unsigned char>(bytes[i]);
    const std::uint32_t b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0;
    const std::uint32_t b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out += a[(v >> 18) & 63];
    out += a[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? a[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? a[v & 63] : '=';
  }
  return out;
}

struct Encoding {
  std::string format;  // ascii, binary, appended
  bool compressed = false;
  bool base64Appended = false;
  int headerBytes = 4;
  bool bigEndian = false;
};

template <typename T>
std::string rawBytes(const std::vector<T>& v, bool bigEndian) {
  std::string s(v.size() * sizeof(T), '\0');
  std::memcpy(s.data(), v.data(), s.size());
  if (bigEndian)
    for (std::size_t i = 0; i < v.size(); ++i) std::reverse(s.begin() + static_cast<std::ptrdiff_t>(i * sizeof(T)), s.begin() + static_cast<std::ptrdiff_t>((i + 1) * sizeof(T)));
  return s;
}

std::string word(std::uint64_t n, const Encoding& e) {
  if (e.headerBytes == 4) return rawBytes(std::vector<std::uint32_t>{static_cast<std::uint32_t>(n)}, e.bigEndian);
  return rawBytes(std::vector<std::uint64_t>{n}, e.bigEndian);
}

// Returns (inline text or appended bytes) for one array, as VTK's writer lays it out.
std::string encode(const std::string& data, const Encoding& e, bool forAppendedRaw) {
  if (!e.compressed) {
    const std::string block = word(data.size(), e) + data;
    return forAppendedRaw ? block : base64(block);
  }
  const std::string z = deflate(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
  const std::string header = word(1, e) + word(data.size(), e) + word(data.size(), e) + word(z.size(), e);
  return forAppendedRaw ? header + z : base64(header) + base64(z);
}

std::string makeVtp(const Encoding& e) {
  const std::vector<float> points = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  const std::vector<double> radius = {1, 2, 3};
  const std::vector<std::int64_t> conn = {0, 1, 2}, offs = {3};
  struct Arr {
    std::string section, type, name, comps, data, ascii;
  };
  std::vector<Arr> arrays = {{"Points", "Float32", "Points", "3", rawBytes(points, e.bigEndian), "0 0 0 1 0 0 2 0 0"},
                             {"PointData", "Float64", "MaximumInscribedSphereRadius", "1", rawBytes(radius, e.bigEndian), "1 2 3"},
                             {"Lines", "Int64", "connectivity", "1", rawBytes(conn, e.bigEndian), "0 1 2"},
                             {"Lines", "Int64", "offsets", "1", rawBytes(offs, e.bigEndian), "3"}};
  std::string appended;
  const auto element = [&](const Arr& a) {
    std::string head = "<DataArray type=\"" + a.type + "\" Name=\"" + a.name + "\" NumberOfComponents=\"" + a.comps + "\" format=\"" + e.format + "\"";
    if (e.format == "ascii") return head + ">" + a.ascii + "</DataArray>\n";
    if (e.format == "binary") return head + ">\n" + encode(a.data, e, false) + "\n</DataArray>\n";
    head += " offset=\"" + std::to_string(appended.size()) + "\"/>\n";
    appended += encode(a.data, e, !e.base64Appended);
    return head;
  };
  std::string body;
  for (const char* section : {"PointData", "Points", "Lines"}) {
    body += std::string("<") + section + ">\n";
    for (const Arr& a : arrays)
      if (a.section == section) body += element(a);
    body += std::string("</") + section + ">\n";
  }
  std::string file = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"" +
                     std::string(e.bigEndian ? "BigEndian" : "LittleEndian") + "\" header_type=\"" + (e.headerBytes == 8 ? "UInt64" : "UInt32") + "\"" +
                     (e.compressed ? " compressor=\"vtkZLibDataCompressor\"" : "") + ">\n<PolyData>\n<Piece NumberOfPoints=\"3\" NumberOfLines=\"1\">\n" +
                     body + "</Piece>\n</PolyData>\n";
  if (e.format == "appended") file += "<AppendedData encoding=\"" + std::string(e.base64Appended ? "base64" : "raw") + "\">\n_" + appended + "\n</AppendedData>\n";
  return file + "</VTKFile>\n";
}

void expectLine(const VesselTree& t, const std::string& what) {
  ASSERT_EQ(t.vesselCount(), 1u) << what;
  ASSERT_EQ(t.pointCount(), 3u) << what;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(t.points()[static_cast<std::size_t>(i)].positionMm, glm::dvec3(i, 0, 0)) << what;
    EXPECT_EQ(t.points()[static_cast<std::size_t>(i)].radiusMm, i + 1.0) << what;
  }
}

TEST(Zlib, ADeflaterFedInPiecesInflatesToTheWhole) {
  std::vector<std::uint8_t> data(300000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>((i * 2654435761u) >> 13);
  Deflater d;
  for (std::size_t at = 0; at < data.size(); at += 70001) d.add(data.data() + at, std::min<std::size_t>(70001, data.size() - at));
  const std::string z = d.finish();
  EXPECT_EQ(inflateExactly(reinterpret_cast<const std::uint8_t*>(z.data()), z.size(), data.size(), "test"), data);
}

TEST(VtpEncodings, EveryLayoutVtkWritesReadsTheSameLine) {
  std::vector<Encoding> encodings = {{"ascii"}};
  for (const char* format : {"binary", "appended"})
    for (bool compressed : {false, true})
      for (int hs : {4, 8})
        for (bool be : {false, true})
          for (bool b64 : {false, true}) {
            if (std::string(format) == "binary" && b64) continue;  // inline binary is always base64
            encodings.push_back({format, compressed, b64, hs, be});
          }
  for (const Encoding& e : encodings) {
    const std::string what = e.format + (e.compressed ? " zlib" : "") + (e.base64Appended ? " base64" : "") + " header " +
                             std::to_string(e.headerBytes * 8) + (e.bigEndian ? " big-endian" : "");
    expectLine(parseVtp(makeVtp(e), "test.vtp", {}), what);
  }
}

}  // namespace
}  // namespace tc
