#pragma once
// Sampling the volume along rays: rays are taken to index space once per pixel, samples are
// trilinear on the 16-bit store with integer strides, clamped to the last voxel centres.
// One MIP kernel serves the selective and the block paths, so both see the same samples.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <chrono>
#include <vector>

#include "camera.h"
#include "frame.h"
#include "tile_pool.h"
#include "model/vessel_tree.h"
#include "model/volume.h"

namespace tc {

struct IndexRay {
  glm::dvec3 origin, direction;  // index units; direction is index units per mm of the world ray
};

class VolumeSampler {
 public:
  explicit VolumeSampler(const Volume& v);

  IndexRay toIndex(const Ray& r) const { return {indexFromWorld_ * (r.origin - originMm_), indexFromWorld_ * r.direction}; }

  // Clips t to where the ray is inside the box [lo, hi] (index space); false if it misses.
  static bool clipToBox(const IndexRay& r, const glm::dvec3& lo, const glm::dvec3& hi, double& t0, double& t1);
  // The volume's own box: voxel centres 0..n-1 plus half a voxel on each side.
  glm::dvec3 boxLo() const { return glm::dvec3(-0.5); }
  glm::dvec3 boxHi() const { return glm::dvec3(n_[0], n_[1], n_[2]) - 0.5; }
  // Whether index position p lies inside that box.
  bool holds(const glm::dvec3& p) const {
    return p.x >= -0.5 && p.y >= -0.5 && p.z >= -0.5 && p.x <= n_[0] - 0.5 && p.y <= n_[1] - 0.5 && p.z <= n_[2] - 0.5;
  }

  // Trilinear sample of stored values at index position p (clamped to the voxel centres).
  float sample(const glm::dvec3& p) const {
    const double px = std::clamp(p.x, 0.0, max_[0]), py = std::clamp(p.y, 0.0, max_[1]), pz = std::clamp(p.z, 0.0, max_[2]);
    const auto x0 = static_cast<std::int64_t>(px), y0 = static_cast<std::int64_t>(py), z0 = static_cast<std::int64_t>(pz);
    const float fx = static_cast<float>(px - static_cast<double>(x0)), fy = static_cast<float>(py - static_cast<double>(y0)),
                fz = static_cast<float>(pz - static_cast<double>(z0));
    const std::int64_t dx = x0 + 1 < n_[0] ? 1 : 0, dy = y0 + 1 < n_[1] ? sy_ : 0, dz = z0 + 1 < n_[2] ? sz_ : 0;
    const std::uint16_t* c = voxels_ + x0 + sy_ * y0 + sz_ * z0;
    const float c00 = c[0] + fx * (static_cast<float>(c[dx]) - c[0]);
    const float c10 = c[dy] + fx * (static_cast<float>(c[dy + dx]) - c[dy]);
    const float c01 = c[dz] + fx * (static_cast<float>(c[dz + dx]) - c[dz]);
    const float c11 = c[dz + dy] + fx * (static_cast<float>(c[dz + dy + dx]) - c[dz + dy]);
    const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
    return c0 + fz * (c1 - c0);
  }

  // Gradient of the stored values in world space (stored units per mm): central differences one
  // voxel apart in index space, taken to the world by the chain rule.
  glm::dvec3 gradientWorld(const glm::dvec3& p) const {
    const glm::dvec3 gi(sample(p + glm::dvec3(1, 0, 0)) - sample(p - glm::dvec3(1, 0, 0)),
                        sample(p + glm::dvec3(0, 1, 0)) - sample(p - glm::dvec3(0, 1, 0)),
                        sample(p + glm::dvec3(0, 0, 1)) - sample(p - glm::dvec3(0, 0, 1)));
    return glm::transpose(indexFromWorld_) * (0.5 * gi);
  }

  double minSpacingMm() const { return minSpacing_; }
  // Whether fast runs may take the eight-wide MIP (mip_run_x8.cpp): the CPU has AVX2 and voxel
  // offsets fit its 32-bit gathers.
  bool wideMip() const { return wideMip_; }
  const std::int64_t* dims() const { return n_; }
  const std::uint16_t* voxels() const { return voxels_; }

