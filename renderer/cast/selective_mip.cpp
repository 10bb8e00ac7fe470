#include "renderer/cast/selective_mip.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "renderer/cast/cast_pass.h"
#include "renderer/cast/mip_kernels.h"

namespace tc {

namespace {

// The paper's rule: the nearest vessel's interval.
void mipOfNearest(const VolumeSampler& sampler, const IndexRay& r, const Footprint& fp, std::size_t i, double stepMm, bool refine, double end,
                  MipSample& m) {
  double b0 = -std::numeric_limits<double>::infinity(), b1 = std::numeric_limits<double>::infinity();
  // Most intervals lie inside the volume: then the box cannot cut them and its three divisions
  // are skipped (the samples are the same either way).
  if (!sampler.holds(r.origin + static_cast<double>(fp.tIn[i]) * r.direction) ||
      !sampler.holds(r.origin + static_cast<double>(fp.tOut[i]) * r.direction))
    if (!VolumeSampler::clipToBox(r, sampler.boxLo(), sampler.boxHi(), b0, b1)) return;
  b1 = std::min(b1, end);
  if (b1 < fp.tIn[i]) return;
  mipAlong(sampler, r, fp.tIn[i], fp.tOut[i], stepMm, b0, b1, true, m);
  if (refine) refinePeak(sampler, r, std::max<double>(fp.tIn[i], b0), std::min<double>(fp.tOut[i], b1), stepMm, m);
}

// Through every vessel: each stretch of the union of the pixel's intervals, nearest first (the
// first strict maximum wins, so a tie keeps the nearer); the refinement stays in the stretch
// that holds the maximum.
void mipOfEvery(const VolumeSampler& sampler, const IndexRay& r, const Footprint& fp, std::size_t i, double stepMm, bool refine, double end,
                MipSample& m) {
  const auto iv = fp.intervals(i);
  if (iv.empty()) return;
  double b0 = -std::numeric_limits<double>::infinity(), b1 = std::numeric_limits<double>::infinity();
  // As for the nearest vessel: when the union lies inside the volume (its first entry and last
  // exit do; the box is convex), the box cannot cut it and its divisions are skipped.
  double last = iv[0].tOut;
  for (const RayInterval& v : iv) last = std::max<double>(last, v.tOut);
  if (!sampler.holds(r.origin + static_cast<double>(iv[0].tIn) * r.direction) || !sampler.holds(r.origin + last * r.direction))
    if (!VolumeSampler::clipToBox(r, sampler.boxLo(), sampler.boxHi(), b0, b1)) return;
  b1 = std::min(b1, end);
  double lo = 0, hi = 0;
  forEachUnionStretch(iv, [&](double a, double b) {
    if (a > b1) return false;
    const float before = m.value;
    mipAlong(sampler, r, a, b, stepMm, b0, b1, true, m);
    if (m.value > before) {
      lo = a;
      hi = b;
    }
    return true;
  });
  if (refine) refinePeak(sampler, r, std::max(lo, b0), std::min(hi, b1), stepMm, m);
}

}  // namespace

CastStats castSelectiveMip(const Volume& volume, const VesselTree& tree, const Footprint& fp, const Camera& camera,
                           const SampleSettings& o, TilePool& pool, Frame& frame, std::span<const float> rayEndMm) {
  CastPass pass(volume, camera, o.stepVoxels, pool, frame);
  pass.rayEnd = rayEndMm;
  const RayGenerator& rays = pass.rays;
  const VolumeSampler& sampler = pass.sampler;
  const double stepMm = pass.stepMm;
  const auto vessels = tree.vessels();
  const bool every = o.vessels == RayVessels::Every;
  if (every && !fp.hasIntervals()) throw std::invalid_argument("castSelectiveMip: MIP through every vessel needs the footprint's intervals");
  pass.forEachCoveredPixel(pool, frame, fp, [&](int x, int y, std::size_t i, CastStats& st) {
    frame.vesselId[i] = vessels[static_cast<std::size_t>(fp.vessel[i])].id;
    ++st.raysCast;
    const IndexRay r = sampler.toIndex(rays.ray(x, y));
    MipSample m;
    if (every) {
      mipOfEvery(sampler, r, fp, i, stepMm, o.refinePeak, pass.endOf(i), m);
      // Named after the vessel that holds the maximum.
      if (const RayInterval* at = m.value >= 0.0f ? intervalHolding(fp.intervals(i), m.t) : nullptr) {
        frame.vesselId[i] = vessels[static_cast<std::size_t>(at->vessel)].id;
        frame.pointId[i] = at->point;
      }
    } else {
      mipOfNearest(sampler, r, fp, i, stepMm, o.refinePeak, pass.endOf(i), m);
    }
    st.samples += m.samples;
    storeMip(frame.value, frame.depthMm, i, m);
  });
  return pass.finish();
}

}  // namespace tc
