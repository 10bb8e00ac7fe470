// MetaImage (.mha/.mhd) reading and writing, own code so that every claim in the header is
// checked against the file before allocating, zlib data are inflated straight into the final
// buffer (load peak = one source-typed copy), and the parser can be fuzzed.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <sstream>
#include <vector>

#include "../input_error.h"
#include "encoded_data.h"
#include "file_access.h"
#include "text_parsing.h"
#include "volume_io.h"

namespace tc {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

struct MetaHeader {
  std::map<std::string, std::string> fields;  // keys as written
  std::uint64_t dataOffset = 0;               // for LOCAL data: first byte after the header
};

constexpr std::size_t kMaxHeaderBytes = 1 << 20;

MetaHeader parseHeader(const std::string& path, std::FILE* f) {
  MetaHeader header;
  std::string line;
  std::uint64_t consumed = 0;
  int lineNo = 0;
  for (;;) {
    line.clear();
    int c;
    while ((c = std::fgetc(f)) != EOF && c != '\n') {
      line.push_back(static_cast<char>(c));
      if (line.size() > 65536) throw InputError(path + ": header line " + std::to_string(lineNo + 1) + " is longer than 64 KiB");
    }
    consumed += line.size() + (c == '\n' ? 1 : 0);
    ++lineNo;
    if (consumed > kMaxHeaderBytes) throw InputError(path + ": no ElementDataFile field in the first 1 MiB (not a MetaImage header?)");
    const std::string_view text = trim(line);
    if (!text.empty()) {
      const auto eq = text.find('=');
      if (eq == std::string_view::npos)
        throw InputError(path + ": header line " + std::to_string(lineNo) + ": expected 'Key = Value', got '" +
                         std::string(text.substr(0, 40)) + "'");
      const std::string key(trim(text.substr(0, eq)));
      header.fields[key] = std::string(trim(text.substr(eq + 1)));
      if (key == "ElementDataFile") break;
    }
    if (c == EOF) throw InputError(path + ": header ends without an ElementDataFile field");
  }
  header.dataOffset = consumed;
  return header;
}

const std::string* field(const MetaHeader& h, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    const auto it = h.fields.find(n);
    if (it != h.fields.end()) return &it->second;
  }
  return nullptr;
}

std::vector<double> numbers(const std::string& path, const std::string& key, const std::string& value,
                            std::size_t expected) {
  const auto words = splitWords(value);
  if (words.size() < expected)
    throw InputError(path + ": " + key + ": " + std::to_string(words.size()) + " values, expected " + std::to_string(expected));
  std::vector<double> out;
  for (std::size_t i = 0; i < expected; ++i) out.push_back(parseDouble(words[i], path + ": " + key));
  return out;
}

bool boolField(const MetaHeader& h, const char* name, bool fallback) {
  const std::string* v = field(h, {name});
  if (!v) return fallback;
  const std::string s = lowercase(*v);
  return s == "true" || s == "1";
}

ElementType parseElementType(const std::string& path, const std::string& name) {
  static const std::map<std::string, ElementType> types = {
      {"MET_UCHAR", ElementType::UInt8},   {"MET_CHAR", ElementType::Int8},     {"MET_USHORT", ElementType::UInt16},
      {"MET_SHORT", ElementType::Int16},   {"MET_UINT", ElementType::UInt32},   {"MET_INT", ElementType::Int32},
      {"MET_ULONG_LONG", ElementType::UInt64}, {"MET_LONG_LONG", ElementType::Int64},
      {"MET_ULONG", ElementType::UInt32},  {"MET_LONG", ElementType::Int32},
      {"MET_FLOAT", ElementType::Float32}, {"MET_DOUBLE", ElementType::Float64}};
  const auto it = types.find(name);
  if (it == types.end()) throw InputError(path + ": ElementType: '" + name.substr(0, 40) + "' is not a supported scalar type");
  return it->second;
}

