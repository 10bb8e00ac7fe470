#include "volume.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>

#include "input_error.h"
#include "trilinear.h"

namespace tc {

const char* elementTypeName(ElementType type) {
  switch (type) {
    case ElementType::UInt8: return "uint8";
    case ElementType::Int8: return "int8";
    case ElementType::UInt16: return "uint16";
    case ElementType::Int16: return "int16";
    case ElementType::UInt32: return "uint32";
    case ElementType::Int32: return "int32";
    case ElementType::UInt64: return "uint64";
    case ElementType::Int64: return "int64";
    case ElementType::Float32: return "float32";
    case ElementType::Float64: return "float64";
  }
  return "?";
}

std::size_t elementTypeBytes(ElementType type) {
  switch (type) {
    case ElementType::UInt8:
    case ElementType::Int8: return 1;
    case ElementType::UInt16:
    case ElementType::Int16: return 2;
    case ElementType::UInt32:
    case ElementType::Int32:
    case ElementType::Float32: return 4;
    case ElementType::UInt64:
    case ElementType::Int64:
    case ElementType::Float64: return 8;
  }
  return 1;
}

float Volume::sampleStored(const glm::dvec3& index) const {
  std::int64_t i0[3], step[3];
  float f[3];
  const std::int64_t stride[3] = {1, dims[0], dims[0] * dims[1]};
  for (int a = 0; a < 3; ++a) {
    const double c = std::clamp(index[a], 0.0, static_cast<double>(dims[a] - 1));
    i0[a] = static_cast<std::int64_t>(c);  // c >= 0: truncation is the floor
    step[a] = i0[a] + 1 < dims[a] ? stride[a] : 0;
    f[a] = static_cast<float>(c - static_cast<double>(i0[a]));
  }
  const std::uint16_t* c = voxels.get() + i0[0] + stride[1] * i0[1] + stride[2] * i0[2];
  return trilinearCell(c, step[0], step[1], step[2], f[0], f[1], f[2]);
}

void Volume::updateStoredRange() {
  const auto s = stored();
  if (s.empty()) {
    storedMin = storedMax = 0;
    return;
  }
  const auto [lo, hi] = std::minmax_element(s.begin(), s.end());
  storedMin = *lo;
  storedMax = *hi;
}

std::string Volume::describe() const {
  std::ostringstream out;
  out << dims[0] << "x" << dims[1] << "x" << dims[2] << " spacing " << spacingMm.x << ","
      << spacingMm.y << "," << spacingMm.z << " mm, " << elementTypeName(sourceType)
      << ", value = " << valueOffset << " + " << valueScale << " * stored";
  return out.str();
}

namespace {

template <typename T>
T loadElement(const unsigned char* bytes, std::uint64_t i) {
  T v;
  std::memcpy(&v, bytes + i * sizeof(T), sizeof(T));
  return v;
}

inline void storeStored(unsigned char* bytes, std::uint64_t i, std::uint16_t v) {
  std::memcpy(bytes + i * 2, &v, 2);
}

template <typename T>
void quantizeTyped(Volume& volume, unsigned char* bytes, std::uint64_t count) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  bool allIntegral = true;
  std::uint64_t nonFinite = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const double v = static_cast<double>(loadElement<T>(bytes, i));
    if (!std::isfinite(v)) {
      ++nonFinite;
      continue;
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    if constexpr (!std::is_integral_v<T>) allIntegral = allIntegral && v == std::floor(v);
  }
  if (nonFinite == count) lo = hi = 0.0;  // all NaN/Inf: a blank volume, counted below
  // Beyond a quarter of double's range, offset + scale * 65535 (or hi - lo) may overflow.
  constexpr double kLargest = std::numeric_limits<double>::max() / 4;
  if (!(std::abs(lo) <= kLargest && std::abs(hi) <= kLargest)) {
    std::ostringstream what;
    what << "voxel values span " << lo << " to " << hi << "; magnitudes above " << kLargest << " are not supported";
    throw InputError(what.str());
  }