 private:
  glm::dmat3 indexFromWorld_;
  glm::dvec3 originMm_;
  std::int64_t n_[3];
  double max_[3];
  std::int64_t sy_, sz_;
  const std::uint16_t* voxels_;
  double minSpacing_;
  bool wideMip_;
};

// The box of the tree's bounds (with radii) in index space (all eight corners, for oblique
// or flipped axes), within [lo, hi]: the block casts' "vessels' box".
void clipToTreeBox(const Volume& volume, const VesselTree& tree, glm::dvec3& lo, glm::dvec3& hi);

// What every cast pass sets up: the frame at the camera's size, the rays, the sampler, the step
// in mm, per-thread counters and the start time.
struct CastPass {
  CastPass(const Volume& volume, const Camera& camera, double stepVoxels, const TilePool& pool, Frame& frame)
      : start(std::chrono::steady_clock::now()), rays(camera), sampler(volume), perThread(static_cast<std::size_t>(pool.threads())) {
    if (frame.width != camera.width || frame.height != camera.height) frame.resize(camera.width, camera.height);
    stepMm = std::max(1e-6, stepVoxels) * sampler.minSpacingMm();
  }
  // Runs body(x, y, i, stats) for every pixel over the tiles of `pool`, after clearing the
  // pixel's value and depth to NaN; `stats` is the running thread's counters.
  template <class Body>
  void forEachPixel(TilePool& pool, int tileSize, Frame& frame, Body&& body) {
    pool.forEachTile(frame.width, frame.height, tileSize, [&](const Tile& tile, int thread) {
      CastStats& st = perThread[static_cast<std::size_t>(thread)];
      for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x) {
          const std::size_t i = frame.index(x, y);
          frame.value[i] = frame.depthMm[i] = std::numeric_limits<float>::quiet_NaN();
          body(x, y, i, st);
        }
    });
  }
  CastStats finish() const {
    return totalOf(perThread, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::chrono::steady_clock::time_point start;
  RayGenerator rays;
  VolumeSampler sampler;
  double stepMm = 0;
  std::vector<CastStats> perThread;
};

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

// The samples of one ray: s_k = t0 + k step for k in [0, count). When every sample lies within
// the voxel centres (and the volume is at least 2 wide on each axis) they are taken in float
// without clamping (`fast`); otherwise in double with clamping at the faces. Block casts with
// and without bricks take exactly these samples, so skipping cannot change a bit.
struct SampleRun {
  double t0 = 0, step = 1;
  int count = 0;
  bool fast = false;
  glm::vec3 p0f{0.0f}, dpf{0.0f};
  glm::dvec3 origin{0.0}, direction{0.0};
};

// The run of samples s_k = tStart + (k + 1/2) step with s_k < tEnd that lie in [boxT0, boxT1].
inline SampleRun sampleRun(const VolumeSampler& s, const IndexRay& r, double tStart, double tEnd, double step, double boxT0, double boxT1) {
  SampleRun run;
  run.step = step;
  run.origin = r.origin;
  run.direction = r.direction;
  const double end = std::min(tEnd, boxT1);
  const double kFirst = std::max(0.0, std::ceil((boxT0 - tStart) / step - 0.5));
  const double kEnd = std::max(kFirst, std::ceil((end - tStart) / step - 0.5));  // s_k < end for k < kEnd
  run.count = static_cast<int>(std::min(kEnd - kFirst, 1e9));
  run.t0 = tStart + (kFirst + 0.5) * step;
  if (run.count <= 0) return run;
  const glm::dvec3 p0 = r.origin + run.t0 * r.direction, p1 = r.origin + (run.t0 + (run.count - 1) * step) * r.direction;
  const std::int64_t* n = s.dims();
  bool inside = n[0] >= 2 && n[1] >= 2 && n[2] >= 2;
  for (int a = 0; a < 3 && inside; ++a)
    inside = std::min(p0[a], p1[a]) >= 0.0 && std::max(p0[a], p1[a]) <= static_cast<double>(n[a] - 1);
  run.fast = inside;
  run.p0f = glm::vec3(p0);
  run.dpf = glm::vec3(step * r.direction);
  return run;
}

// The trilinear sample at float index position p within the voxel centres (a volume at least 2
// wide on each axis). It clamps only the cell index: rounding can put p a float ulp past the last
// voxel centre, and its fraction then stays within [0, 1].
inline float trilinearFast(const VolumeSampler& s, const glm::vec3& p) {
  const std::int64_t* n = s.dims();
  const std::int64_t sy = n[0], sz = n[0] * n[1];
  const int x0 = std::clamp(static_cast<int>(p.x), 0, static_cast<int>(n[0] - 2));
  const int y0 = std::clamp(static_cast<int>(p.y), 0, static_cast<int>(n[1] - 2));
  const int z0 = std::clamp(static_cast<int>(p.z), 0, static_cast<int>(n[2] - 2));
  const float fx = p.x - static_cast<float>(x0), fy = p.y - static_cast<float>(y0), fz = p.z - static_cast<float>(z0);
  const std::uint16_t* c = s.voxels() + x0 + sy * y0 + sz * z0;
  const float c000 = c[0], c100 = c[1], c010 = c[sy], c110 = c[sy + 1];
  const float c001 = c[sz], c101 = c[sz + 1], c011 = c[sz + sy], c111 = c[sz + sy + 1];
  const float c00 = c000 + fx * (c100 - c000), c10 = c010 + fx * (c110 - c010);
  const float c01 = c001 + fx * (c101 - c001), c11 = c011 + fx * (c111 - c011);
  const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
  return c0 + fz * (c1 - c0);
}

// Sample k of a run.
inline float sampleOf(const VolumeSampler& s, const SampleRun& run, int k) {
  if (!run.fast) return s.sample(run.origin + (run.t0 + k * run.step) * run.direction);
  return trilinearFast(s, run.p0f + static_cast<float>(k) * run.dpf);
}

// mip_run_x8.cpp: the MIP of a fast run eight samples at a time (AVX2). Each sample is the
// scalar fast path's float arithmetic in the same order and the first strict maximum is kept, so
// the answer is mipOfRun's to the bit.
bool haveWideMip();
void mipOfFastRunWide(const VolumeSampler& s, const SampleRun& run, MipSample& m);
// trilinearFast at eight positions (AVX2), the same bits.
void trilinearFast8(const VolumeSampler& s, const float* px, const float* py, const float* pz, float* out);

// The MIP of a run: the first strict maximum.
inline void mipOfRun(const VolumeSampler& s, const SampleRun& run, MipSample& m) {
  if (run.fast && s.wideMip()) {
    mipOfFastRunWide(s, run, m);
    return;
  }
  int bestK = -1;
  float best = m.value;
  for (int k = 0; k < run.count; ++k) {
    const float v = sampleOf(s, run, k);
    if (v > best) {
      best = v;
      bestK = k;
    }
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
// sample (in cache) and are taken eight at a time where the CPU allows. The sampling at the step
// still finds which peak; this only sharpens its height and depth. Candidates stay within
// [lo, hi) (the interval and the volume box along the ray); the first strict maximum wins.
inline void refinePeak(const VolumeSampler& s, const IndexRay& r, double lo, double hi, double step, MipSample& m) {
  if (m.value < 0.0f) return;
  static constexpr double kOffsets[8] = {-0.375, -0.25, -0.125, -0.0625, 0.0625, 0.125, 0.25, 0.375};
  const std::int64_t* n = s.dims();
  const bool wideVolume = n[0] >= 2 && n[1] >= 2 && n[2] >= 2;
  double t[8];
  bool valid[8], inside[8];
  alignas(32) float px[8], py[8], pz[8], v[8];
  bool allInside = wideVolume;
  for (int j = 0; j < 8; ++j) {
    t[j] = m.t + kOffsets[j] * step;
    valid[j] = t[j] >= lo && t[j] < hi;
    const glm::dvec3 p = r.origin + t[j] * r.direction;
    inside[j] = wideVolume && p.x >= 0 && p.y >= 0 && p.z >= 0 && p.x <= static_cast<double>(n[0] - 1) &&
                p.y <= static_cast<double>(n[1] - 1) && p.z <= static_cast<double>(n[2] - 1);
    allInside = allInside && (inside[j] || !valid[j]);
    px[j] = static_cast<float>(inside[j] ? p.x : 0.0);
    py[j] = static_cast<float>(inside[j] ? p.y : 0.0);
    pz[j] = static_cast<float>(inside[j] ? p.z : 0.0);
  }
  if (allInside && s.wideMip()) {
    trilinearFast8(s, px, py, pz, v);
  } else {
    for (int j = 0; j < 8; ++j)
      if (valid[j]) v[j] = inside[j] ? trilinearFast(s, glm::vec3(px[j], py[j], pz[j])) : s.sample(r.origin + t[j] * r.direction);
  }
  const double centre = m.t;
  for (int j = 0; j < 8; ++j) {
    if (!valid[j]) continue;
    ++m.samples;
    if (v[j] > m.value) {
      m.value = v[j];
      m.t = centre + kOffsets[j] * step;
    }
  }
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
