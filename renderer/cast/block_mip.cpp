#include "renderer/cast/block_mip.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "renderer/cast/cast_pass.h"
#include "renderer/cast/mip_kernels.h"

namespace tc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// MIP along [t0, t1) with brick skipping: same samples, same order, same answer as mipAlong.
void mipWithBricks(const VolumeSampler& s, const MinMaxBricks& bricks, const IndexRay& r, double t0, double t1, double step,
                   MipSample& m) {
  const SampleRun run = sampleRun(s, r, t0, t1, step, t0, t1);
  const std::int64_t* n = s.dims();
  const double maxPos[3] = {static_cast<double>(n[0] - 1), static_cast<double>(n[1] - 1), static_cast<double>(n[2] - 1)};
  // Rounding in trilinear interpolation can exceed a corner by a few ulps of 65535.
  constexpr float kSlack = 0.0625f;
  int bestK = -1;
  float best = m.value;
  std::uint64_t taken = 0;
  std::size_t current = static_cast<std::size_t>(-1);
  for (int k = 0; k < run.count; ++k) {
    std::int64_t b[3];
    if (run.fast) {  // the sample's own float position (the widened bricks absorb rounding)
      const glm::vec3 p = run.p0f + static_cast<float>(k) * run.dpf;
      for (int a = 0; a < 3; ++a) b[a] = std::clamp<std::int64_t>(static_cast<std::int64_t>(p[a]), 0, n[a] - 1) >> MinMaxBricks::kShift;
    } else {
      const glm::dvec3 p = r.origin + (run.t0 + k * step) * r.direction;
      for (int a = 0; a < 3; ++a) b[a] = static_cast<std::int64_t>(std::clamp(p[a], 0.0, maxPos[a])) >> MinMaxBricks::kShift;
    }
    const std::size_t bi = bricks.index(b[0], b[1], b[2]);
    if (bi != current) {
      current = bi;
      if (static_cast<float>(bricks.max(bi)) + kSlack <= best) {
        // Leave the brick: the first t where a coordinate crosses the brick's far face (edge
        // bricks extend to infinity, as samples beyond the volume clamp into them). The
        // widened brick range covers samples that rounding puts just past a face.
        double exit = kInf;
        for (int a = 0; a < 3; ++a) {
          const double d = r.direction[a];
          if (d > 0 && b[a] + 1 < bricks.bricks(a)) exit = std::min(exit, (static_cast<double>((b[a] + 1) << MinMaxBricks::kShift) - r.origin[a]) / d);
          if (d < 0 && b[a] > 0) exit = std::min(exit, (static_cast<double>(b[a] << MinMaxBricks::kShift) - r.origin[a]) / d);
        }
        if (exit >= t1) break;
        const double next = std::ceil((exit - run.t0) / step);
        if (next > k) {
          k = static_cast<int>(std::min(next, static_cast<double>(run.count))) - 1;  // the loop's increment lands on `next`
          current = static_cast<std::size_t>(-1);
          continue;
        }
      }
    }
    const float v = sampleOf(s, run, k);
    ++taken;
    if (v > best) {
      best = v;
      bestK = k;
    }
  }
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
  pass.forEachPixel(pool, frame, [&](int x, int y, std::size_t i, CastStats& st) {
    frame.vesselId[i] = frame.pointId[i] = -1;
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
