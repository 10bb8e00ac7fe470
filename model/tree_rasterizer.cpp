#include "tree_rasterizer.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <thread>

namespace tc {

namespace {

std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double uniform01(std::uint64_t& s) { return (static_cast<double>(splitmix(s) >> 11) + 0.5) * 0x1.0p-53; }

// Occupancy in [0, 1] of a blurred solid whose surface is `signedDistanceMm` away (negative
// inside): the partial-volume profile of an edge seen through a Gaussian point-spread function.
double occupancy(double signedDistanceMm, double sigmaMm) {
  return 0.5 * std::erfc(signedDistanceMm / (std::sqrt(2.0) * sigmaMm));
}

template <typename F>
void parallelSlabs(std::int64_t nz, F&& work) {
  const unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    const std::int64_t z0 = nz * t / threads, z1 = nz * (t + 1) / threads;
    pool.emplace_back([&, z0, z1] { work(z0, z1); });
  }
  for (auto& th : pool) th.join();
}

}  // namespace

Volume volumeAround(const VesselTree& tree, double spacingMm, double padMm) {
  const Bounds b = tree.bounds(true);
  Volume v;
  v.spacingMm = glm::dvec3(spacingMm);
  for (int a = 0; a < 3; ++a) {
    const double lo = b.lo[a] - padMm, hi = b.hi[a] + padMm;
    v.dims[static_cast<std::size_t>(a)] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil((hi - lo) / spacingMm)) + 1);
    v.originMm[a] = lo;
  }
  return v;
}

namespace {

// The voxel grid being stamped, and the blur of the vessel walls.
struct StampGrid {
  std::uint16_t* occ;
  std::int64_t nx, ny, nz;
  glm::dmat3 worldFromIndex, toIndex;
  glm::dvec3 origin;
  double sigma, reach;
};

// Occupancy of a solid given as a capsule with radii r0 -> r1 (a sphere when a == b), kept as the
// maximum per voxel, over the slices [z0, z1).
void stampCapsule(const StampGrid& g, const glm::dvec3& a, double r0, const glm::dvec3& b, double r1, std::int64_t z0, std::int64_t z1) {
  const double rMax = std::max(r0, r1) + g.reach;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const glm::dvec3& c : {a, b})
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p = c + glm::dvec3(corner & 1 ? rMax : -rMax, corner & 2 ? rMax : -rMax, corner & 4 ? rMax : -rMax);
      const glm::dvec3 idx = g.toIndex * (p - g.origin);
      lo = glm::min(lo, idx);
      hi = glm::max(hi, idx);
    }
  const auto clampAxis = [](double v, std::int64_t n) { return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(v)), 0, n - 1); };
  const std::int64_t x0 = clampAxis(lo.x, g.nx), x1 = clampAxis(hi.x + 1, g.nx);
  const std::int64_t y0 = clampAxis(lo.y, g.ny), y1 = clampAxis(hi.y + 1, g.ny);
  const std::int64_t za = std::max(z0, clampAxis(lo.z, g.nz)), zb = std::min(z1 - 1, clampAxis(hi.z + 1, g.nz));
  if (hi.x < 0 || hi.y < 0 || hi.z < 0 || lo.x > static_cast<double>(g.nx - 1) || lo.y > static_cast<double>(g.ny - 1) ||
      lo.z > static_cast<double>(g.nz - 1))
    return;
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  for (std::int64_t z = za; z <= zb; ++z)
    for (std::int64_t y = y0; y <= y1; ++y)
      for (std::int64_t x = x0; x <= x1; ++x) {
        const glm::dvec3 p = g.origin + g.worldFromIndex * glm::dvec3(x, y, z);
        const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
        const double d = glm::distance(p, a + t * ab) - (r0 + t * (r1 - r0));
        if (d > g.reach) continue;
        const auto o = static_cast<std::uint16_t>(std::lround(65535.0 * occupancy(d, g.sigma)));
        std::uint16_t& cell = g.occ[static_cast<std::size_t>(x + g.nx * (y + g.ny * z))];
        cell = std::max(cell, o);
      }
}

// The skin's occupancy at box position u (0..1 per axis): a vertical elliptic shell at 0.92 of
// the half extent, `thickness` thick (in box units), with eight gaps between its patches.
double skinOccupancy(const glm::dvec3& u, double thickness) {
  const double ex = (u.x - 0.5) / 0.46, ey = (u.y - 0.5) / 0.46;
  const double rho = std::sqrt(ex * ex + ey * ey);
  if (std::abs(rho - 1.0) * 0.46 > 0.5 * thickness) return 0.0;
  const double sector = (std::atan2(ey, ex) + 3.141592653589793) * 8.0 / 6.283185307179586;
  return sector - std::floor(sector) < 0.1 ? 0.0 : 1.0;
}

