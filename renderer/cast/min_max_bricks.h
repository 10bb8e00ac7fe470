#pragma once
// The smallest and largest stored value of every 8x8x8 brick of a volume, widened by two voxels
// beyond each face: a trilinear sample whose position falls in a brick reads at most one voxel
// past its far faces, and the second absorbs a position rounded across a face. Block casts use
// it to skip space that cannot change their answer (brick_walk.h). Built once per volume.
#include <cstdint>
#include <vector>

#include "model/volume.h"

namespace tc {

class MinMaxBricks {
 public:
  static constexpr int kShift = 3;  // 8 voxels per brick side
  MinMaxBricks() = default;
  explicit MinMaxBricks(const Volume& v);

  bool empty() const { return max_.empty(); }
  std::int64_t bricks(int axis) const { return nb_[axis]; }
  std::size_t index(std::int64_t bx, std::int64_t by, std::int64_t bz) const {
    return static_cast<std::size_t>(bx + nb_[0] * (by + nb_[1] * bz));
  }
  std::uint16_t max(std::size_t i) const { return max_[i]; }
  std::uint16_t min(std::size_t i) const { return min_[i]; }

 private:
  std::int64_t nb_[3] = {0, 0, 0};
  std::vector<std::uint16_t> min_, max_;
};

}  // namespace tc