const char* metaTypeName(ElementType type) {
  switch (type) {
    case ElementType::UInt8: return "MET_UCHAR";
    case ElementType::Int8: return "MET_CHAR";
    case ElementType::UInt16: return "MET_USHORT";
    case ElementType::Int16: return "MET_SHORT";
    case ElementType::UInt32: return "MET_UINT";
    case ElementType::Int32: return "MET_INT";
    case ElementType::UInt64: return "MET_ULONG_LONG";
    case ElementType::Int64: return "MET_LONG_LONG";
    case ElementType::Float32: return "MET_FLOAT";
    case ElementType::Float64: return "MET_DOUBLE";
  }
  return "MET_FLOAT";
}

void byteSwapElements(unsigned char* bytes, std::uint64_t count, std::size_t size) {
  if (size == 1) return;
  for (std::uint64_t i = 0; i < count; ++i) {
    unsigned char* e = bytes + i * size;
    for (std::size_t a = 0, b = size - 1; a < b; ++a, --b) std::swap(e[a], e[b]);
  }
}

}  // namespace

Volume readMetaImage(const std::string& path, const LoadLimits& limits, const ProgressFn& progress) {
  const std::uint64_t fileSize = regularFileSize(path);
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) throw InputError(path + ": cannot open: " + std::strerror(errno));
  const MetaHeader h = parseHeader(path, f.get());

  if (const std::string* t = field(h, {"ObjectType"}); t && lowercase(*t) != "image")
    throw InputError(path + ": ObjectType: '" + t->substr(0, 40) + "', expected Image");
  const std::string* ndimsText = field(h, {"NDims"});
  if (!ndimsText) throw InputError(path + ": missing field NDims");
  const std::int64_t ndims = parseInteger(trim(*ndimsText), path + ": NDims");
  if (ndims < 1 || ndims > 4) throw InputError(path + ": NDims: " + std::to_string(ndims) + ", expected 2 or 3");
  const auto nd = static_cast<std::size_t>(ndims);

  const std::string* dimText = field(h, {"DimSize"});
  if (!dimText) throw InputError(path + ": missing field DimSize");
  const auto dimValues = numbers(path, "DimSize", *dimText, nd);
  Volume volume;
  for (std::size_t a = 0; a < nd; ++a) {
    const double d = dimValues[a];
    if (!(d >= 1) || d != std::floor(d) || d > 1e12)
      throw InputError(path + ": DimSize: '" + std::to_string(d) + "' on axis " + std::to_string(a) + ", expected a whole number >= 1");
    if (a < 3) volume.dims[a] = static_cast<std::int64_t>(d);
    else if (d != 1) throw InputError(path + ": DimSize: a 4th dimension of " + std::to_string(static_cast<long long>(d)) + ", expected 1 (time series are not supported)");
  }
  for (std::size_t a = nd; a < 3; ++a) volume.dims[a] = 1;

  if (const std::string* s = field(h, {"ElementSpacing", "ElementSize"})) {
    const auto sp = numbers(path, "ElementSpacing", *s, std::min<std::size_t>(nd, 3));
    for (std::size_t a = 0; a < sp.size(); ++a) {
      if (!(std::isfinite(sp[a]) && sp[a] > 0))
        throw InputError(path + ": ElementSpacing: " + std::to_string(sp[a]) + " on axis " + std::to_string(a) + ", expected > 0");
      volume.spacingMm[static_cast<int>(a)] = sp[a];
    }
  }
  if (const std::string* o = field(h, {"Offset", "Origin", "Position"})) {
    const auto org = numbers(path, "Offset", *o, std::min<std::size_t>(nd, 3));
    for (std::size_t a = 0; a < org.size(); ++a) {
      if (!std::isfinite(org[a])) throw InputError(path + ": Offset: not finite on axis " + std::to_string(a));
      volume.originMm[static_cast<int>(a)] = org[a];
    }
  }
  if (const std::string* m = field(h, {"TransformMatrix", "Rotation", "Orientation"})) {
    const auto mat = numbers(path, "TransformMatrix", *m, nd * nd);
    // The file lists, one after another, the world direction of each index axis.
    glm::dmat3 dir(1.0);
    for (std::size_t axis = 0; axis < std::min<std::size_t>(nd, 3); ++axis)
      for (std::size_t r = 0; r < std::min<std::size_t>(nd, 3); ++r) {
        if (!std::isfinite(mat[axis * nd + r])) throw InputError(path + ": TransformMatrix: not finite");
        dir[static_cast<int>(axis)][static_cast<int>(r)] = mat[axis * nd + r];
      }
    if (std::abs(glm::determinant(dir)) < 1e-6) throw InputError(path + ": TransformMatrix: singular (determinant ~ 0)");
    volume.direction = dir;
  }
  if (const std::string* ch = field(h, {"ElementNumberOfChannels"}); ch && parseInteger(trim(*ch), path + ": ElementNumberOfChannels") != 1)
    throw InputError(path + ": ElementNumberOfChannels: " + *ch + ", expected 1 (scalar images only)");
  const std::string* typeText = field(h, {"ElementType"});
  if (!typeText) throw InputError(path + ": missing field ElementType");
  const ElementType type = parseElementType(path, *typeText);
  if (!boolField(h, "BinaryData", true)) throw InputError(path + ": BinaryData: False, only binary data are supported");
  const bool msb = boolField(h, "BinaryDataByteOrderMSB", false) || boolField(h, "ElementByteOrderMSB", false);
  const bool compressed = boolField(h, "CompressedData", false);

  const std::uint64_t count = checkedMul(checkedMul(static_cast<std::uint64_t>(volume.dims[0]), static_cast<std::uint64_t>(volume.dims[1]), path, "DimSize"),
                                         static_cast<std::uint64_t>(volume.dims[2]), path, "DimSize");
  const std::uint64_t rawBytes = checkedMul(count, elementTypeBytes(type), path, "DimSize x element size");
  checkAllocation(limits, std::max<std::uint64_t>(rawBytes, count * 2), path, "DimSize");

  // Where the voxels are: after the header (LOCAL) or in a file beside it.
  const std::string dataFile = *field(h, {"ElementDataFile"});
  std::string dataPath = path;
  std::uint64_t dataOffset = h.dataOffset;
  std::uint64_t dataFileSize = fileSize;
  if (lowercase(dataFile) != "local") {
    if (dataFile.find('%') != std::string::npos || lowercase(dataFile).starts_with("list"))
      throw InputError(path + ": ElementDataFile: '" + dataFile.substr(0, 60) + "': file lists and patterns are not supported");
    dataPath = (std::filesystem::path(path).parent_path() / dataFile).string();
    try {
      dataFileSize = regularFileSize(dataPath);
    } catch (const InputError& e) {
      throw InputError(path + ": ElementDataFile: " + e.what());
    }
    dataOffset = 0;
    f.reset(std::fopen(dataPath.c_str(), "rb"));
    if (!f) throw InputError(dataPath + ": cannot open: " + std::strerror(errno));
  }
  if (const std::string* hs = field(h, {"HeaderSize"}); hs && lowercase(dataFile) != "local") {
    const std::int64_t skip = parseInteger(trim(*hs), path + ": HeaderSize");
    if (skip == -1) {
      if (compressed) throw InputError(path + ": HeaderSize: -1 cannot be combined with CompressedData");
      if (rawBytes > dataFileSize) throw InputError(dataPath + ": holds " + std::to_string(dataFileSize) + " bytes, DimSize needs " + std::to_string(rawBytes));
      dataOffset = dataFileSize - rawBytes;
    } else if (skip >= 0) {
      dataOffset = static_cast<std::uint64_t>(skip);
    } else {
      throw InputError(path + ": HeaderSize: " + *hs + ", expected >= 0 or -1");
    }
  }
  if (dataOffset > dataFileSize) throw InputError(dataPath + ": data offset " + std::to_string(dataOffset) + " is past the end of the file");
  const std::uint64_t available = dataFileSize - dataOffset;
  if (std::fseek(f.get(), static_cast<long>(dataOffset), SEEK_SET) != 0)
    throw InputError(dataPath + ": cannot seek to byte " + std::to_string(dataOffset));

  std::uint64_t compressedBytes = available;
  if (compressed) {
    if (const std::string* cs = field(h, {"CompressedDataSize"})) {
      const std::int64_t claimed = parseInteger(trim(*cs), path + ": CompressedDataSize");
      if (claimed <= 0) throw InputError(path + ": CompressedDataSize: " + *cs + ", expected > 0");
      if (static_cast<std::uint64_t>(claimed) > available)
        throw InputError(path + ": CompressedDataSize: " + *cs + " bytes, but only " + std::to_string(available) +
                         " bytes follow the header (truncated file?)");
      compressedBytes = static_cast<std::uint64_t>(claimed);
    }
    if (rawBytes / limits.maxInflateRatio > compressedBytes)
      throw InputError(path + ": DimSize: " + std::to_string(rawBytes) + " bytes cannot come from " +
                       std::to_string(compressedBytes) + " compressed bytes (zlib expands at most ~1032x)");
  } else if (rawBytes > available) {
    throw InputError(path + ": truncated data: DimSize needs " + std::to_string(rawBytes) + " bytes of " +
                     elementTypeName(type) + ", the file holds " + std::to_string(available) + " after the header");
  }

  std::unique_ptr<void, FreeDeleter> buffer(allocateConversionBuffer(type, count));
  auto* out = static_cast<std::uint8_t*>(buffer.get());
  constexpr std::size_t kChunk = 1 << 22;
  if (compressed) {
    std::vector<std::uint8_t> staging(std::min<std::uint64_t>(1 << 18, compressedBytes));  // small: it adds to the load peak
    std::uint64_t left = compressedBytes;
    inflateStreamInto(
        [&](const std::uint8_t*& chunk) -> std::size_t {
          const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(left, staging.size()));
          const std::size_t got = want ? std::fread(staging.data(), 1, want, f.get()) : 0;
          left -= got;
          chunk = staging.data();
          if (progress) progress(1.0 - static_cast<double>(left) / static_cast<double>(compressedBytes));
          return got;
        },
        out, rawBytes, dataPath + ": voxel data");
  } else {
    for (std::uint64_t done = 0; done < rawBytes;) {
      const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(rawBytes - done, kChunk));
      const std::size_t got = std::fread(out + done, 1, want, f.get());
      if (got != want) throw InputError(dataPath + ": read failed at byte " + std::to_string(dataOffset + done + got));
      done += got;
      if (progress) progress(static_cast<double>(done) / static_cast<double>(rawBytes));
    }
  }
  if (msb != (std::endian::native == std::endian::big)) byteSwapElements(out, count, elementTypeBytes(type));
  try {
    adoptAndQuantize(volume, buffer.release(), type, count);
  } catch (const InputError& e) {
    throw withContext(path, e);
  }
  return volume;
}