// Occupancy to intensity in place over the slices [z0, z1): tissue to blood, the brighter blobs
// (a second, sparse pass), the bias field and the noise (a seeded stream per slice).
void shadeSlab(const StampGrid& g, const AngiogramStyle& style, std::int64_t z0, std::int64_t z1) {
  const auto blobOccupancy = [&](const glm::dvec3& p) {
    double best = 0.0;
    for (const Sphere& s : style.blobs) best = std::max(best, occupancy(glm::distance(p, s.centreMm) - s.radiusMm, 2.0 * g.sigma));
    return best;
  };
  const auto speckOccupancy = [&](const glm::dvec3& p) {
    double best = 0.0;
    for (const Sphere& s : style.specks) best = std::max(best, occupancy(glm::distance(p, s.centreMm) - s.radiusMm, g.sigma));
    return best;
  };
  const auto boneValue = [&](const glm::dvec3& p) {
    double best = 0.0;
    for (const Sphere& s : style.bones) {
      const double d = glm::distance(p, s.centreMm), outer = occupancy(d - s.radiusMm, g.sigma), inner = occupancy(d - 0.75 * s.radiusMm, g.sigma);
      best = std::max(best, style.tissue + (style.cortexValue - style.tissue) * (outer - inner) + (style.blood - style.tissue) * inner);
    }
    return best;
  };
  const glm::dvec3 extent = glm::dvec3(g.nx, g.ny, g.nz);
  const double skinThickness = style.skinThicknessMm / (static_cast<double>(g.nx) * glm::length(g.worldFromIndex[0]));  // in box units
  for (std::int64_t z = z0; z < z1; ++z) {
    std::uint64_t rng = style.seed * 0x100000001B3ull + static_cast<std::uint64_t>(z) * 0x9E3779B97F4A7C15ull;
    for (std::int64_t y = 0; y < g.ny; ++y)
      for (std::int64_t x = 0; x < g.nx; ++x) {
        const std::size_t i = static_cast<std::size_t>(x + g.nx * (y + g.ny * z));
        const double vessel = g.occ[i] / 65535.0;
        const glm::dvec3 u = glm::dvec3(x, y, z) / extent;  // 0..1 across the box
        const double bias = 1.0 + style.biasAmplitude * std::sin(2.1 * u.x + 0.7) * std::cos(1.7 * u.y - 0.4) * (0.6 + 0.4 * u.z);
        double value = style.tissue + (style.blood - style.tissue) * vessel;
        const glm::dvec3 p = g.origin + g.worldFromIndex * glm::dvec3(x, y, z);
        if (!style.blobs.empty()) {
          const double blob = blobOccupancy(p);
          if (blob > 0.0) value = value + (style.blobValue - value) * blob;
        }
        if (!style.bones.empty()) value = std::max(value, boneValue(p));
        if (skinThickness > 0.0 || !style.specks.empty()) {
          const double head = std::max(skinOccupancy(u, skinThickness), speckOccupancy(p));
          value = std::max(value, style.tissue + (style.skinValue - style.tissue) * head);
        }
        // Box-Muller: one Gaussian sample per voxel from two uniform ones.
        const double gauss = std::sqrt(-2.0 * std::log(uniform01(rng))) * std::cos(6.283185307179586 * uniform01(rng));
        value = bias * value + style.noiseSigma * gauss;
        g.occ[i] = static_cast<std::uint16_t>(std::clamp(std::lround(value), 0l, 65535l));
      }
  }
}

}  // namespace

void rasterizeAngiogram(Volume& volume, const VesselTree& tree, const AngiogramStyle& style) {
  const std::uint64_t count = volume.voxelCount();
  // Occupancy is accumulated as 16-bit fixed point in the voxel buffer itself, then turned into
  // intensities in place: one buffer for the whole scene.
  volume.voxels.reset(static_cast<std::uint16_t*>(std::calloc(count, sizeof(std::uint16_t))));
  if (!volume.voxels) throw std::bad_alloc();
  const glm::dmat3 worldFromIndex = volume.worldFromIndexLinear();
  const double minSpacing = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
  const double sigma = style.blurVoxels * minSpacing;
  const StampGrid g{volume.voxels.get(), volume.dims[0], volume.dims[1], volume.dims[2], worldFromIndex, glm::inverse(worldFromIndex),
                    volume.originMm, sigma, 3.0 * sigma};
  parallelSlabs(g.nz, [&](std::int64_t z0, std::int64_t z1) {
    for (std::size_t v = 0; v < tree.vesselCount(); ++v) {
      const auto pts = tree.pointsOf(static_cast<int>(v));
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const TubePoint& p = pts[i];
        const TubePoint& q = i + 1 < pts.size() ? pts[i + 1] : pts[i];
        stampCapsule(g, p.positionMm, p.radiusMm, q.positionMm, q.radiusMm, z0, z1);
      }
    }
    for (const Sphere& s : style.aneurysms) stampCapsule(g, s.centreMm, s.radiusMm, s.centreMm, s.radiusMm, z0, z1);
  });
  parallelSlabs(g.nz, [&](std::int64_t z0, std::int64_t z1) { shadeSlab(g, style, z0, z1); });
  volume.valueOffset = 0.0;
  volume.valueScale = 1.0;
  volume.sourceType = ElementType::UInt16;
  volume.quantizationErrorMax = 0.0;
  volume.updateStoredRange();
}

}  // namespace tc
