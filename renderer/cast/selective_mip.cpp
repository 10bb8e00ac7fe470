#include "renderer/cast/selective_mip.h"

#include <chrono>
#include <cmath>
#include <vector>

#include "renderer/cast/cast_pass.h"
#include "renderer/cast/mip_kernels.h"

namespace tc {

CastStats castSelectiveMip(const Volume& volume, const VesselTree& tree, const Footprint& fp, const Camera& camera,
                           const SampleSettings& o, TilePool& pool, Frame& frame) {
  CastPass pass(volume, camera, o.stepVoxels, pool, frame);
  const RayGenerator& rays = pass.rays;
  const VolumeSampler& sampler = pass.sampler;
  const double stepMm = pass.stepMm;
  const auto vessels = tree.vessels();
  pass.forEachPixel(pool, frame, [&](int x, int y, std::size_t i, CastStats& st) {
    const std::int32_t v = fp.vessel[i];
    frame.vesselId[i] = v >= 0 ? vessels[static_cast<std::size_t>(v)].id : -1;
    frame.pointId[i] = fp.point[i];
    if (v < 0) return;
    ++st.raysCast;
    const IndexRay r = sampler.toIndex(rays.ray(x, y));
    double b0 = -std::numeric_limits<double>::infinity(), b1 = std::numeric_limits<double>::infinity();
    // Most intervals lie inside the volume: then the box cannot cut them and its three divisions
    // are skipped (the samples are the same either way).
    if (!sampler.holds(r.origin + static_cast<double>(fp.tIn[i]) * r.direction) ||
        !sampler.holds(r.origin + static_cast<double>(fp.tOut[i]) * r.direction))
      if (!VolumeSampler::clipToBox(r, sampler.boxLo(), sampler.boxHi(), b0, b1)) return;
    MipSample m;
    mipAlong(sampler, r, fp.tIn[i], fp.tOut[i], stepMm, b0, b1, true, m);
    if (o.refinePeak) refinePeak(sampler, r, std::max<double>(fp.tIn[i], b0), std::min<double>(fp.tOut[i], b1), stepMm, m);
    st.samples += m.samples;
    storeMip(frame.value, frame.depthMm, i, m);
  });
  return pass.finish();
}

}  // namespace tc
