// VTK XML PolyData (.vtp), as VMTK writes centerlines: DataArrays in ascii, inline base64
// ("binary") or appended (raw or base64) form, optionally zlib-compressed in blocks, with
// UInt32 or UInt64 headers. Parsed with expat; every size read from the file is checked
// against what the file can hold before anything is allocated.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <vector>

#include <expat.h>

#include "../centerline_tree_builder.h"
#include "../input_error.h"
#include "encoded_data.h"
#include "file_access.h"
#include "text_parsing.h"
#include "tree_io.h"
#include "vtk_arrays.h"

namespace tc {

namespace {

struct XmlArray {
  std::string section;  // PointData, CellData, Points, Lines, ...
  std::map<std::string, std::string> attrs;
  std::string text;
  int line = 0;
};

struct XmlDoc {
  std::map<std::string, std::string> fileAttrs;  // <VTKFile>
  std::map<std::string, std::string> pieceAttrs;
  std::vector<XmlArray> arrays;
  std::vector<std::string> stack;
  bool inArray = false;
  bool sawPolyData = false;
};

void XMLCALL onStart(void* user, const XML_Char* name, const XML_Char** atts) {
  auto* doc = static_cast<XmlDoc*>(user);
  const std::string n(name);
  std::map<std::string, std::string> attrs;
  for (int i = 0; atts[i]; i += 2) attrs[atts[i]] = atts[i + 1];
  if (n == "VTKFile") doc->fileAttrs = attrs;
  if (n == "PolyData") doc->sawPolyData = true;
  if (n == "Piece" && doc->pieceAttrs.empty()) doc->pieceAttrs = attrs;
  if (n == "DataArray") {
    XmlArray a;
    for (auto it = doc->stack.rbegin(); it != doc->stack.rend(); ++it)
      if (*it != "DataArray") {
        a.section = *it;
        break;
      }
    a.attrs = std::move(attrs);
    doc->arrays.push_back(std::move(a));
    doc->inArray = true;
  }
  doc->stack.push_back(n);
}

void XMLCALL onEnd(void* user, const XML_Char* name) {
  auto* doc = static_cast<XmlDoc*>(user);
  if (std::string(name) == "DataArray") doc->inArray = false;
  if (!doc->stack.empty()) doc->stack.pop_back();
}

void XMLCALL onText(void* user, const XML_Char* s, int len) {
  auto* doc = static_cast<XmlDoc*>(user);
  // Only the array's own text: VTK nests InformationKey elements (ranges, norms) inside it.
  if (doc->inArray && !doc->stack.empty() && doc->stack.back() == "DataArray") doc->arrays.back().text.append(s, static_cast<std::size_t>(len));
}

std::string attr(const std::map<std::string, std::string>& m, const std::string& k, const std::string& fallback = "") {
  const auto it = m.find(k);
  return it == m.end() ? fallback : it->second;
}

struct Layout {
  std::size_t headerBytes = 4;  // UInt32 or UInt64 header words
  bool compressed = false;
  bool bigEndian = false;
};

// An unsigned header word read as an integer (through a double, UInt64 values above 2^63 would
// not convert).
std::uint64_t headerWord(const std::uint8_t* p, const Layout& l) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < l.headerBytes; ++i) {
    const std::size_t byte = l.bigEndian ? i : l.headerBytes - 1 - i;
    v = (v << 8) | p[byte];
  }
  return v;
}

