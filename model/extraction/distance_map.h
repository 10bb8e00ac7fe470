#pragma once
// The inside distance map of extraction, compactly.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace tc {

// A distance in mm per voxel of a mask, in 16 bits (a 256th of the smallest spacing, up to 256
// voxels), kept only in the runs of 4096 voxels that hold a mask voxel: vessels fill a few per
// cent of a volume, so the largest volumes' map costs a fraction of a full 16-bit copy. Every
// voxel outside those runs reads 0, as a voxel outside the mask does.
class DistanceMap {
 public:
  DistanceMap(const std::vector<std::uint8_t>& mask, double smallestSpacingMm)
      : size_(mask.size()), runs_((mask.size() + kRun - 1) / kRun), unitMm_(smallestSpacingMm / 256.0) {
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      const auto first = mask.begin() + static_cast<std::ptrdiff_t>(r * kRun), last = mask.begin() + static_cast<std::ptrdiff_t>(std::min(size_, (r + 1) * kRun));
      if (std::any_of(first, last, [](std::uint8_t m) { return m != 0; })) runs_[r] = std::make_unique<std::uint16_t[]>(kRun);
    }
  }
  float operator[](std::size_t i) const {
    const std::uint16_t* run = runs_[i / kRun].get();
    return run ? static_cast<float>(run[i % kRun] * unitMm_) : 0.0f;
  }
  // Only a voxel of the mask given to the constructor keeps its distance.
  void set(std::size_t i, double mm) {
    if (std::uint16_t* run = runs_[i / kRun].get()) run[i % kRun] = static_cast<std::uint16_t>(std::min(65535.0, std::round(mm / unitMm_)));
  }
  std::size_t size() const { return size_; }

 private:
  static constexpr std::size_t kRun = 4096;
  std::size_t size_;
  std::vector<std::unique_ptr<std::uint16_t[]>> runs_;  // zero-initialised where allocated
  double unitMm_;
};

}  // namespace tc
