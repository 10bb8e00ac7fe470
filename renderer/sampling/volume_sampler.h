#pragma once
// Sampling the volume along rays: rays are taken to index space once per pixel, samples are
// trilinear on the 16-bit store (model/trilinear.h, the one kernel) with integer strides,
// clamped to the last voxel centres. A ray's samples form a run; the selective and block casts
// of every mode take the same runs, so they see the same samples.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "model/trilinear.h"
#include "model/vessel_tree.h"
#include "model/volume.h"
#include "renderer/camera.h"

namespace tc {

// Which vessels a selective ray samples. The paper's rule casts through the nearest vessel's
// interval only; where a vessel's silhouette grazes another in front of it, the ray then sees
// only the front wall's partial volume and the back vessel shows a dark seam. Through every
// vessel, the ray samples all the vessels it meets (never the gaps between them), and the pixel
// is named after the vessel that holds the sample kept.
enum class RayVessels {
  Every,    // all vessel intervals on the ray (the default)
  Nearest,  // the nearest vessel's interval only (the paper)
};
const char* rayVesselsName(RayVessels v);                  // "every", "nearest"
bool parseRayVessels(const std::string& name, RayVessels& out);  // false if unknown

// How rays are sampled: the casts' part of the view settings.
struct SampleSettings {
  double stepVoxels = 0.5;  // sample step, in units of the smallest voxel spacing
  bool refinePeak = true;   // MIP: sharpen each ray's maximum between samples (refinePeak)
  RayVessels vessels = RayVessels::Every;  // selective path
};

// Whether the CPU runs the eight-wide AVX2 kernels (renderer/cast/mip_run_x8.cpp); TC_SCALAR=1
// forces the scalar ones, for comparisons.
bool haveWideMip();

struct IndexRay {
  glm::dvec3 origin, direction;  // index units; direction is index units per mm of the world ray
};

class VolumeSampler {
 public:
  explicit VolumeSampler(const Volume& v);

