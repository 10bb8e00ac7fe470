#pragma once
// A scalar image volume held once, compactly: 16-bit stored values with an exact linear map
// back to the source's units (value = valueOffset + valueScale * stored).
//
// Index order: x fastest, linear index = x + nx * (y + ny * z).
// Index space: voxel centres at integer coordinates; the volume box is [-0.5, n - 0.5] per axis.
// World frame: physical millimetres as ITK defines them (LPS):
//   world = originMm + direction * (spacingMm (.) index), direction's columns are the axes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace tc {

struct FreeDeleter {
  void operator()(void* p) const noexcept { std::free(p); }
};

// The source's element type, kept for `info` and for writers.
enum class ElementType { UInt8, Int8, UInt16, Int16, UInt32, Int32, UInt64, Int64, Float32, Float64 };
const char* elementTypeName(ElementType type);
std::size_t elementTypeBytes(ElementType type);

struct Volume {
  std::array<std::int64_t, 3> dims{0, 0, 0};
  glm::dvec3 spacingMm{1.0};
  glm::dvec3 originMm{0.0};
  glm::dmat3 direction{1.0};

  // The one copy of the voxels; malloc'd so that loaders can convert in place and shrink.
  std::unique_ptr<std::uint16_t[], FreeDeleter> voxels;

  double valueOffset = 0.0;
  double valueScale = 1.0;
  ElementType sourceType = ElementType::UInt16;
  double quantizationErrorMax = 0.0;  // in source units; 0 when the map is exact
  std::uint16_t storedMin = 0, storedMax = 0;
  std::uint64_t nonFiniteCount = 0;  // NaN -> minimum, +-Inf -> maximum/minimum at load

  // Optional 3-component vector field (e.g. PC-MRA velocity), x,y,z per voxel; empty if none.
  std::vector<float> vectors;

  std::uint64_t voxelCount() const {
    return static_cast<std::uint64_t>(dims[0]) * static_cast<std::uint64_t>(dims[1]) *
           static_cast<std::uint64_t>(dims[2]);
  }
  std::span<const std::uint16_t> stored() const { return {voxels.get(), voxelCount()}; }
  std::span<std::uint16_t> stored() { return {voxels.get(), voxelCount()}; }
  std::uint64_t bytesHeld() const {
    return voxelCount() * sizeof(std::uint16_t) + vectors.size() * sizeof(float) + sizeof(Volume);
  }

  double toValue(double storedValue) const { return valueOffset + valueScale * storedValue; }
  double toStored(double value) const { return (value - valueOffset) / valueScale; }
  double valueMin() const { return toValue(storedMin); }
  double valueMax() const { return toValue(storedMax); }

  glm::dmat3 worldFromIndexLinear() const {
    return direction * glm::dmat3(glm::dvec3(spacingMm.x, 0, 0), glm::dvec3(0, spacingMm.y, 0),
                                  glm::dvec3(0, 0, spacingMm.z));
  }
  glm::dvec3 worldFromIndex(const glm::dvec3& index) const {
    return originMm + worldFromIndexLinear() * index;
  }
  glm::dvec3 indexFromWorld(const glm::dvec3& world) const {
    return glm::inverse(worldFromIndexLinear()) * (world - originMm);
  }
  bool containsIndex(const glm::dvec3& index) const {
    for (int a = 0; a < 3; ++a)
      if (!(index[a] >= -0.5 && index[a] <= static_cast<double>(dims[a]) - 0.5)) return false;
    return true;
  }

  std::uint16_t at(std::int64_t x, std::int64_t y, std::int64_t z) const {
    return voxels[static_cast<std::size_t>(x + dims[0] * (y + dims[1] * z))];
  }
  // Trilinear interpolation of stored values at a continuous index; coordinates are clamped to
  // the voxel centres [0, n - 1] so that the half-voxel rim of the box repeats the edge.
  float sampleStored(const glm::dvec3& index) const;
  // The same, in the source's units.
  double sampleValue(const glm::dvec3& index) const { return toValue(sampleStored(index)); }

  // Recomputes storedMin/storedMax from the voxels.
  void updateStoredRange();
  std::string describe() const;  // one line for test messages
};

// Converts a buffer of `count` source elements, in native byte order at the start of `buffer`,
// into 16-bit stored values in place and fills the value map of `volume`.
// `buffer` must hold at least max(count * bytes(type), count * 2) bytes; on return it is shrunk
// to count * 2 bytes and owned by the volume. This keeps the load peak at about
// max(bytes(type), 2) bytes per voxel. Throws InputError (the buffer freed) when a finite value
// exceeds a quarter of double's range (e.g. -1e308), where the value map would overflow.
void adoptAndQuantize(Volume& volume, void* buffer, ElementType type, std::uint64_t count);

// Allocates a conversion buffer for adoptAndQuantize (throws std::bad_alloc on failure).
void* allocateConversionBuffer(ElementType type, std::uint64_t count);

// A volume on `grid`'s grid (dims, spacing, origin, direction) holding `values`, one per voxel, x
// fastest: a derived image (vesselness, a mask) stored like a loaded one.
Volume volumeOnGrid(const Volume& grid, std::span<const float> values);
Volume volumeOnGrid(const Volume& grid, std::span<const std::uint8_t> values);

// A volume on `grid`'s grid (size, spacing, origin, direction) with no voxels yet.
Volume withGridOf(const Volume& grid);

// A copy of `volume`: its grid, value map and stored values (the voxels are not copyable, on
// purpose; this is the one explicit copy). Throws std::bad_alloc.
Volume volumeCopy(const Volume& volume);

// Value percentile (0..1) of the whole volume, from a histogram of the stored values.
double volumePercentile(const Volume& volume, double fraction);
// Otsu's threshold of the whole volume (value units): the value that best splits its histogram
// of stored values into two classes (the largest between-class variance; the middle of an empty
// stretch where every split there is as good); the lowest value for a volume of one value.
double volumeOtsuThreshold(const Volume& volume);
// The median of |value - median| over the whole volume (value units).
double volumeMedianAbsoluteDeviation(const Volume& volume);

}  // namespace tc
