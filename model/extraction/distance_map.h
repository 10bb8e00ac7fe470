#pragma once
// The inside distance map of extraction, compactly.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tc {

// A distance in mm per voxel, in 16 bits (a 256th of the smallest spacing, up to 256 voxels):
// half the bytes of a float map, for the largest volumes' memory budget.
class DistanceMap {
 public:
  DistanceMap(std::size_t voxels, double smallestSpacingMm) : q_(voxels, 0), unitMm_(smallestSpacingMm / 256.0) {}
  float operator[](std::size_t i) const { return static_cast<float>(q_[i] * unitMm_); }
  void set(std::size_t i, double mm) { q_[i] = static_cast<std::uint16_t>(std::min(65535.0, std::round(mm / unitMm_))); }
  std::size_t size() const { return q_.size(); }

 private:
  std::vector<std::uint16_t> q_;
  double unitMm_;
};

}  // namespace tc
