#include "renderer/cast/block_mip.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "renderer/cast/brick_walk.h"
#include "renderer/cast/cast_pass.h"
#include "renderer/cast/mip_kernels.h"
#include "renderer/cast/run_values.h"

namespace tc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// MIP along [t0, t1) with brick skipping: same samples, same order, same answer as mipAlong.
void mipWithBricks(const VolumeSampler& s, const MinMaxBricks& bricks, const IndexRay& r, double t0, double t1, double step,
                   MipSample& m) {
  const SampleRun run = sampleRun(s, r, t0, t1, step, t0, t1);
  int bestK = -1;
  float best = m.value;
  std::uint64_t taken = 0;
  RunValues values(s, run);
  walkBricks(
      s, &bricks, r, run, 0, [&](std::size_t brick) { return static_cast<float>(bricks.max(brick)) + kBrickSlack <= best; },
      [&](int k) {
        const float v = values.at(k);
        ++taken;
        if (v > best) {
          best = v;
          bestK = k;
        }
        return true;
      });
  m.samples += taken;
  if (bestK >= 0) {
    m.value = best;
    m.t = run.t0 + bestK * step;
  }
}

}  // namespace

CastStats castBlockMip(const Volume& volume, const MinMaxBricks* bricks, const VesselTree* boxTree, const Camera& camera,
                       const SampleSettings& o, TilePool& pool, Frame& frame, int stride, std::span<const float> rayEndMm) {
  CastPass pass(volume, camera, o.stepVoxels, pool, frame);
  pass.rayEnd = rayEndMm;
  const RayGenerator& rays = pass.rays;
  const VolumeSampler& sampler = pass.sampler;
  const double stepMm = pass.stepMm;
  glm::dvec3 lo = sampler.boxLo(), hi = sampler.boxHi();
  if (boxTree && !boxTree->empty()) clipToTreeBox(volume, *boxTree, lo, hi);
  const bool skip = bricks && !bricks->empty();
  pass.forEachPixel(pool, frame, pass.pixelsMeeting(volume, lo, hi), [&](int x, int y, std::size_t i, CastStats& st) {
    if (stride > 1 && (x % stride || y % stride)) return;
    const Ray world = rays.ray(x, y);
    const IndexRay r = sampler.toIndex(world);
    double t0 = rays.nearT(world), t1 = kInf;
    if (!VolumeSampler::clipToBox(r, lo, hi, t0, t1)) return;
    t1 = std::min(t1, pass.endOf(i));
    if (t1 <= t0) return;
    ++st.raysCast;
    MipSample m;
    if (skip) mipWithBricks(sampler, *bricks, r, t0, t1, stepMm, m);
    else mipAlong(sampler, r, t0, t1, stepMm, t0, t1, false, m);
    if (o.refinePeak) refinePeak(sampler, r, t0, t1, stepMm, m);
    st.samples += m.samples;
    storeMip(frame.value, frame.depthMm, i, m);
  });
  return pass.finish();
}

}  // namespace tc
