#pragma once
// Small scenes for tests: trees from polylines, random trees, volumes from a function.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <vector>

#include "model/phantom.h"
#include "model/vessel_tree.h"
#include "model/volume.h"

namespace tc::test {

struct Polyline {
  int id, parent = -1, parentPoint = -1;
  std::vector<TubePoint> points;
};

inline VesselTree treeOf(const std::vector<Polyline>& lines) {
  VesselTreeBuilder b;
  for (const Polyline& l : lines) b.addVessel(l.id, l.parent, l.parentPoint, l.points);
  return std::move(b).build();
}

// A straight vessel from a to b with n points of radius r.
inline Polyline straight(int id, glm::dvec3 a, glm::dvec3 b, int n, double r) {
  Polyline l{id, -1, -1, {}};
  for (int i = 0; i < n; ++i) l.points.push_back({a + (b - a) * (n > 1 ? double(i) / (n - 1) : 0.0), r});
  return l;
}

// A random branching tree inside the cube [-20, 20]^3 mm: random walks with radii from
// `rMin` to `rMax`, point spacing from 0.3 to 4 mm (sparse and dense), children attached.
inline VesselTree randomTree(std::uint64_t seed, int vessels, double rMin = 0.05, double rMax = 3.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Polyline> lines;
  for (int v = 0; v < vessels; ++v) {
    Polyline l{v * 3 + 1, -1, -1, {}};  // ids not equal to indices on purpose
    glm::dvec3 p(u(rng) * 30 - 15, u(rng) * 30 - 15, u(rng) * 30 - 15);
    double r = rMin + (rMax - rMin) * std::pow(u(rng), 2.0);
    if (v > 0 && u(rng) < 0.7) {
      const Polyline& parent = lines[static_cast<std::size_t>(rng() % lines.size())];
      l.parent = parent.id;
      l.parentPoint = static_cast<int>(rng() % parent.points.size());
      p = parent.points[static_cast<std::size_t>(l.parentPoint)].positionMm;
      r = std::min(r, parent.points[static_cast<std::size_t>(l.parentPoint)].radiusMm);
      l.points.push_back(parent.points[static_cast<std::size_t>(l.parentPoint)]);
    }
    glm::dvec3 dir = glm::normalize(glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
    const double spacing = 0.3 + 3.7 * u(rng) * u(rng);
    const int n = 2 + static_cast<int>(rng() % 30);
    for (int i = l.points.empty() ? 0 : 1; i < n; ++i) {
      l.points.push_back({p, r});
      dir = glm::normalize(dir + 0.4 * glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
      p = glm::clamp(p + spacing * dir, glm::dvec3(-20), glm::dvec3(20));
      r = std::max(rMin, r * (0.9 + 0.2 * u(rng)));
    }
    lines.push_back(std::move(l));
  }
  return treeOf(lines);
}

// A volume of dims n with the given spacing/origin/direction, voxels from f(index) in 0..65535.
inline Volume volumeOf(std::array<std::int64_t, 3> n, glm::dvec3 spacing, glm::dvec3 origin, glm::dmat3 direction,
                       const std::function<double(glm::dvec3 world)>& f) {
  Volume v;
  v.dims = n;
  v.spacingMm = spacing;
  v.originMm = origin;
  v.direction = direction;
  void* buffer = allocateConversionBuffer(ElementType::UInt16, v.voxelCount());
  auto* p = static_cast<std::uint16_t*>(buffer);
  for (std::int64_t z = 0; z < n[2]; ++z)
    for (std::int64_t y = 0; y < n[1]; ++y)
      for (std::int64_t x = 0; x < n[0]; ++x)
        *p++ = static_cast<std::uint16_t>(std::clamp(f(v.worldFromIndex(glm::dvec3(x, y, z))), 0.0, 65535.0));
  adoptAndQuantize(v, buffer, ElementType::UInt16, v.voxelCount());
  return v;
}

// The box [0, extentMm] of world space whichever way the axes run (a flipped axis starts at the
// box's far side), sampled at `spacing`, voxels from f(world) as in volumeOf.
inline Volume boxVolumeOf(glm::dvec3 extentMm, glm::dvec3 spacing, glm::dmat3 direction, const std::function<double(glm::dvec3 world)>& f) {
  glm::dvec3 origin(0);
  for (int a = 0; a < 3; ++a)
    if (direction[a][a] < 0) origin[a] = extentMm[a];
  const std::array<std::int64_t, 3> n{static_cast<std::int64_t>(extentMm.x / spacing.x) + 1, static_cast<std::int64_t>(extentMm.y / spacing.y) + 1,
                                      static_cast<std::int64_t>(extentMm.z / spacing.z) + 1};
  return volumeOf(n, spacing, origin, direction, f);
}

// The distance from p to the segment ab.
inline double distanceToSegment(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
  const double t = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
  return glm::distance(p, a + t * (b - a));
}

// The built-in phantom at test size, built once.
inline const Scene& smallPhantom() {
  static const Scene s = [] {
    PhantomOptions o;
    o.size = 64;
    o.spacingMm = 0.8;
    return makePhantom(o);
  }();
  return s;
}

}  // namespace tc::test
