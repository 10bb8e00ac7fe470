#pragma once
// Where particles may live: a binary mask on its own grid (a lumen mask, or a threshold of the
// TMIP), looked up at the nearest voxel, and uniform random points inside it.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "model/deterministic_random.h"
#include "model/flow/velocity_field.h"
#include "model/volume.h"

namespace tc {

class FlowMask {
 public:
  FlowMask() = default;
  FlowMask(const FieldGrid& grid, std::vector<std::uint8_t> inside);
  // Voxels whose value exceeds `threshold` (value units).
  static FlowMask above(const Volume& volume, double threshold);

  // The voxels inside both this mask and `inside` (on this mask's grid).
  FlowMask within(const std::vector<std::uint8_t>& inside) const;

  bool empty() const { return insideVoxels_.empty(); }
  std::size_t insideCount() const { return insideVoxels_.size(); }
  double insideVolumeMm3() const;
  bool contains(const glm::dvec3& worldMm) const;
  // Uniform in the mask: a voxel inside, then a point uniform in that voxel's cell.
  glm::dvec3 randomPoint(DeterministicRandom& random) const;
  const FieldGrid& grid() const { return grid_; }

 private:
  FieldGrid grid_;
  std::vector<std::uint8_t> inside_;
  std::vector<std::uint32_t> insideVoxels_;
  glm::dmat3 indexFromWorld_{1.0};
};

}  // namespace tc
