#pragma once
// Walking a ray's samples brick by brick, jumping over the bricks that cannot change the walk's
// answer. The walk takes exactly the samples of the plain loop over the run, minus those in
// skipped bricks, in the same order, so skipping never changes a bit of what the samples give.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "renderer/cast/min_max_bricks.h"
#include "renderer/sampling/volume_sampler.h"

namespace tc {

// Rounding in trilinear interpolation can exceed a corner by a few ulps of 65535: bricks are
// compared with this much slack.
constexpr float kBrickSlack = 0.0625f;

// Calls visit(k) for the samples k0, k0 + 1, ... of `run` (a run of ray `r`), in order, until
// visit returns false. On entering a brick, skip(brick index) may say that it holds nothing for
// the walk: its samples are not visited. `bricks` null: no skipping.
template <class Skip, class Visit>
void walkBricks(const VolumeSampler& s, const MinMaxBricks* bricks, const IndexRay& r, const SampleRun& run, int k0, Skip&& skip, Visit&& visit) {
  if (!bricks || bricks->empty()) {
    for (int k = k0; k < run.count; ++k)
      if (!visit(k)) return;
    return;
  }
  const std::int64_t* n = s.dims();
  const double maxPos[3] = {static_cast<double>(n[0] - 1), static_cast<double>(n[1] - 1), static_cast<double>(n[2] - 1)};
  // The first sample at or past the far face of brick b: where a coordinate crosses it (edge
  // bricks extend to infinity, as samples beyond the volume clamp into them), counted in samples
  // from sample 0 with one reciprocal per axis and walk, not a division per face and brick. Its
  // rounding can put the answer one sample off only where a sample lies within rounding of the
  // face: visited with a lookup, or taken as the brick's while reading at most a voxel past it,
  // which the bricks' widening covers.
  const glm::dvec3 p0 = run.origin + run.t0 * run.direction, perSample = run.step * run.direction;
  double inverse[3];
  for (int a = 0; a < 3; ++a) inverse[a] = perSample[a] != 0 ? 1.0 / perSample[a] : 0.0;
  const auto exitSample = [&](const std::int64_t* b) {
    double exit = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      const double d = perSample[a];
      if (d > 0 && b[a] + 1 < bricks->bricks(a)) exit = std::min(exit, (static_cast<double>((b[a] + 1) << MinMaxBricks::kShift) - p0[a]) * inverse[a]);
      if (d < 0 && b[a] > 0) exit = std::min(exit, (static_cast<double>(b[a] << MinMaxBricks::kShift) - p0[a]) * inverse[a]);
    }
    return std::ceil(exit);
  };
  std::size_t current = static_cast<std::size_t>(-1);
  int unchecked = k0;  // samples before this one lie in the current brick: no lookup
  for (int k = k0; k < run.count; ++k) {
    if (k >= unchecked) {
      std::int64_t b[3];
      if (inFastSpan(run, k)) {  // the sample's own float position, as sampleOf takes it
        const glm::vec3 p = fastPosition(run, k);
        for (int a = 0; a < 3; ++a) b[a] = std::clamp<std::int64_t>(static_cast<std::int64_t>(p[a]), 0, n[a] - 1) >> MinMaxBricks::kShift;
      } else {
        const glm::dvec3 p = r.origin + (run.t0 + k * run.step) * r.direction;
        for (int a = 0; a < 3; ++a) b[a] = static_cast<std::int64_t>(std::clamp(p[a], 0.0, maxPos[a])) >> MinMaxBricks::kShift;
      }
      const std::size_t bi = bricks->index(b[0], b[1], b[2]);
      const double next = exitSample(b);
      const bool entered = bi != current;
      current = bi;
      if (entered && skip(bi)) {
        // Leave the brick. The bricks' widened range covers samples that rounding puts just
        // past a face.
        if (!(next < run.count)) return;
        if (next > k) {
          k = static_cast<int>(next) - 1;  // the loop's increment lands on `next`
          current = static_cast<std::size_t>(-1);
          continue;
        }
      }
      // The samples before `next` lie before the brick's far faces: visited without a lookup (a
      // sample that rounding puts in the next brick is visited, never wrongly skipped).
      unchecked = static_cast<int>(std::min(next, static_cast<double>(run.count)));
    }
    if (!visit(k)) return;
  }
}

}  // namespace tc