ElementType exactElementType(const Volume& v) {
  const bool integral = v.valueScale == 1.0 && v.valueOffset == std::floor(v.valueOffset);
  if (!integral) return ElementType::Float32;
  const double lo = v.valueMin(), hi = v.valueMax();
  if (lo >= 0 && hi <= 255) return ElementType::UInt8;
  if (lo >= -128 && hi <= 127) return ElementType::Int8;
  if (lo >= 0 && hi <= 65535) return ElementType::UInt16;
  if (lo >= -32768 && hi <= 32767) return ElementType::Int16;
  return ElementType::Int32;
}

namespace {

// The values in the file's element type, a slice at a time (a whole float copy of a large
// volume would be twice the volume).
template <typename T>
void forEachSliceOfValues(const Volume& v, const std::function<void(const char*, std::size_t)>& take) {
  const auto s = v.stored();
  const auto sliceVoxels = static_cast<std::size_t>(v.dims[0] * v.dims[1]);
  std::vector<T> slice(sliceVoxels);
  for (std::size_t start = 0; start < s.size(); start += sliceVoxels) {
    const std::size_t n = std::min(sliceVoxels, s.size() - start);
    for (std::size_t i = 0; i < n; ++i) slice[i] = static_cast<T>(v.toValue(s[start + i]));
    take(reinterpret_cast<const char*>(slice.data()), n * sizeof(T));
  }
}

void forEachSliceOfBytes(const Volume& v, ElementType type, const std::function<void(const char*, std::size_t)>& take) {
  switch (type) {
    case ElementType::UInt8: return forEachSliceOfValues<std::uint8_t>(v, take);
    case ElementType::Int8: return forEachSliceOfValues<std::int8_t>(v, take);
    case ElementType::UInt16: return forEachSliceOfValues<std::uint16_t>(v, take);
    case ElementType::Int16: return forEachSliceOfValues<std::int16_t>(v, take);
    case ElementType::Int32: return forEachSliceOfValues<std::int32_t>(v, take);
    default: return forEachSliceOfValues<float>(v, take);
  }
}

std::string fmt(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  return buf;
}

}  // namespace

