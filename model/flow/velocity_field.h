#pragma once
// A blood-flow velocity field: one or more phases of a cardiac cycle on one grid, three float
// components per voxel in mm/s along the world (LPS) axes, x fastest. Phases are `phaseMs`
// apart and the cycle repeats (phase n follows phase n-1 as phase 0 does); one phase is a
// steady field (phaseMs 0).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "model/volume.h"

namespace tc {

// A voxel grid: dims, spacing, origin and direction as Volume holds them.
struct FieldGrid {
  std::array<std::int64_t, 3> dims{0, 0, 0};
  glm::dvec3 spacingMm{1.0};
  glm::dvec3 originMm{0.0};
  glm::dmat3 direction{1.0};

  static FieldGrid of(const Volume& v) { return {v.dims, v.spacingMm, v.originMm, v.direction}; }
  std::uint64_t voxelCount() const {
    return static_cast<std::uint64_t>(dims[0]) * static_cast<std::uint64_t>(dims[1]) * static_cast<std::uint64_t>(dims[2]);
  }
  glm::dmat3 worldFromIndexLinear() const {
    return direction * glm::dmat3(glm::dvec3(spacingMm.x, 0, 0), glm::dvec3(0, spacingMm.y, 0), glm::dvec3(0, 0, spacingMm.z));
  }
  glm::dvec3 worldFromIndex(const glm::dvec3& i) const { return originMm + worldFromIndexLinear() * i; }
  // Within a thousandth of a voxel in origin and spacing, and of 1e-6 in direction.
  bool sameAs(const FieldGrid& o) const;
  std::string describe() const;  // "42x38x36 at 1.19x1.19x1.19 mm"
};

struct VelocityField {
  FieldGrid grid;
  std::vector<std::vector<float>> phases;  // each 3 * voxelCount floats, mm/s
  double phaseMs = 0;                      // 0: one steady phase
  std::uint64_t nonFiniteCount = 0;        // NaN or Inf components read, set to zero

  bool empty() const { return phases.empty(); }
  bool steady() const { return phases.size() < 2 || phaseMs <= 0; }
  double cycleMs() const { return phaseMs * static_cast<double>(phases.size()); }
  double maxSpeedMmS() const;
};

// A phase's speed |v| per voxel (mm/s).
std::vector<float> speedOf(const VelocityField& field, std::size_t phase);

// Samples a field: trilinear in space (index space, voxel centres at integers), linear in time
// between the two phases about t, periodic over the cycle. Outside the grid's box the velocity
// is zero and `inside` false.
class VelocitySampler {
 public:
  explicit VelocitySampler(const VelocityField& field);
  glm::dvec3 at(const glm::dvec3& worldMm, double timeMs, bool* inside = nullptr) const;
  glm::dvec3 indexOf(const glm::dvec3& worldMm) const { return indexFromWorld_ * (worldMm - field_->grid.originMm); }
  bool holds(const glm::dvec3& worldMm) const;

 private:
  glm::dvec3 blendAt(const float* a, const float* b, double f, const glm::dvec3& index) const;
  const VelocityField* field_;
  glm::dmat3 indexFromWorld_;
};

}  // namespace tc