  IndexRay toIndex(const Ray& r) const { return {indexFromWorld_ * (r.origin - originMm_), indexFromWorld_ * r.direction}; }
  glm::dvec3 indexOf(const glm::dvec3& pointMm) const { return indexFromWorld_ * (pointMm - originMm_); }
  glm::dvec3 indexStep(const glm::dvec3& stepMm) const { return indexFromWorld_ * stepMm; }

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
    return trilinearCell(voxels_ + x0 + sy_ * y0 + sz_ * z0, dx, dy, dz, fx, fy, fz);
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

// The sample step in mm: `stepVoxels` of the smallest voxel spacing (at least 1e-6 of it).
inline double stepMmFor(const VolumeSampler& sampler, double stepVoxels) { return std::max(1e-6, stepVoxels) * sampler.minSpacingMm(); }

// The box of the tree's bounds (with radii) in index space (all eight corners, for oblique
// or flipped axes), within [lo, hi]: the block casts' "vessels' box".
void clipToTreeBox(const Volume& volume, const VesselTree& tree, glm::dvec3& lo, glm::dvec3& hi);

// The samples of one ray: s_k = t0 + k step for k in [0, count). Those whose positions lie
// within the voxel centres, a span [fastBegin, fastEnd) (on a volume at least 2 wide on each
// axis), are taken in float without clamping, at p0f + (k - fastBegin) dpf; the others (a ray's
// first and last half voxel inside the box) in double with clamping at the faces. `fast`: the
// whole run is that span. Casts with and without bricks take exactly these samples, so skipping
// cannot change a bit.
struct SampleRun {
  double t0 = 0, step = 1;
  int count = 0;
  int fastBegin = 0, fastEnd = 0;
  bool fast = false;
  glm::vec3 p0f{0.0f}, dpf{0.0f};
  glm::dvec3 origin{0.0}, direction{0.0};
};

// The span of samples k in [0, count) whose positions p0 + k d (index space) lie within the voxel
// centres, a thousandth of a voxel clear of them (float rounding stays inside); empty if none.
inline void fastSpanOf(const std::int64_t* n, const glm::dvec3& p0, const glm::dvec3& d, int count, int& begin, int& end) {
  constexpr double kClear = 1e-3;
  // Most runs lie wholly inside: when the first and last positions are clear of the faces, every
  // position between them is (the box is convex), and the divisions below are not needed.
  const auto clear = [&](const glm::dvec3& p) {
    for (int a = 0; a < 3; ++a)
      if (!(p[a] >= kClear && p[a] <= static_cast<double>(n[a] - 1) - kClear)) return false;
    return true;
  };
  if (count > 0 && clear(p0) && clear(p0 + static_cast<double>(count - 1) * d)) {
    begin = 0;
    end = count;
    return;
  }
  double lo = 0, hi = count;  // k in [lo, hi)
  for (int a = 0; a < 3; ++a) {
    const double top = static_cast<double>(n[a] - 1) - kClear;
    if (n[a] < 2) hi = lo;
    if (d[a] == 0) {
      if (!(p0[a] >= kClear && p0[a] <= top)) hi = lo;
      continue;
    }
    const double k0 = (kClear - p0[a]) / d[a], k1 = (top - p0[a]) / d[a];
    lo = std::max(lo, std::ceil(std::min(k0, k1)));
    hi = std::min(hi, std::floor(std::max(k0, k1)) + 1);
  }
  begin = static_cast<int>(std::clamp(lo, 0.0, static_cast<double>(count)));
  end = std::max(begin, static_cast<int>(std::clamp(hi, 0.0, static_cast<double>(count))));
  const auto inside = [&](int k) {
    const glm::dvec3 p = p0 + static_cast<double>(k) * d;
    for (int a = 0; a < 3; ++a)
      if (!(p[a] >= 0.0 && p[a] <= static_cast<double>(n[a] - 1))) return false;
    return true;
  };
  while (begin < end && !inside(begin)) ++begin;  // the division's rounding, at the span's ends
  while (end > begin && !inside(end - 1)) --end;
}

// How many samples s_k = tStart + (k + 1/2) step with s_k < tEnd lie in [boxT0, boxT1], and the
// first one's k.
inline int sampleCount(double tStart, double tEnd, double step, double boxT0, double boxT1, double& kFirst) {
  const double end = std::min(tEnd, boxT1);
  kFirst = std::max(0.0, std::ceil((boxT0 - tStart) / step - 0.5));
  const double kEnd = std::max(kFirst, std::ceil((end - tStart) / step - 0.5));  // s_k < end for k < kEnd
  return static_cast<int>(std::min(kEnd - kFirst, 1e9));
}

// The run of samples s_k = tStart + (k + 1/2) step with s_k < tEnd that lie in [boxT0, boxT1].
inline SampleRun sampleRun(const VolumeSampler& s, const IndexRay& r, double tStart, double tEnd, double step, double boxT0, double boxT1) {
  SampleRun run;
  run.step = step;
  run.origin = r.origin;
  run.direction = r.direction;
  double kFirst;
  run.count = sampleCount(tStart, tEnd, step, boxT0, boxT1, kFirst);
  run.t0 = tStart + (kFirst + 0.5) * step;
  if (run.count <= 0) return run;
  const glm::dvec3 p0 = r.origin + run.t0 * r.direction, d = step * r.direction;
  fastSpanOf(s.dims(), p0, d, run.count, run.fastBegin, run.fastEnd);
  run.fast = run.fastBegin == 0 && run.fastEnd == run.count;
  run.p0f = glm::vec3(r.origin + (run.t0 + run.fastBegin * step) * r.direction);
  run.dpf = glm::vec3(d);
  return run;
}

// Whether sample k of a run is taken in float, and where.
inline bool inFastSpan(const SampleRun& run, int k) { return k >= run.fastBegin && k < run.fastEnd; }
inline glm::vec3 fastPosition(const SampleRun& run, int k) { return run.p0f + static_cast<float>(k - run.fastBegin) * run.dpf; }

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
  return trilinearCell(s.voxels() + x0 + sy * y0 + sz * z0, 1, sy, sz, fx, fy, fz);
}

// Sample k of a run.
inline float sampleOf(const VolumeSampler& s, const SampleRun& run, int k) {
  if (!inFastSpan(run, k)) return s.sample(run.origin + (run.t0 + k * run.step) * run.direction);
  return trilinearFast(s, fastPosition(run, k));
}

}  // namespace tc