  // Unsigned 16-bit-range integers are stored as they are; other integral data shift by their
  // minimum; anything else is mapped linearly onto 0..65535.
  double offset = allIntegral && lo >= 0.0 && hi <= 65535.0 ? 0.0 : lo;
  double scale = 1.0;
  if (!(allIntegral && hi - lo <= 65535.0) && hi > lo) scale = (hi - lo) / 65535.0;
  // A range of a few denormals gives a scale that underflows (and 0 * inf = NaN below): such
  // values are all the same to 1e-300, so store them as equal.
  if (!std::isfinite(1.0 / scale)) scale = 1.0;
  const double invScale = 1.0 / scale;
  const double topStored = std::round((hi - offset) * invScale);

  double maxError = 0.0;
  const auto convert = [&](std::uint64_t i) {
    const double v = static_cast<double>(loadElement<T>(bytes, i));
    double q;
    if (std::isnan(v)) {
      q = 0.0;
    } else if (std::isinf(v)) {
      q = v > 0 ? topStored : 0.0;
    } else {
      q = std::clamp(std::round((v - offset) * invScale), 0.0, 65535.0);
      maxError = std::max(maxError, std::abs(v - (offset + scale * q)));
    }
    storeStored(bytes, i, static_cast<std::uint16_t>(q));
  };
  // Writing element i (2 bytes at 2i) never overwrites an unread source element: forwards for
  // elements of 2 bytes or more, backwards for 1-byte elements.
  if constexpr (sizeof(T) >= 2) {
    for (std::uint64_t i = 0; i < count; ++i) convert(i);
  } else {
    for (std::uint64_t i = count; i-- > 0;) convert(i);
  }
  volume.valueOffset = offset;
  volume.valueScale = scale;
  volume.quantizationErrorMax = maxError;
  volume.nonFiniteCount = nonFinite;
}

}  // namespace

void* allocateConversionBuffer(ElementType type, std::uint64_t count) {
  const std::uint64_t bytes = std::max<std::uint64_t>(count * std::max<std::size_t>(elementTypeBytes(type), 2), 2);
  void* p = std::malloc(bytes);
  if (!p) throw std::bad_alloc();
  return p;
}

void adoptAndQuantize(Volume& volume, void* buffer, ElementType type, std::uint64_t count) {
  auto* bytes = static_cast<unsigned char*>(buffer);
  try {
    switch (type) {
      case ElementType::UInt8: quantizeTyped<std::uint8_t>(volume, bytes, count); break;
      case ElementType::Int8: quantizeTyped<std::int8_t>(volume, bytes, count); break;
      case ElementType::UInt16: quantizeTyped<std::uint16_t>(volume, bytes, count); break;
      case ElementType::Int16: quantizeTyped<std::int16_t>(volume, bytes, count); break;
      case ElementType::UInt32: quantizeTyped<std::uint32_t>(volume, bytes, count); break;
      case ElementType::Int32: quantizeTyped<std::int32_t>(volume, bytes, count); break;
      case ElementType::UInt64: quantizeTyped<std::uint64_t>(volume, bytes, count); break;
      case ElementType::Int64: quantizeTyped<std::int64_t>(volume, bytes, count); break;
      case ElementType::Float32: quantizeTyped<float>(volume, bytes, count); break;
      case ElementType::Float64: quantizeTyped<double>(volume, bytes, count); break;
    }
  } catch (...) {
    std::free(buffer);  // the buffer was handed over: do not leak it with the error
    throw;
  }
  // Shrinking a large block is done in place by glibc (mremap), so no second copy is made.
  void* shrunk = std::realloc(buffer, std::max<std::uint64_t>(count * 2, 2));
  volume.voxels.reset(static_cast<std::uint16_t*>(shrunk ? shrunk : buffer));
  volume.sourceType = type;
  volume.updateStoredRange();
}

double volumePercentile(const Volume& v, double fraction) {
  std::vector<std::uint64_t> histogram(65536, 0);
  for (std::uint16_t s : v.stored()) ++histogram[s];
  const auto target = static_cast<std::uint64_t>(fraction * static_cast<double>(v.voxelCount()));
  std::uint64_t seen = 0;
  for (std::size_t s = 0; s < histogram.size(); ++s) {
    seen += histogram[s];
    if (seen > target) return v.toValue(static_cast<double>(s));
  }
  return v.valueMax();
}

