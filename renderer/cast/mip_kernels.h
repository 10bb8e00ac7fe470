#pragma once
// The MIP of a ray's samples, shared by the selective and the block casts: the first strict
// maximum of a run (scalar, or eight samples at a time with AVX2 in mip_run_x8.cpp, the same
// bits), and the refinement of that maximum between samples.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "renderer/sampling/volume_sampler.h"

namespace tc {

// The running maximum along one ray.
struct MipSample {
  float value = -1.0f;  // stored units; < 0 while no sample was taken
  double t = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t samples = 0;
};

// Writes a ray's maximum and its depth into the frame (nothing if it took no sample).
inline void storeMip(std::vector<float>& value, std::vector<float>& depthMm, std::size_t i, const MipSample& m) {
  if (m.value < 0.0f) return;
  value[i] = m.value;
  depthMm[i] = static_cast<float>(m.t);
}

// mip_run_x8.cpp: the first strict maximum of a run's fast span [fastBegin, fastEnd) eight
// samples at a time (AVX2), updating best and bestK (run indices). Each sample is the scalar
// fast path's float arithmetic in the same order, so the answer is the scalar loop's to the bit.
void mipOfFastSpanWide(const VolumeSampler& s, const SampleRun& run, float& best, int& bestK);
// trilinearFast at eight arbitrary positions (AVX2), the same bits: the kernel fastSamples8
// runs, open to tests at positions a run cannot aim at (cell edges, the last voxel centre).
void trilinearFast8(const VolumeSampler& s, const float* px, const float* py, const float* pz, float* out);
// Samples k, k + 1, ... k + 7 of a run's fast span into out (AVX2), each at fastPosition's float
// arithmetic, so the same bits; lanes past the span's end repeat its last sample.
void fastSamples8(const VolumeSampler& s, const SampleRun& run, int k, float* out);

// refinePeak's offsets, in units of the step (ascending: the first strict maximum is the nearest).
inline constexpr double kRefineOffsets[8] = {-0.375, -0.25, -0.125, -0.0625, 0.0625, 0.125, 0.25, 0.375};
// mip_run_x8.cpp: refinePeak's eight samples at once (AVX2), the same bits; false, having
// changed nothing, where a valid one lies outside the voxel centres (the scalar path clamps it).
bool refinePeakWide(const VolumeSampler& s, const IndexRay& r, double lo, double hi, double step, MipSample& m);

// The MIP of a run: the first strict maximum.
inline void mipOfRun(const VolumeSampler& s, const SampleRun& run, MipSample& m) {
  int bestK = -1;
  float best = m.value;
  const auto scalar = [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      const float v = sampleOf(s, run, k);
      if (v > best) {
        best = v;
        bestK = k;
      }
    }
  };
  if (s.wideMip() && run.fastEnd > run.fastBegin) {
    scalar(0, run.fastBegin);
    mipOfFastSpanWide(s, run, best, bestK);
    scalar(run.fastEnd, run.count);
  } else {
    scalar(0, run.count);
  }
  m.samples += static_cast<std::uint64_t>(std::max(0, run.count));
  if (bestK >= 0) {
    m.value = best;
    m.t = run.t0 + bestK * run.step;
  }
}

// Refines a ray's maximum between the samples: the trilinear profile near a peak is smooth, so
// eight more samples about the best one, at t* + {-3/8, -1/4, -1/8, -1/16, 1/16, 1/8, 1/4, 3/8}
// of the step, place the maximum to about a sixteenth of the step; they lie next to the best
// sample (in cache). The sampling at the step still finds which peak; this only sharpens its
// height and depth. Candidates stay within [lo, hi) (the interval and the volume box along the
// ray); the first strict maximum wins.
inline void refinePeakScalar(const VolumeSampler& s, const IndexRay& r, double lo, double hi, double step, MipSample& m) {
  if (m.value < 0.0f) return;
  const std::int64_t* n = s.dims();
  const bool wideVolume = n[0] >= 2 && n[1] >= 2 && n[2] >= 2;
  const double centre = m.t;
  for (const double offset : kRefineOffsets) {
    const double t = centre + offset * step;
    if (!(t >= lo && t < hi)) continue;
    const glm::dvec3 p = r.origin + t * r.direction;
    const bool inside = wideVolume && p.x >= 0 && p.y >= 0 && p.z >= 0 && p.x <= static_cast<double>(n[0] - 1) &&
                        p.y <= static_cast<double>(n[1] - 1) && p.z <= static_cast<double>(n[2] - 1);
    const float v = inside ? trilinearFast(s, glm::vec3(p)) : s.sample(p);
    ++m.samples;
    if (v > m.value) {
      m.value = v;
      m.t = centre + offset * step;
    }
  }
}

// refinePeakScalar's samples eight at a time where the CPU allows (the same bits).
inline void refinePeak(const VolumeSampler& s, const IndexRay& r, double lo, double hi, double step, MipSample& m) {
  if (m.value < 0.0f) return;
  if (s.wideMip() && refinePeakWide(s, r, lo, hi, step, m)) return;
  refinePeakScalar(s, r, lo, hi, step, m);
}

// Samples s_k = tStart + (k + 1/2) step for s_k < tEnd, keeping those in [boxT0, boxT1] (the
// volume box along the ray); the first strict maximum wins. With `atLeastOne`, an interval too
// short for any sample gets one at its middle (thin vessels keep a value).
inline void mipAlong(const VolumeSampler& s, const IndexRay& r, double tStart, double tEnd, double step, double boxT0,
                     double boxT1, bool atLeastOne, MipSample& m) {
  if (atLeastOne && tStart + 0.5 * step >= tEnd) {
    const double t = 0.5 * (tStart + tEnd);
    if (t >= boxT0 && t <= boxT1) {
      const float v = s.sample(r.origin + t * r.direction);
      ++m.samples;
      if (v > m.value) {
        m.value = v;
        m.t = t;
      }
    }
    return;
  }
  mipOfRun(s, sampleRun(s, r, tStart, tEnd, step, boxT0, boxT1), m);
}

}  // namespace tc
