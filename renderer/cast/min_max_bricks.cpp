#include "renderer/cast/min_max_bricks.h"

#include <algorithm>

namespace tc {

MinMaxBricks::MinMaxBricks(const Volume& v) {
  const std::int64_t n[3] = {v.dims[0], v.dims[1], v.dims[2]};
  for (int a = 0; a < 3; ++a) nb_[a] = (n[a] + (1 << kShift) - 1) >> kShift;
  const std::size_t count = static_cast<std::size_t>(nb_[0] * nb_[1] * nb_[2]);
  std::vector<std::uint16_t> own_min(count, 0xFFFF), own_max(count, 0);
  const std::uint16_t* vox = v.voxels.get();
  for (std::int64_t z = 0; z < n[2]; ++z)
    for (std::int64_t y = 0; y < n[1]; ++y) {
      const std::uint16_t* row = vox + n[0] * (y + n[1] * z);
      const std::size_t base = index(0, y >> kShift, z >> kShift);
      for (std::int64_t x = 0; x < n[0]; ++x) {
        const std::size_t b = base + static_cast<std::size_t>(x >> kShift);
        own_min[b] = std::min(own_min[b], row[x]);
        own_max[b] = std::max(own_max[b], row[x]);
      }
    }
  // Widen each brick to its 26 neighbours: a sample near a face reads the next brick's voxels.
  min_.assign(count, 0xFFFF);
  max_.assign(count, 0);
  for (std::int64_t bz = 0; bz < nb_[2]; ++bz)
    for (std::int64_t by = 0; by < nb_[1]; ++by)
      for (std::int64_t bx = 0; bx < nb_[0]; ++bx) {
        const std::size_t i = index(bx, by, bz);
        for (std::int64_t z = std::max<std::int64_t>(0, bz - 1); z <= std::min(nb_[2] - 1, bz + 1); ++z)
          for (std::int64_t y = std::max<std::int64_t>(0, by - 1); y <= std::min(nb_[1] - 1, by + 1); ++y)
            for (std::int64_t x = std::max<std::int64_t>(0, bx - 1); x <= std::min(nb_[0] - 1, bx + 1); ++x) {
              const std::size_t j = index(x, y, z);
              min_[i] = std::min(min_[i], own_min[j]);
              max_[i] = std::max(max_[i], own_max[j]);
            }
      }
}

}  // namespace tc
