#include "reformat_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/sampling/volume_sampler.h"

namespace tc {

namespace {

// The slab's samples about a pixel's index position `p`: `count` of them, `step` apart.
struct SlabWalk {
  glm::dvec3 step{0.0};
  int count = 1;
  SlabMode mode = SlabMode::Mip;
};

float slabValue(const VolumeSampler& sampler, const glm::dvec3& p, const SlabWalk& w) {
  float best = w.mode == SlabMode::Min ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
  double sum = 0;
  int inside = 0;
  const glm::dvec3 first = p - (0.5 * (w.count - 1)) * w.step;
  for (int k = 0; k < w.count; ++k) {
    const glm::dvec3 q = first + static_cast<double>(k) * w.step;
    if (!sampler.holds(q)) continue;
    const float v = sampler.sample(q);
    ++inside;
    sum += v;
    best = w.mode == SlabMode::Min ? std::min(best, v) : std::max(best, v);
  }
  if (!inside) return std::numeric_limits<float>::quiet_NaN();
  return w.mode == SlabMode::Mean ? static_cast<float>(sum / inside) : best;
}

void renderTile(const VolumeSampler& sampler, const Volume& volume, const ReformatLayout& layout, const SlabSettings& slab, const Tile& tile,
                ReformatImage& out) {
  const double stepMm = slab.stepVoxels * sampler.minSpacingMm();
  // An odd count, so the middle sample lies on the plane itself.
  const int count = slab.thicknessMm > 0 ? 2 * static_cast<int>(std::ceil(0.5 * slab.thicknessMm / stepMm)) + 1 : 1;
  for (int y = tile.y0; y < tile.y1; ++y) {
    const ReformatRow& row = layout.rows[static_cast<std::size_t>(y)];
    float* dst = out.values.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width);
    if (!row.valid) {
      std::fill(dst + tile.x0, dst + tile.x1, std::numeric_limits<float>::quiet_NaN());
      continue;
    }
    const glm::dvec3 o = sampler.indexOf(row.originMm), a = sampler.indexStep(layout.pixelMm * row.across);
    const SlabWalk walk{count > 1 ? sampler.indexStep((slab.thicknessMm / (count - 1)) * row.slabNormal) : glm::dvec3(0.0), count, slab.mode};
    for (int x = tile.x0; x < tile.x1; ++x) {
      const float stored = slabValue(sampler, o + static_cast<double>(x) * a, walk);
      dst[x] = std::isnan(stored) ? stored : static_cast<float>(volume.toValue(stored));
    }
  }
}

}  // namespace

void renderReformat(const Volume& volume, const ReformatLayout& layout, const SlabSettings& slab, TilePool& pool, ReformatImage& out) {
  out.width = layout.width, out.height = layout.height;
  out.values.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
  const VolumeSampler sampler(volume);
  pool.forEachTile(out.width, out.height, [&](const Tile& tile, int) { renderTile(sampler, volume, layout, slab, tile, out); });
}

}  // namespace tc
