#include "block_mip.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "tile_pool.h"

namespace tc {

namespace {

// Clips the ray o + t d (index space, d not unit) to the box [lo, hi]; false if it misses.
bool clipToBox(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi, double& t0, double& t1) {
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {  // parallel to this slab (+0 or -0): inside it or a miss
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    const double inv = 1.0 / d[a];
    double ta = (lo[a] - o[a]) * inv, tb = (hi[a] - o[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

// Trilinear sample of stored values at index position p, already clamped to [0, n-1].
inline float trilinear(const std::uint16_t* v, std::int64_t sx, std::int64_t sy, const std::int64_t n[3], double px, double py,
                       double pz) {
  const auto x0 = static_cast<std::int64_t>(px), y0 = static_cast<std::int64_t>(py), z0 = static_cast<std::int64_t>(pz);
  const float fx = static_cast<float>(px - static_cast<double>(x0)), fy = static_cast<float>(py - static_cast<double>(y0)),
              fz = static_cast<float>(pz - static_cast<double>(z0));
  const std::int64_t dx = x0 + 1 < n[0] ? 1 : 0, dy = y0 + 1 < n[1] ? sx : 0, dz = z0 + 1 < n[2] ? sy : 0;
  const std::uint16_t* c = v + x0 + sx * y0 + sy * z0;
  const float c00 = c[0] + fx * (static_cast<float>(c[dx]) - c[0]);
  const float c10 = c[dy] + fx * (static_cast<float>(c[dy + dx]) - c[dy]);
  const float c01 = c[dz] + fx * (static_cast<float>(c[dz + dx]) - c[dz]);
  const float c11 = c[dz + dy] + fx * (static_cast<float>(c[dz + dy + dx]) - c[dz + dy]);
  const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
  return c0 + fz * (c1 - c0);
}

}  // namespace

CastStats castBlockMip(const Volume& volume, const VesselTree* tree, const Camera& camera, const BlockMipOptions& o, Frame& frame) {
  const auto start = std::chrono::steady_clock::now();
  frame.resize(camera.width, camera.height);
  const RayGenerator rays(camera);
  const glm::dmat3 indexFromWorld = glm::inverse(volume.worldFromIndexLinear());
  const double minSpacing = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
  const double stepMm = std::max(1e-6, o.stepVoxels) * minSpacing;
  glm::dvec3 lo(-0.5), hi = glm::dvec3(volume.dims[0], volume.dims[1], volume.dims[2]) - 0.5;
  if (o.vesselBox && tree && !tree->empty()) {
    // The tree's box, in index space (all eight corners, for oblique volumes), within the volume.
    const Bounds b = tree->bounds(true);
    glm::dvec3 ilo(1e300), ihi(-1e300);
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 w(c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z);
      const glm::dvec3 i = volume.indexFromWorld(w);
      ilo = glm::min(ilo, i);
      ihi = glm::max(ihi, i);
    }
    lo = glm::max(lo, ilo);
    hi = glm::min(hi, ihi);
  }
  const std::int64_t n[3] = {volume.dims[0], volume.dims[1], volume.dims[2]};
  const std::int64_t sx = n[0], sy = n[0] * n[1];
  const std::uint16_t* voxels = volume.voxels.get();
  const int threads = o.threads > 0 ? o.threads : defaultThreadCount();
  std::vector<CastStats> perThread(static_cast<std::size_t>(threads));
  forEachTile(camera.width, camera.height, o.tileSize, threads, [&](const Tile& tile, int thread) {
    CastStats& st = perThread[static_cast<std::size_t>(thread)];
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x) {
        const std::size_t i = frame.index(x, y);
        const Ray r = rays.ray(x, y);
        const glm::dvec3 oi = indexFromWorld * (r.origin - volume.originMm);
        const glm::dvec3 di = indexFromWorld * r.direction;  // index units per mm
        double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
        if (!clipToBox(oi, di, lo, hi, t0, t1)) continue;
        ++st.raysCast;
        float best = -1.0f;
        double bestT = std::numeric_limits<double>::quiet_NaN();
        const double nx1 = static_cast<double>(n[0] - 1), ny1 = static_cast<double>(n[1] - 1), nz1 = static_cast<double>(n[2] - 1);
        for (double t = t0 + 0.5 * stepMm; t < t1; t += stepMm) {
          const glm::dvec3 p = oi + t * di;
          const float s = trilinear(voxels, sx, sy, n, std::clamp(p.x, 0.0, nx1), std::clamp(p.y, 0.0, ny1), std::clamp(p.z, 0.0, nz1));
          ++st.samples;
          if (s > best) {
            best = s;
            bestT = t;
          }
        }
        if (best >= 0.0f) {
          frame.value[i] = best;
          frame.depthMm[i] = static_cast<float>(bestT);
        }
      }
  });
  CastStats total;
  for (const CastStats& s : perThread) {
    total.raysCast += s.raysCast;
    total.samples += s.samples;
  }
  total.castMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return total;
}

void Frame::resize(int w, int h) {
  width = w;
  height = h;
  const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  value.assign(n, std::numeric_limits<float>::quiet_NaN());
  depthMm.assign(n, std::numeric_limits<float>::quiet_NaN());
  vesselId.assign(n, -1);
  pointId.assign(n, -1);
}

}  // namespace tc
