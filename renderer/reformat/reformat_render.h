#pragma once
// Samples a 2D vessel view (its layout) from the volume: one trilinear sample per pixel, or a
// thick slab of samples along the row's slab normal combined by maximum, mean or minimum.
#include <vector>

#include "renderer/tile_pool.h"
#include "reformat_layout.h"

namespace tc {

struct ReformatImage {
  int width = 0, height = 0;
  std::vector<float> values;  // in the volume's units, row-major; NaN where no sample lies in the volume
  float at(int x, int y) const { return values[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
};

struct SlabSettings {
  double thicknessMm = 0;  // 0: one sample on the plane
  SlabMode mode = SlabMode::Mip;
  double stepVoxels = 0.5;  // between the slab's samples, in units of the smallest voxel spacing
};

// Fills `out` (resized; its buffer reused when the size stays). Each tile is one thread's, so
// the image is the same for any thread count.
void renderReformat(const Volume& volume, const ReformatLayout& layout, const SlabSettings& slab, TilePool& pool, ReformatImage& out);

}  // namespace tc
