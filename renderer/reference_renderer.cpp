#include "renderer/reference_renderer.h"

#include <cmath>
#include <limits>
#include <vector>

#include "renderer/cast/selective_mip.h"
#include "renderer/cast/cast_pass.h"
#include "renderer/cast/mip_kernels.h"

namespace tc {

void referenceFootprint(const VesselTree& tree, std::span<const std::uint8_t> visible, const Camera& camera,
                        const TubeSettings& o, bool intervals, int stride, TilePool& pool, Footprint& fp) {
  fp.resize(camera.width, camera.height);
  fp.setIntervals(intervals);
  if (intervals) fp.beginIntervals(pool.threads());
  const RayGenerator rays(camera);
  const TubeSolids solids = buildTubeSolids(tree, visible, o);
  std::vector<ScreenPrimitive> prims;
  prims.reserve(solids.cones.size());
  for (std::size_t i = 0; i < solids.cones.size(); ++i) {
    // projectPrimitive is used only for the projected centreline of the thin-vessel rule; its
    // pixel bound is ignored here.
    ScreenPrimitive p = projectPrimitive(solids.cones[i], rays);
    p.vessel = solids.vessel[i];
    p.point0 = solids.point0[i];
    p.point1 = solids.point1[i];
    prims.push_back(p);
  }
  stride = std::max(1, stride);
  const int rows = (camera.height + stride - 1) / stride;
  pool.run(rows, [&](int row, int thread) {
    const int y = row * stride;
    std::vector<VesselHit> hits;
    for (int x = 0; x < camera.width; x += stride) {
      const Ray r = rays.ray(x, y);
      const double tNear = rays.nearT(r);
      hits.clear();
      for (const ScreenPrimitive& p : prims) {
        PixelHit h;
        if (testPixel(p, r, tNear, x, y, true, h)) hits.push_back({p.vessel, h});
      }
      std::uint64_t dropped = 0;
      writePixel(hits, fp.index(x, y), intervals, thread, fp, dropped);
    }
  });
}

void renderReferenceSelective(const Volume& volume, const VesselTree& tree, std::span<const std::uint8_t> visible,
                              const Camera& camera, const ReferenceOptions& o, TilePool& pool, Footprint& fp, Frame& frame) {
  referenceFootprint(tree, visible, camera, o.tubes, o.sampling.vessels == RayVessels::Every, o.stride, pool, fp);
  castSelectiveMip(volume, tree, fp, camera, o.sampling, pool, frame);
}

}  // namespace tc