double volumeOtsuThreshold(const Volume& v) {
  std::vector<std::uint64_t> histogram(65536, 0);
  for (std::uint16_t s : v.stored()) ++histogram[s];
  double total = 0, sumAll = 0;
  for (std::size_t s = 0; s < histogram.size(); ++s) total += static_cast<double>(histogram[s]), sumAll += static_cast<double>(s) * static_cast<double>(histogram[s]);
  double below = 0, sumBelow = 0, best = -1;
  std::size_t first = 0, last = 0;  // class one: stored values <= split; the best splits' range
  for (std::size_t s = 0; s + 1 < histogram.size(); ++s) {
    below += static_cast<double>(histogram[s]);
    sumBelow += static_cast<double>(s) * static_cast<double>(histogram[s]);
    const double above = total - below;
    if (below <= 0 || above <= 0) continue;
    const double d = sumBelow / below - (sumAll - sumBelow) / above;
    const double between = below * above * d * d;
    if (between > best * (1 + 1e-12)) best = between, first = last = s;
    else if (between >= best * (1 - 1e-12)) last = s;
  }
  // Every split across an empty stretch of the histogram is as good: take its middle.
  return v.toValue(0.5 * static_cast<double>(first + last));
}

double volumeMedianAbsoluteDeviation(const Volume& v) {
  std::vector<std::uint64_t> histogram(65536, 0);
  for (std::uint16_t s : v.stored()) ++histogram[s];
  const auto half = static_cast<std::uint64_t>(0.5 * static_cast<double>(v.voxelCount()));
  std::uint64_t seen = 0;
  std::size_t median = 0;
  for (; median + 1 < histogram.size(); ++median)
    if ((seen += histogram[median]) > half) break;
  // Deviations grow outwards from the median: take bins from both sides, nearest first.
  std::int64_t lo = static_cast<std::int64_t>(median), hi = lo + 1;
  seen = 0;
  while (true) {
    const std::int64_t dLo = static_cast<std::int64_t>(median) - lo, dHi = hi - static_cast<std::int64_t>(median);
    const bool takeLo = lo >= 0 && (hi >= 65536 || dLo <= dHi);
    if (!takeLo && hi >= 65536) return 0;
    seen += histogram[static_cast<std::size_t>(takeLo ? lo-- : hi++)];
    if (seen > half) return std::abs(v.valueScale) * static_cast<double>(takeLo ? dLo : dHi);
  }
}

Volume withGridOf(const Volume& grid) {
  Volume v;
  v.dims = grid.dims;
  v.spacingMm = grid.spacingMm;
  v.originMm = grid.originMm;
  v.direction = grid.direction;
  return v;
}

namespace {

template <class T>
Volume onGrid(const Volume& grid, std::span<const T> values, ElementType type) {
  Volume v = withGridOf(grid);
  if (values.size() != v.voxelCount()) throw std::invalid_argument("volumeOnGrid: " + std::to_string(values.size()) + " values for " + std::to_string(v.voxelCount()) + " voxels");
  void* buffer = allocateConversionBuffer(type, v.voxelCount());
  std::copy(values.begin(), values.end(), static_cast<T*>(buffer));
  adoptAndQuantize(v, buffer, type, v.voxelCount());
  return v;
}
}  // namespace

Volume volumeOnGrid(const Volume& grid, std::span<const float> values) { return onGrid(grid, values, ElementType::Float32); }
Volume volumeOnGrid(const Volume& grid, std::span<const std::uint8_t> values) { return onGrid(grid, values, ElementType::UInt8); }

Volume volumeCopy(const Volume& volume) {
  Volume v = withGridOf(volume);
  v.valueOffset = volume.valueOffset;
  v.valueScale = volume.valueScale;
  v.sourceType = volume.sourceType;
  v.quantizationErrorMax = volume.quantizationErrorMax;
  v.nonFiniteCount = volume.nonFiniteCount;
  v.storedMin = volume.storedMin;
  v.storedMax = volume.storedMax;
  v.vectors = volume.vectors;
  v.voxels.reset(static_cast<std::uint16_t*>(std::malloc(volume.voxelCount() * sizeof(std::uint16_t))));
  if (!v.voxels && volume.voxelCount()) throw std::bad_alloc();
  std::copy(volume.stored().begin(), volume.stored().end(), v.stored().begin());
  return v;
}

}  // namespace tc
