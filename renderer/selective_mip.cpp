#include "selective_mip.h"

#include <chrono>
#include <cmath>
#include <vector>

#include "volume_sampler.h"

namespace tc {

CastStats castSelectiveMip(const Volume& volume, const VesselTree& tree, const Footprint& fp, const Camera& camera,
                           const CastOptions& o, TilePool& pool, Frame& frame) {
  const auto start = std::chrono::steady_clock::now();
  if (frame.width != camera.width || frame.height != camera.height) frame.resize(camera.width, camera.height);
  const RayGenerator rays(camera);
  const VolumeSampler sampler(volume);
  const double stepMm = std::max(1e-6, o.stepVoxels) * sampler.minSpacingMm();
  std::vector<CastStats> perThread(static_cast<std::size_t>(pool.threads()));
  const auto vessels = tree.vessels();
  pool.forEachTile(camera.width, camera.height, o.tileSize, [&](const Tile& tile, int thread) {
    CastStats& st = perThread[static_cast<std::size_t>(thread)];
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x) {
        const std::size_t i = frame.index(x, y);
        frame.value[i] = frame.depthMm[i] = std::numeric_limits<float>::quiet_NaN();
        const std::int32_t v = fp.vessel[i];
        frame.vesselId[i] = v >= 0 ? vessels[static_cast<std::size_t>(v)].id : -1;
        frame.pointId[i] = fp.point[i];
        if (v < 0) continue;
        ++st.raysCast;
        const IndexRay r = sampler.toIndex(rays.ray(x, y));
        double b0 = -std::numeric_limits<double>::infinity(), b1 = std::numeric_limits<double>::infinity();
        if (!VolumeSampler::clipToBox(r, sampler.boxLo(), sampler.boxHi(), b0, b1)) continue;
        MipSample m;
        mipAlong(sampler, r, fp.tIn[i], fp.tOut[i], stepMm, b0, b1, true, m);
        st.samples += m.samples;
        storeMip(frame.value, frame.depthMm, i, m);
      }
  });
  return totalOf(perThread, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace tc