// Decodes one binary block (header + data) starting at `p`, holding at most `avail` bytes.
// Returns the data bytes; sets `used` to the bytes the block took.
std::vector<std::uint8_t> decodeBlock(const std::uint8_t* p, std::uint64_t avail, const Layout& l, const LoadLimits& limits,
                                      const std::string& ctx, std::uint64_t* used = nullptr) {
  const std::size_t hs = l.headerBytes;
  if (!l.compressed) {
    if (avail < hs) throw InputError(ctx + ": truncated: no size header");
    const std::uint64_t n = headerWord(p, l);
    if (n > avail - hs) throw InputError(ctx + ": header claims " + std::to_string(n) + " bytes, " + std::to_string(avail - hs) + " are there");
    if (used) *used = hs + n;
    return std::vector<std::uint8_t>(p + hs, p + hs + n);
  }
  if (avail < 3 * hs) throw InputError(ctx + ": truncated compression header");
  const std::uint64_t blocks = headerWord(p, l);
  const std::uint64_t blockSize = headerWord(p + hs, l);
  const std::uint64_t lastSize = headerWord(p + 2 * hs, l);
  if (blocks > (avail - 3 * hs) / hs) throw InputError(ctx + ": compression header claims " + std::to_string(blocks) + " blocks, more than the data can hold");
  std::uint64_t compressedTotal = 0;
  std::vector<std::uint64_t> sizes(blocks);
  for (std::uint64_t b = 0; b < blocks; ++b) {
    sizes[b] = headerWord(p + (3 + b) * hs, l);
    compressedTotal += sizes[b];
  }
  const std::uint64_t headerTotal = (3 + blocks) * hs;
  if (compressedTotal > avail - headerTotal)
    throw InputError(ctx + ": compressed blocks claim " + std::to_string(compressedTotal) + " bytes, " +
                     std::to_string(avail - headerTotal) + " are there (truncated?)");
  if (blocks > 0 && (lastSize > blockSize || blockSize == 0)) throw InputError(ctx + ": compression header: last block size " + std::to_string(lastSize) + " exceeds block size " + std::to_string(blockSize));
  const std::uint64_t total = blocks == 0 ? 0 : (blocks - 1) * blockSize + (lastSize == 0 ? blockSize : lastSize);
  if (total / limits.maxInflateRatio > compressedTotal + 64)
    throw InputError(ctx + ": " + std::to_string(total) + " bytes cannot come from " + std::to_string(compressedTotal) + " compressed bytes");
  checkAllocation(limits, total, ctx, "decompressed size");
  std::vector<std::uint8_t> out(total);
  std::uint64_t in = headerTotal, at = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t want = b + 1 == blocks ? total - at : blockSize;
    inflateInto(p + in, sizes[b], out.data() + at, want, ctx + ": block " + std::to_string(b));
    in += sizes[b];
    at += want;
  }
  if (used) *used = in;
  return out;
}

struct Decoded {
  std::vector<double> values;
  std::size_t components = 1;
};

Decoded decodeArray(const XmlArray& a, const Layout& layout, const std::string& file, const std::string& appended,
                    bool appendedBase64, const LoadLimits& limits) {
  const std::string name = attr(a.attrs, "Name", "(unnamed)");
  const std::string ctx = file + ": " + a.section + " array " + name;
  Decoded d;
  const std::string comps = attr(a.attrs, "NumberOfComponents", "1");
  d.components = static_cast<std::size_t>(std::max<std::int64_t>(1, parseInteger(comps, ctx + ": NumberOfComponents")));
  if (d.components > 64) throw InputError(ctx + ": NumberOfComponents: " + comps + ", expected <= 64");
  const VtkScalarType type = vtkScalarType(attr(a.attrs, "type"), ctx);
  const std::string format = attr(a.attrs, "format", "ascii");
  std::vector<std::uint8_t> bytes;
  if (format == "ascii") {
    for (auto w : splitWords(a.text)) d.values.push_back(parseDouble(w, ctx));
    return d;
  }
  if (format == "binary") {
    const auto raw = decodeBase64(a.text, ctx);
    bytes = decodeBlock(raw.data(), raw.size(), layout, limits, ctx);
  } else if (format == "appended") {
    const std::int64_t off = parseInteger(attr(a.attrs, "offset", "0"), ctx + ": offset");
    if (off < 0 || static_cast<std::uint64_t>(off) >= appended.size())
      throw InputError(ctx + ": offset " + std::to_string(off) + " is outside the appended data (" + std::to_string(appended.size()) + " bytes)");
    const auto* base = reinterpret_cast<const std::uint8_t*>(appended.data()) + off;
    const std::uint64_t avail = appended.size() - static_cast<std::uint64_t>(off);
    if (!appendedBase64) {
      bytes = decodeBlock(base, avail, layout, limits, ctx);
    } else {
      // Base64 appended data: the header is encoded on its own when compressed, together with
      // the data when not; decode the header first to learn how many characters follow.
      const std::string_view text(appended.data() + off, avail);
      const std::size_t hs = layout.headerBytes;
      const auto chars = [](std::uint64_t b) { return (b + 2) / 3 * 4; };
      if (text.size() < chars(3 * hs)) throw InputError(ctx + ": truncated base64 header");
      const auto first = decodeBase64(text.substr(0, chars(layout.compressed ? 3 * hs : hs)), ctx);
      if (!layout.compressed) {
        const std::uint64_t n = headerWord(first.data(), layout);
        if (chars(hs + n) > text.size()) throw InputError(ctx + ": header claims " + std::to_string(n) + " bytes, the base64 text is shorter");
        const auto all = decodeBase64(text.substr(0, chars(hs + n)), ctx);
        bytes = decodeBlock(all.data(), all.size(), layout, limits, ctx);
      } else {
        const std::uint64_t blocks = headerWord(first.data(), layout);
        if (blocks > text.size()) throw InputError(ctx + ": compression header claims " + std::to_string(blocks) + " blocks");
        const std::uint64_t hchars = chars((3 + blocks) * hs);
        if (hchars > text.size()) throw InputError(ctx + ": truncated base64 header");
        auto header = decodeBase64(text.substr(0, hchars), ctx);
        std::uint64_t compressed = 0;
        for (std::uint64_t b = 0; b < blocks; ++b) compressed += headerWord(header.data() + (3 + b) * hs, layout);
        if (hchars + chars(compressed) > text.size()) throw InputError(ctx + ": compressed blocks claim more than the base64 text holds");
        const auto data = decodeBase64(text.substr(hchars, chars(compressed)), ctx);
        header.resize((3 + blocks) * hs);
        header.insert(header.end(), data.begin(), data.end());
        bytes = decodeBlock(header.data(), header.size(), layout, limits, ctx);
      }
    }
  } else {
    throw InputError(ctx + ": format '" + format.substr(0, 20) + "', expected ascii, binary or appended");
  }
  if (bytes.size() % type.bytes != 0)
    throw InputError(ctx + ": " + std::to_string(bytes.size()) + " bytes is not a whole number of " + attr(a.attrs, "type") + " values");
  appendAsDoubles(bytes.data(), bytes.size() / type.bytes, type, layout.bigEndian, d.values);
  return d;
}

