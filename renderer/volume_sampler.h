#pragma once
// Sampling the volume along rays: rays are taken to index space once per pixel, samples are
// trilinear on the 16-bit store with integer strides, clamped to the last voxel centres.
// One MIP kernel serves the selective and the block paths, so both see the same samples.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "camera.h"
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

  double minSpacingMm() const { return minSpacing_; }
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
};

// The running maximum along one ray.
struct MipSample {
  float value = -1.0f;  // stored units; < 0 while no sample was taken
  double t = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t samples = 0;
};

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
  const double end = std::min(tEnd, boxT1);
  double k = std::max(0.0, std::ceil((boxT0 - tStart) / step - 0.5));
  for (double t = tStart + (k + 0.5) * step; t < end; k += 1.0, t = tStart + (k + 0.5) * step) {
    const float v = s.sample(r.origin + t * r.direction);
    ++m.samples;
    if (v > m.value) {
      m.value = v;
      m.t = t;
    }
  }
}

}  // namespace tc
