#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "model/volume.h"

namespace tc {
namespace {

template <typename T>
Volume fromValues(const std::vector<T>& values, ElementType type, std::array<std::int64_t, 3> dims) {
  Volume v;
  v.dims = dims;
  void* buffer = allocateConversionBuffer(type, values.size());
  std::memcpy(buffer, values.data(), values.size() * sizeof(T));
  adoptAndQuantize(v, buffer, type, values.size());
  return v;
}

TEST(Volume, Int16ValuesMapBackExactly) {
  const std::vector<std::int16_t> values = {-1024, -1, 0, 1, 3071, 32767, -32768, 12};
  const Volume v = fromValues(values, ElementType::Int16, {8, 1, 1});
  for (std::size_t i = 0; i < values.size(); ++i)
    EXPECT_EQ(v.toValue(v.stored()[i]), values[i]) << "voxel " << i << ": " << v.describe();
  EXPECT_EQ(v.quantizationErrorMax, 0.0);
}

TEST(Volume, UInt8ConvertsInPlaceBackwards) {
  std::vector<std::uint8_t> values(1000);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<std::uint8_t>((i * 37) % 256);
  const Volume v = fromValues(values, ElementType::UInt8, {10, 10, 10});
  for (std::size_t i = 0; i < values.size(); ++i) ASSERT_EQ(v.toValue(v.stored()[i]), values[i]) << "voxel " << i;
}

TEST(Volume, IntegralFloatsAreExact) {
  const std::vector<float> values = {0, 5, 580, 17, 300};
  const Volume v = fromValues(values, ElementType::Float32, {5, 1, 1});
  EXPECT_EQ(v.valueScale, 1.0);
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(v.toValue(v.stored()[i]), values[i]);
}

TEST(Volume, FloatQuantizationErrorIsReportedAndBounded) {
  std::vector<float> values(4096);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(std::sin(0.01 * static_cast<double>(i)) * 1234.5);
  const Volume v = fromValues(values, ElementType::Float32, {16, 16, 16});
  double worst = 0;
  for (std::size_t i = 0; i < values.size(); ++i) worst = std::max(worst, std::abs(v.toValue(v.stored()[i]) - values[i]));
  EXPECT_NEAR(worst, v.quantizationErrorMax, 1e-9) << "reported error must be the true maximum";
  EXPECT_LE(worst, 0.5 * v.valueScale + 1e-9) << "half a quantization step at most";
}

TEST(Volume, NanAndInfVoxelsAreCountedAndMappedToTheExtremes) {
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> values = {1.5f, std::nanf(""), inf, -inf, 7.25f, 3.0f};
  const Volume v = fromValues(values, ElementType::Float32, {6, 1, 1});
  EXPECT_EQ(v.nonFiniteCount, 3u);
  EXPECT_NEAR(v.valueMin(), 1.5, 1e-9);
  EXPECT_NEAR(v.valueMax(), 7.25, 1e-9);
  EXPECT_EQ(v.stored()[1], 0) << "NaN shows as the minimum";
  EXPECT_EQ(v.stored()[2], v.storedMax) << "+Inf shows as the maximum";
  EXPECT_EQ(v.stored()[3], 0) << "-Inf shows as the minimum";
}

TEST(Volume, AllNanVolumeIsBlankNotACrash) {
  const std::vector<float> values(8, std::nanf(""));
  const Volume v = fromValues(values, ElementType::Float32, {2, 2, 2});
  EXPECT_EQ(v.nonFiniteCount, 8u);
  EXPECT_EQ(v.storedMax, 0);
}

TEST(Volume, TrilinearSamplingInterpolatesAndClampsAtTheRim) {
  const std::vector<std::uint16_t> values = {0, 100, 200, 300, 400, 500, 600, 700};
  const Volume v = fromValues(values, ElementType::UInt16, {2, 2, 2});
  EXPECT_NEAR(v.sampleStored({0.5, 0.5, 0.5}), 350.0, 1e-4);
  EXPECT_NEAR(v.sampleStored({1, 0, 0}), 100.0, 1e-4);
  EXPECT_NEAR(v.sampleStored({-0.5, 0, 0}), 0.0, 1e-4) << "half a voxel outside repeats the edge";
  EXPECT_NEAR(v.sampleStored({1.5, 1, 1}), 700.0, 1e-4);
}

TEST(Volume, OneVoxelVolumeSamplesItsValue) {
  const std::vector<std::uint16_t> values = {42};
  const Volume v = fromValues(values, ElementType::UInt16, {1, 1, 1});
  EXPECT_NEAR(v.sampleValue({0.3, -0.2, 0.4}), 42.0, 1e-9);
}

TEST(Volume, FlippedAnisotropicIndexWorldRoundTrip) {
  Volume v;
  v.dims = {10, 20, 5};
  v.spacingMm = {0.4, 0.4, 3.0};
  v.originMm = {-156.4, -24.6, 7.0};
  v.direction = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
  const glm::dvec3 idx(3.25, 7.5, 2.0);
  const glm::dvec3 w = v.worldFromIndex(idx);
  EXPECT_NEAR(w.x, -156.4 - 3.25 * 0.4, 1e-9);
  EXPECT_NEAR(w.z, 7.0 + 6.0, 1e-9);
  const glm::dvec3 back = v.indexFromWorld(w);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(back[a], idx[a], 1e-9);
}

}  // namespace
}  // namespace tc