const XmlArray* findArray(const XmlDoc& doc, const std::string& section, const std::string& name) {
  for (const XmlArray& a : doc.arrays)
    if (a.section == section && (name.empty() || attr(a.attrs, "Name") == name)) return &a;
  return nullptr;
}



// The file's XML parsed (up to any raw appended data), with how its arrays are encoded.
struct ParsedVtp {
  XmlDoc doc;
  Layout layout;
  std::string appended;
  bool appendedBase64 = false;
  Decoded decode(const XmlArray& a, const std::string& file, const LoadLimits& limits) const {
    return decodeArray(a, layout, file, appended, appendedBase64, limits);
  }
};

ParsedVtp openVtp(const std::string& bytes, const std::string& file) {
  ParsedVtp parsed;
  XmlDoc& doc = parsed.doc;
  Layout& layout = parsed.layout;
  std::string& appended = parsed.appended;
  bool& appendedBase64 = parsed.appendedBase64;

  // Raw appended data is binary and not XML: parse only the XML before it.
  const std::size_t appendedTag = bytes.find("<AppendedData");
  const std::size_t xmlEnd = appendedTag == std::string::npos ? bytes.size() : appendedTag;
  XML_Parser parser = XML_ParserCreate(nullptr);
  XML_SetUserData(parser, &doc);
  XML_SetElementHandler(parser, onStart, onEnd);
  XML_SetCharacterDataHandler(parser, onText);
  const bool final = appendedTag == std::string::npos;
  if (xmlEnd > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw InputError(file + ": the XML part is larger than 2 GiB, which the XML parser cannot take");
  if (XML_Parse(parser, bytes.data(), static_cast<int>(xmlEnd), final) == XML_STATUS_ERROR) {
    const std::string msg = std::string(XML_ErrorString(XML_GetErrorCode(parser))) + " at line " +
                            std::to_string(XML_GetCurrentLineNumber(parser)) + ", byte " +
                            std::to_string(XML_GetCurrentByteIndex(parser));
    XML_ParserFree(parser);
    throw InputError(file + ": XML: " + msg);
  }
  XML_ParserFree(parser);
  if (attr(doc.fileAttrs, "type") != "PolyData" || !doc.sawPolyData)
    throw InputError(file + ": VTKFile type '" + attr(doc.fileAttrs, "type").substr(0, 30) + "', expected PolyData");

  const std::string headerType = attr(doc.fileAttrs, "header_type", "UInt32");
  if (headerType == "UInt64") layout.headerBytes = 8;
  else if (headerType != "UInt32") throw InputError(file + ": header_type '" + headerType.substr(0, 20) + "', expected UInt32 or UInt64");
  const std::string compressor = attr(doc.fileAttrs, "compressor");
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    throw InputError(file + ": compressor '" + compressor.substr(0, 30) + "' is not supported (only vtkZLibDataCompressor)");
  layout.compressed = !compressor.empty();
  layout.bigEndian = attr(doc.fileAttrs, "byte_order", "LittleEndian") == "BigEndian";

  if (appendedTag != std::string::npos) {
    const std::size_t close = bytes.find('>', appendedTag);
    const std::size_t underscore = close == std::string::npos ? close : bytes.find('_', close);
    if (underscore == std::string::npos) throw InputError(file + ": AppendedData without its '_' marker");
    const std::string tag = bytes.substr(appendedTag, close - appendedTag);
    appendedBase64 = tag.find("\"base64\"") != std::string::npos;
    appended = bytes.substr(underscore + 1);
  }

  return parsed;
}

}  // namespace

