#include "renderer/cast/min_max_bricks.h"

#include <algorithm>

namespace tc {

namespace {

// The voxels a brick's range covers along one axis: its own and kMargin beyond each face.
constexpr std::int64_t kMargin = 2;
std::int64_t firstOf(std::int64_t b) { return std::max<std::int64_t>(0, (b << MinMaxBricks::kShift) - kMargin); }
std::int64_t endOf(std::int64_t b, std::int64_t n) { return std::min(n, ((b + 1) << MinMaxBricks::kShift) + kMargin); }

struct Range {
  std::uint16_t lo = 0xFFFF, hi = 0;
  void add(std::uint16_t v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  void add(const Range& r) { lo = std::min(lo, r.lo), hi = std::max(hi, r.hi); }
};

}  // namespace

// Separable: per slice, each row's range per brick column (x), then over the brick's rows (y);
// then over the brick's slices (z).
MinMaxBricks::MinMaxBricks(const Volume& v) {
  const std::int64_t n[3] = {v.dims[0], v.dims[1], v.dims[2]};
  for (int a = 0; a < 3; ++a) nb_[a] = (n[a] + (1 << kShift) - 1) >> kShift;
  const std::uint16_t* vox = v.voxels.get();
  std::vector<Range> rows(static_cast<std::size_t>(nb_[0] * n[1]));      // (bx, y) of one slice
  std::vector<Range> slices(static_cast<std::size_t>(nb_[0] * nb_[1] * n[2]));  // (bx, by, z)
  for (std::int64_t z = 0; z < n[2]; ++z) {
    for (std::int64_t y = 0; y < n[1]; ++y) {
      const std::uint16_t* row = vox + n[0] * (y + n[1] * z);
      for (std::int64_t bx = 0; bx < nb_[0]; ++bx) {
        Range r;
        for (std::int64_t x = firstOf(bx); x < endOf(bx, n[0]); ++x) r.add(row[x]);
        rows[static_cast<std::size_t>(bx + nb_[0] * y)] = r;
      }
    }
    for (std::int64_t by = 0; by < nb_[1]; ++by)
      for (std::int64_t bx = 0; bx < nb_[0]; ++bx) {
        Range r;
        for (std::int64_t y = firstOf(by); y < endOf(by, n[1]); ++y) r.add(rows[static_cast<std::size_t>(bx + nb_[0] * y)]);
        slices[static_cast<std::size_t>(bx + nb_[0] * (by + nb_[1] * z))] = r;
      }
  }
  const std::size_t count = static_cast<std::size_t>(nb_[0] * nb_[1] * nb_[2]);
  min_.assign(count, 0xFFFF);
  max_.assign(count, 0);
  for (std::int64_t bz = 0; bz < nb_[2]; ++bz)
    for (std::int64_t by = 0; by < nb_[1]; ++by)
      for (std::int64_t bx = 0; bx < nb_[0]; ++bx) {
        Range r;
        for (std::int64_t z = firstOf(bz); z < endOf(bz, n[2]); ++z) r.add(slices[static_cast<std::size_t>(bx + nb_[0] * (by + nb_[1] * z))]);
        const std::size_t i = index(bx, by, bz);
        min_[i] = r.lo;
        max_[i] = r.hi;
      }
}

}  // namespace tc