void writeMetaImage(const std::string& path, const Volume& v, bool compress) {
  const ElementType type = exactElementType(v);
  std::string compressed;
  if (compress) {
    Deflater deflater;
    forEachSliceOfBytes(v, type, [&](const char* p, std::size_t n) { deflater.add(reinterpret_cast<const std::uint8_t*>(p), n); });
    compressed = deflater.finish();
  }
  const auto writeData = [&](std::ostream& out) {
    if (compress) out.write(compressed.data(), static_cast<std::streamsize>(compressed.size()));
    else forEachSliceOfBytes(v, type, [&](const char* p, std::size_t n) { out.write(p, static_cast<std::streamsize>(n)); });
  };
  std::ostringstream header;
  header << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n";
  header << "CompressedData = " << (compress ? "True" : "False") << "\n";
  if (compress) header << "CompressedDataSize = " << compressed.size() << "\n";
  header << "TransformMatrix =";
  for (int axis = 0; axis < 3; ++axis)
    for (int r = 0; r < 3; ++r) header << " " << fmt(v.direction[axis][r]);
  header << "\nOffset = " << fmt(v.originMm.x) << " " << fmt(v.originMm.y) << " " << fmt(v.originMm.z) << "\n";
  header << "CenterOfRotation = 0 0 0\n";
  header << "ElementSpacing = " << fmt(v.spacingMm.x) << " " << fmt(v.spacingMm.y) << " " << fmt(v.spacingMm.z) << "\n";
  header << "DimSize = " << v.dims[0] << " " << v.dims[1] << " " << v.dims[2] << "\n";
  header << "ElementType = " << metaTypeName(type) << "\n";
  const bool detached = lowercaseExtension(path) == ".mhd";
  const std::string rawName = std::filesystem::path(path).stem().string() + ".raw";
  header << "ElementDataFile = " << (detached ? rawName : "LOCAL") << "\n";
  if (detached) {
    const std::string rawPath = (std::filesystem::path(path).parent_path() / rawName).string();
    writeFileAtomically(rawPath, writeData);
    writeFileAtomically(path, [&](std::ostream& out) { out << header.str(); });
    return;
  }
  writeFileAtomically(path, [&](std::ostream& out) {
    out << header.str();
    writeData(out);
  });
}

}  // namespace tc