VesselTree parseVtp(const std::string& bytes, const std::string& file, const LoadLimits& limits) {
  const ParsedVtp parsed = openVtp(bytes, file);
  const XmlDoc& doc = parsed.doc;
  const Layout& layout = parsed.layout;
  const std::string& appended = parsed.appended;
  const bool appendedBase64 = parsed.appendedBase64;
  const std::int64_t nPoints = parseInteger(attr(doc.pieceAttrs, "NumberOfPoints", "0"), file + ": NumberOfPoints");
  if (nPoints <= 0) throw InputError(file + ": NumberOfPoints: " + std::to_string(nPoints) + ", expected > 0");
  const XmlArray* pointsArray = findArray(doc, "Points", "");
  if (!pointsArray) throw InputError(file + ": no Points array");
  const Decoded pts = decodeArray(*pointsArray, layout, file, appended, appendedBase64, limits);
  // Compared by division: NumberOfPoints is a claim and may overflow when multiplied.
  const auto holds = [&](const Decoded& d) {
    return d.values.size() % d.components == 0 && d.values.size() / d.components == static_cast<std::uint64_t>(nPoints);
  };
  if (pts.components != 3 || !holds(pts))
    throw InputError(file + ": Points: " + std::to_string(pts.values.size()) + " values, expected 3 x NumberOfPoints (" +
                     std::to_string(nPoints) + ")");

  const XmlArray* radiusArray = findArray(doc, "PointData", "MaximumInscribedSphereRadius");
  for (const XmlArray& a : doc.arrays) {
    if (radiusArray) break;
    const std::string n = lowercase(attr(a.attrs, "Name"));
    if (a.section == "PointData" && (n.find("radius") != std::string::npos || n.find("radii") != std::string::npos)) radiusArray = &a;
  }
  if (!radiusArray) throw InputError(file + ": no radius point array (expected MaximumInscribedSphereRadius)");
  const Decoded radius = decodeArray(*radiusArray, layout, file, appended, appendedBase64, limits);
  if (!holds(radius))
    throw InputError(file + ": PointData array " + attr(radiusArray->attrs, "Name") + ": " + std::to_string(radius.values.size()) +
                     " values, expected " + std::to_string(nPoints));

  const XmlArray* connA = findArray(doc, "Lines", "connectivity");
  const XmlArray* offA = findArray(doc, "Lines", "offsets");
  if (!connA || !offA) throw InputError(file + ": no Lines (connectivity and offsets)");
  const Decoded conn = decodeArray(*connA, layout, file, appended, appendedBase64, limits);
  const Decoded offs = decodeArray(*offA, layout, file, appended, appendedBase64, limits);

  std::vector<Polyline> lines;
  std::size_t start = 0;
  for (std::size_t c = 0; c < offs.values.size(); ++c) {
    const double end = offs.values[c];
    if (!(end >= static_cast<double>(start) && end <= static_cast<double>(conn.values.size())))
      throw InputError(file + ": Lines offsets: entry " + std::to_string(c) + " is " + std::to_string(end) + ", outside " +
                       std::to_string(start) + ".." + std::to_string(conn.values.size()));
    Polyline line;
    for (std::size_t k = start; k < static_cast<std::size_t>(end); ++k) {
      const double id = conn.values[k];
      if (!(id >= 0 && id < static_cast<double>(nPoints)) || id != std::floor(id))
        throw InputError(file + ": Lines connectivity: entry " + std::to_string(k) + " is point " + std::to_string(id) +
                         ", expected 0.." + std::to_string(nPoints - 1));
      const auto i = static_cast<std::size_t>(id);
      TubePoint p{{pts.values[3 * i], pts.values[3 * i + 1], pts.values[3 * i + 2]}, radius.values[i * radius.components]};
      if (!std::isfinite(p.radiusMm) || p.radiusMm <= 0)
        throw InputError(file + ": point " + std::to_string(i) + ": radius " + std::to_string(p.radiusMm) + ", expected a finite number > 0");
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(p.positionMm[a])) throw InputError(file + ": point " + std::to_string(i) + ": position not finite");
      line.points.push_back(p);
      line.pointIds.push_back(static_cast<std::int64_t>(i));
    }
    start = static_cast<std::size_t>(end);
    lines.push_back(std::move(line));
  }
  if (lines.empty()) throw InputError(file + ": no polylines");

  try {
    const XmlArray* groups = findArray(doc, "CellData", "GroupIds");
    const XmlArray* cls = findArray(doc, "CellData", "CenterlineIds");
    const XmlArray* tractsA = findArray(doc, "CellData", "TractIds");
    if (groups && cls && tractsA) {
      const Decoded g = decodeArray(*groups, layout, file, appended, appendedBase64, limits);
      const Decoded c = decodeArray(*cls, layout, file, appended, appendedBase64, limits);
      const Decoded t = decodeArray(*tractsA, layout, file, appended, appendedBase64, limits);
      const XmlArray* blankA = findArray(doc, "CellData", "Blanking");
      const Decoded b = blankA ? decodeArray(*blankA, layout, file, appended, appendedBase64, limits) : Decoded{};
      if (g.values.size() != lines.size() || c.values.size() != lines.size() || t.values.size() != lines.size())
        throw InputError("CellData GroupIds/CenterlineIds/TractIds: expected one value per line (" + std::to_string(lines.size()) + ")");
      // Ids are doubles once decoded; a value outside int (or NaN) must be refused, not cast.
      const auto id = [](double v, const char* array, std::size_t line) {
        if (!(v >= -2147483648.0 && v <= 2147483647.0) || v != std::trunc(v))
          throw InputError(std::string("CellData ") + array + ": line " + std::to_string(line) + ": " + std::to_string(v) +
                           " is not a whole number in int range");
        return static_cast<int>(v);
      };
      std::vector<CenterlineTract> tracts;
      for (std::size_t i = 0; i < lines.size(); ++i)
        tracts.push_back({lines[i], id(c.values[i], "CenterlineIds", i), id(t.values[i], "TractIds", i), id(g.values[i], "GroupIds", i),
                          i < b.values.size() && b.values[i] != 0});
      return buildTreeFromGroups(tracts);
    }
    return buildTreeFromPolylines(lines);
  } catch (const InputError& e) {
    if (std::string(e.what()).starts_with(file)) throw;
    throw withContext(file, e);
  }
}

VtpPointArray readVtpPointArray(const std::string& path, const std::string& name, const LoadLimits& limits) {
  const std::string bytes = readWholeFile(path, limits);
  const ParsedVtp parsed = openVtp(bytes, path);
  const XmlArray* pointsArray = findArray(parsed.doc, "Points", "");
  const XmlArray* array = findArray(parsed.doc, "PointData", name);
  if (!pointsArray) throw InputError(path + ": no Points array");
  if (!array) throw InputError(path + ": no PointData array " + name);
  const Decoded pts = parsed.decode(*pointsArray, path, limits), values = parsed.decode(*array, path, limits);
  VtpPointArray out;
  for (std::size_t i = 0; i + 2 < pts.values.size(); i += 3) out.points.push_back({pts.values[i], pts.values[i + 1], pts.values[i + 2]});
  out.components = values.components;
  out.values = values.values;
  if (out.values.size() != out.points.size() * out.components)
    throw InputError(path + ": PointData array " + name + ": " + std::to_string(out.values.size()) + " values for " + std::to_string(out.points.size()) + " points");
  return out;
}

VesselTree readVtp(const std::string& path, const LoadLimits& limits) {
  return parseVtp(readWholeFile(path, limits), path, limits);
}

}  // namespace tc
