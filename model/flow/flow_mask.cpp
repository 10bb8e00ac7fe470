#include "model/flow/flow_mask.h"

#include <cmath>
#include <stdexcept>

namespace tc {

FlowMask::FlowMask(const FieldGrid& grid, std::vector<std::uint8_t> inside)
    : grid_(grid), inside_(std::move(inside)), indexFromWorld_(glm::inverse(grid.worldFromIndexLinear())) {
  if (inside_.size() != grid.voxelCount()) throw std::invalid_argument("FlowMask: one flag per voxel expected");
  for (std::size_t i = 0; i < inside_.size(); ++i)
    if (inside_[i]) insideVoxels_.push_back(static_cast<std::uint32_t>(i));
}

FlowMask FlowMask::above(const Volume& v, double threshold) {
  std::vector<std::uint8_t> in(v.voxelCount());
  const double stored = v.toStored(threshold);
  const auto s = v.stored();
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = s[i] > stored;
  return FlowMask(FieldGrid::of(v), std::move(in));
}

FlowMask FlowMask::within(const std::vector<std::uint8_t>& inside) const {
  std::vector<std::uint8_t> both(inside_.size());
  for (std::size_t i = 0; i < both.size() && i < inside.size(); ++i) both[i] = inside_[i] && inside[i];
  return FlowMask(grid_, std::move(both));
}

double FlowMask::insideVolumeMm3() const {
  return static_cast<double>(insideVoxels_.size()) * std::abs(glm::determinant(grid_.worldFromIndexLinear()));
}

bool FlowMask::contains(const glm::dvec3& worldMm) const {
  if (inside_.empty()) return false;
  const glm::dvec3 i = indexFromWorld_ * (worldMm - grid_.originMm);
  std::int64_t c[3];
  for (int a = 0; a < 3; ++a) {
    const double r = std::floor(i[a] + 0.5);
    if (!(r >= 0 && r < static_cast<double>(grid_.dims[a]))) return false;
    c[a] = static_cast<std::int64_t>(r);
  }
  return inside_[static_cast<std::size_t>(c[0] + grid_.dims[0] * (c[1] + grid_.dims[1] * c[2]))] != 0;
}

glm::dvec3 FlowMask::randomPoint(DeterministicRandom& random) const {
  const std::size_t k = std::min(insideVoxels_.size() - 1, static_cast<std::size_t>(random.uniform() * static_cast<double>(insideVoxels_.size())));
  const std::int64_t v = insideVoxels_[k], nx = grid_.dims[0], ny = grid_.dims[1];
  const glm::dvec3 index(static_cast<double>(v % nx) + random.uniform(-0.5, 0.5), static_cast<double>((v / nx) % ny) + random.uniform(-0.5, 0.5),
                         static_cast<double>(v / (nx * ny)) + random.uniform(-0.5, 0.5));
  return grid_.worldFromIndex(index);
}

}  // namespace tc
