#pragma once
// What every cast pass sets up: the frame at the camera's size, the rays, the sampler, the step
// in mm, per-thread counters and the start time; and the walk over the frame's pixels by tiles.
#include <algorithm>
#include <cmath>
#include <chrono>
#include <limits>
#include <span>
#include <vector>

#include "model/volume.h"
#include "renderer/camera.h"
#include "renderer/frame.h"
#include "renderer/projection/footprint.h"
#include "renderer/sampling/volume_sampler.h"
#include "renderer/tile_pool.h"

namespace tc {

struct CastPass {
  static constexpr double kHuge = 1e9;  // pixels: a corner beyond this is taken as off to infinity
  CastPass(const Volume& volume, const Camera& camera, double stepVoxels, const TilePool& pool, Frame& frame)
      : start(std::chrono::steady_clock::now()), rays(camera), sampler(volume), perThread(static_cast<std::size_t>(pool.threads())) {
    if (frame.width != camera.width || frame.height != camera.height) frame.resize(camera.width, camera.height);
    stepMm = stepMmFor(sampler, stepVoxels);
  }
  // The pixels whose rays may meet the index-space box [lo, hi] of `volume`: the rectangle
  // about its corners' projections, a pixel wider on each side (the box is convex, so its
  // picture lies within its corners' hull); the whole frame where a corner lies behind the near
  // plane.
  Tile pixelsMeeting(const Volume& volume, const glm::dvec3& lo, const glm::dvec3& hi) const {
    const Tile whole{0, 0, rays.width(), rays.height()};
    double u0 = kHuge, v0 = kHuge, u1 = -kHuge, v1 = -kHuge;
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 corner(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
      const auto px = rays.pixelOf(volume.worldFromIndex(corner));
      if (!px || !(std::abs(px->x) < kHuge && std::abs(px->y) < kHuge)) return whole;
      u0 = std::min(u0, px->x), u1 = std::max(u1, px->x), v0 = std::min(v0, px->y), v1 = std::max(v1, px->y);
    }
    return {std::clamp(static_cast<int>(std::floor(u0)) - 1, 0, whole.x1), std::clamp(static_cast<int>(std::floor(v0)) - 1, 0, whole.y1),
            std::clamp(static_cast<int>(std::ceil(u1)) + 1, 0, whole.x1), std::clamp(static_cast<int>(std::ceil(v1)) + 1, 0, whole.y1)};
  }
  // Runs body(x, y, i, stats) for every pixel of `within` over the tiles of `pool`; every pixel
  // is first cleared: value and depth to NaN, vessel and point to -1, colour to zero. `stats` is
  // the running thread's counters.
  template <class Body>
  void forEachPixel(TilePool& pool, Frame& frame, const Tile& within, Body&& body) {
    frame.backgroundTiles.forget();
    pool.forEachTile(frame.width, frame.height, [&](const Tile& tile, int thread) {
      CastStats& st = perThread[static_cast<std::size_t>(thread)];
      const std::size_t w = static_cast<std::size_t>(tile.x1 - tile.x0);
      const int x0 = std::max(tile.x0, within.x0), x1 = std::min(tile.x1, within.x1);
      for (int y = tile.y0; y < tile.y1; ++y) {
        const std::size_t row = frame.index(tile.x0, y);
        clearRow(frame, row, w);
        std::fill_n(frame.pointId.data() + row, w, -1);
        if (y < within.y0 || y >= within.y1) continue;
        for (int x = x0; x < x1; ++x) body(x, y, frame.index(x, y), st);
      }
    });
  }
  // Runs body(x, y, i, stats) for the pixels the footprint covers, after clearing every pixel:
  // value and depth to NaN, the vessel id to -1 (the body names its covered pixel), the point to
  // the footprint's, the colour to zero. Rows are cleared whole: most of a frame is uncovered,
  // and a pixel-by-pixel loop over it spends its time waiting on memory. A tile that the
  // footprint leaves uncovered and that the last such pass left as background is skipped.
  template <class Body>
  void forEachCoveredPixel(TilePool& pool, Frame& frame, const Footprint& fp, Body&& body) {
    frame.backgroundTiles.begin(frame.width, frame.height, pool.tileSize());
    const bool knowsUncovered = fp.uncoveredTiles.holdsFor(frame.width, frame.height, pool.tileSize());
    pool.forEachTile(frame.width, frame.height, [&](const Tile& tile, int thread) {
      const bool uncovered = knowsUncovered && fp.uncoveredTiles.clean(tile);
      if (uncovered && frame.backgroundTiles.clean(tile)) return;
      frame.backgroundTiles.set(tile, uncovered);
      CastStats& st = perThread[static_cast<std::size_t>(thread)];
      const std::size_t w = static_cast<std::size_t>(tile.x1 - tile.x0);
      for (int y = tile.y0; y < tile.y1; ++y) {
        const std::size_t row = frame.index(tile.x0, y);
        clearRow(frame, row, w);
        std::copy_n(fp.point.data() + row, w, frame.pointId.data() + row);
        const std::int32_t* vessel = fp.vessel.data() + row;
        for (std::size_t k = 0; k < w; ++k)
          if (vessel[k] >= 0) body(tile.x0 + static_cast<int>(k), y, row + k, st);
      }
    });
  }
  // The `w` pixels from `row` as no ray has touched them: value and depth NaN, no vessel, no
  // colour (the point is the caller's). A row at a time: most of a frame is background.
  static void clearRow(Frame& frame, std::size_t row, std::size_t w) {
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    std::fill_n(frame.value.data() + row, w, kNaN);
    std::fill_n(frame.depthMm.data() + row, w, kNaN);
    std::fill_n(frame.vesselId.data() + row, w, -1);
    if (frame.hasColour()) std::fill_n(frame.rgba.data() + 4 * row, 4 * w, 0.0f);
  }
  // Where each ray ends (mm along it: the depth of a flow line drawn first), or nowhere.
  double endOf(std::size_t i) const { return rayEnd.empty() ? std::numeric_limits<double>::infinity() : static_cast<double>(rayEnd[i]); }
  CastStats finish() const {
    return totalOf(perThread, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::chrono::steady_clock::time_point start;
  RayGenerator rays;
  VolumeSampler sampler;
  double stepMm = 0;
  std::span<const float> rayEnd;  // per pixel, empty for none
  std::vector<CastStats> perThread;
};

}  // namespace tc
