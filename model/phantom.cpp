#include "phantom.h"

#include "cerebral_tree.h"
#include "deterministic_random.h"
#include "perpendicular.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tc {

namespace {

using Random = DeterministicRandom;

struct Grower {
  Grower(Random r, glm::dvec3 l, glm::dvec3 h) : rng(r), lo(l), hi(h) {}
  Random rng;
  glm::dvec3 lo, hi;  // where vessels may run (world mm)
  double stepMm = 0.2;
  int maxGeneration = 4;
  VesselTreeBuilder builder;
  int nextId = 1;
  std::vector<std::pair<glm::dvec3, double>> sideSites;  // (point, radius) of mid-size vessels

  // Grows one vessel from `start` along `dir`, then its children; returns its id.
  void grow(int parentId, int parentPoint, const std::vector<TubePoint>& prefix, glm::dvec3 dir, double radius, int generation) {
    const int id = nextId++;
    std::vector<TubePoint> pts = prefix;
    glm::dvec3 p = pts.back().positionMm;
    const double length = std::min(10.0 * radius + 9.0, 0.7 * (hi.x - lo.x));
    const int steps = std::max(8, static_cast<int>(length / stepMm));
    const double endRadius = std::max(std::min(radius, 0.3), radius * 0.8);
    glm::dvec3 bend = anyPerpendicular(dir);
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const glm::dvec3 halfSize = 0.5 * (hi - lo);
    for (int s = 1; s <= steps; ++s) {
      // A slowly turning bend direction gives smooth, vessel-like curvature.
      bend = glm::normalize(bend + 0.15 * rng.unitVector());
      bend = glm::normalize(bend - glm::dot(bend, dir) * dir + 1e-9);
      dir = glm::normalize(dir + stepMm * 0.06 * bend);
      // Steer back inside when nearing the box walls.
      const glm::dvec3 rel = (p - centre) / halfSize;
      for (int a = 0; a < 3; ++a) {
        if (std::abs(rel[a]) > 0.6) dir[a] -= 0.05 * rel[a];
        if (std::abs(rel[a]) > 0.8 && dir[a] * rel[a] > 0) dir[a] = -0.5 * dir[a];  // turn back before the wall
      }
      dir = glm::normalize(dir);
      p += stepMm * dir;
      const double t = static_cast<double>(s) / steps;
      pts.push_back({p, radius + t * (endRadius - radius)});
    }
    builder.addVessel(id, parentId, parentPoint, pts);
    if (radius > 0.9 && radius < 2.2) sideSites.emplace_back(pts[pts.size() / 2].positionMm, pts[pts.size() / 2].radiusMm);
    if (generation >= maxGeneration) return;
    // Two children, at distinct points along the vessel, thinner (about Murray's law).
    for (int c = 0; c < 2; ++c) {
      const int at = static_cast<int>(static_cast<double>(pts.size() - 1) * (c == 0 ? rng.uniform(0.45, 0.6) : rng.uniform(0.85, 1.0)));
      const TubePoint& attach = pts[static_cast<std::size_t>(at)];
      const double childRadius = std::max(0.3, attach.radiusMm * rng.uniform(0.55, 0.72));
      const glm::dvec3 local = at + 1 < static_cast<int>(pts.size()) ? glm::normalize(pts[static_cast<std::size_t>(at) + 1].positionMm - attach.positionMm) : dir;
      const double angle = rng.uniform(0.5, 1.1);  // radians off the parent's direction
      const glm::dvec3 side = glm::normalize(anyPerpendicular(local) * std::cos(rng.uniform(0, 6.28)) +
                                             glm::cross(local, anyPerpendicular(local)) * std::sin(rng.uniform(0, 6.28)) + 1e-9);
      const glm::dvec3 childDir = glm::normalize(std::cos(angle) * local + std::sin(angle) * side);
      grow(id, at, {attach}, childDir, childRadius, generation + 1);
    }
  }
};

}  // namespace

// The grown cerebral tree in the phantom's box; its aneurysm and clot beside mid-size vessels.
VesselTree cerebralPhantomTree(const PhantomOptions& o, const glm::dvec3& extent, AngiogramStyle* pathology) {
  CerebralTreeOptions c;
  c.lo = -0.5 * extent;
  c.hi = 0.5 * extent;
  c.seed = o.seed;
  c.rootRadiusMm = std::clamp(0.025 * extent.x, 1.0, 3.0);
  c.maxVessels = o.size >= 384 ? 600 : 150;
  VesselTree tree = growCerebralTree(c);
  if (!pathology) return tree;
  std::vector<TubePoint> sites;
  for (std::size_t v = 0; v < tree.vesselCount(); ++v) {
    const auto pts = tree.pointsOf(static_cast<int>(v));
    const TubePoint mid = pts[pts.size() / 2];
    if (mid.radiusMm >= 0.6 && mid.radiusMm <= 2.2 && pts.size() > 20) sites.push_back(mid);
  }
  if (sites.empty()) return tree;
  Random pick(o.seed ^ 0xA5A5);
  const TubePoint& a = sites[sites.size() / 3];
  const double bulge = std::max(1.6 * a.radiusMm, 1.5);
  pathology->aneurysms.push_back({a.positionMm + pick.unitVector() * (a.radiusMm + 0.6 * bulge), bulge});
  const TubePoint& b = sites[(2 * sites.size()) / 3];
  const double clotRadius = std::max(3.0, 0.06 * extent.x);
  pathology->blobs.push_back({b.positionMm + pick.unitVector() * (b.radiusMm + clotRadius + 1.0), clotRadius});
  return tree;
}

VesselTree makePhantomTree(const PhantomOptions& o, AngiogramStyle* pathology) {
  const glm::dvec3 extent = glm::dvec3(o.size, o.size, std::max(1, o.size / 2)) * o.spacingMm;
  if (o.cerebral) return cerebralPhantomTree(o, extent, pathology);
  Grower g(Random(o.seed), -0.5 * extent, 0.5 * extent);
  const int roots = std::max(2, o.size / 64);
  g.maxGeneration = o.size >= 384 ? 6 : 5;
  for (int r = 0; r < roots; ++r) {
    // Roots enter from the bottom of the box (like carotids and vertebrals) and rise.
    const double u = (r + 0.5) / roots;
    const glm::dvec3 start(g.lo.x + extent.x * (0.2 + 0.6 * u), g.lo.y + extent.y * g.rng.uniform(0.3, 0.7), g.lo.z + 0.15 * extent.z);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(g.rng.uniform(-0.3, 0.3), g.rng.uniform(-0.3, 0.3), 1.0));
    g.grow(Vessel::kNoParent, -1, {{start, 3.5}}, dir, 3.5, 1);
  }
  if (pathology && !g.sideSites.empty()) {
    Random pick(o.seed ^ 0xA5A5);
    // The aneurysm: a bulge beside a mid-size vessel, out of the tree; its neck lies within
    // about twice the vessel radius of the centerline.
    const auto& [site, r] = g.sideSites[g.sideSites.size() / 3];
    const glm::dvec3 out = pick.unitVector();
    const double bulge = std::max(1.6 * r, 1.5);
    pathology->aneurysms.push_back({site + out * (r + 0.6 * bulge), bulge});
    // The clot: a bright blob beside a few vessels near the middle of the scene.
    const auto& [clotSite, clotR] = g.sideSites[(2 * g.sideSites.size()) / 3];
    const double clotRadius = std::max(3.0, 0.06 * extent.x);
    pathology->blobs.push_back({clotSite + pick.unitVector() * (clotR + clotRadius + 1.0), clotRadius});
  }
  return std::move(g.builder).build();
}

namespace {

// The tree with one more root vessel alongside the first root's middle half, its wall touching.
VesselTree withTouchingVessel(const VesselTree& tree) {
  VesselTreeBuilder b;
  for (std::size_t i = 0; i < tree.vesselCount(); ++i) {
    const Vessel& v = tree.vessels()[i];
    b.addVessel(v.id, v.parentId, v.parentPoint, tree.pointsOf(static_cast<int>(i)));
  }
  const auto first = tree.pointsOf(tree.roots().front());
  const std::size_t a = first.size() / 4, e = 3 * first.size() / 4;
  const glm::dvec3 along = glm::normalize(first[e].positionMm - first[a].positionMm);
  const glm::dvec3 side = glm::normalize(glm::cross(along, glm::dvec3(1, 0, 0)) + 1e-9);
  std::vector<TubePoint> pts;
  for (std::size_t k = a; k <= e; ++k) {
    const double r = 0.7 * first[k].radiusMm;
    pts.push_back({first[k].positionMm + side * (first[k].radiusMm + r), r});
  }
  int id = 0;
  for (const Vessel& v : tree.vessels()) id = std::max(id, v.id);
  b.addVessel(id + 1, Vessel::kNoParent, -1, pts);
  return std::move(b).build();
}

// Bright skin patches at the box's sides and specks in the tissue (deterministic).
void addHeadContext(AngiogramStyle& style, const Volume& v, std::uint64_t seed) {
  const double spacing = std::min({v.spacingMm.x, v.spacingMm.y, v.spacingMm.z});
  style.skinThicknessMm = 4.0 * spacing;
  Random rng(seed ^ 0x5EC5);
  for (int k = 0; k < 40; ++k) {
    const glm::dvec3 u(rng.uniform(0.15, 0.85), rng.uniform(0.15, 0.85), rng.uniform(0.05, 0.95));
    const glm::dvec3 index = u * (glm::dvec3(v.dims[0], v.dims[1], v.dims[2]) - 1.0);
    style.specks.push_back({v.worldFromIndex(index), 1.2 * spacing});
  }
}

}  // namespace

Sphere phantomBone(const VesselTree& tree, const PhantomOptions& o) {
  const auto pts = tree.pointsOf(tree.roots().front());
  const TubePoint at = pts[pts.size() / 4];
  const double r = 0.1 * o.size * o.spacingMm;
  return {at.positionMm + glm::dvec3(0, 1, 0) * (at.radiusMm + r), r};
}

Scene makePhantom(const PhantomOptions& o) {
  Scene scene;
  AngiogramStyle style;
  style.seed = o.seed;
  style.noiseSigma *= o.noiseScale;
  style.biasAmplitude = o.biasAmplitude;
  scene.tree = makePhantomTree(o, &style);
  if (o.touching) scene.tree = withTouchingVessel(scene.tree);
  Volume& v = scene.volume;
  v.dims = {o.size, o.size, std::max(1, o.size / 2)};
  if (o.head) {  // room for the skin outside the vessels, as the skull keeps it apart in a head
    v.dims[0] = v.dims[1] = o.size * 8 / 5;
  }
  v.spacingMm = glm::dvec3(o.spacingMm);
  // Centred on the world origin, so default cameras look at the middle.
  v.originMm = -0.5 * (glm::dvec3(v.dims[0], v.dims[1], v.dims[2]) - 1.0) * o.spacingMm;
  if (o.bone) style.bones.push_back(phantomBone(scene.tree, o));
  if (o.head) addHeadContext(style, v, o.seed);
  rasterizeAngiogram(v, scene.tree, style);
  return scene;
}

Scene makeAngiogramAround(VesselTree tree, double spacingMm, std::uint64_t seed, bool head) {
  Scene scene;
  scene.volume = volumeAround(tree, spacingMm, 6.0);
  AngiogramStyle style;
  style.seed = seed;
  // The clot beside the vessel nearest to the middle of those with radius >= 1 mm.
  const glm::dvec3 mid = tree.bounds().centre();
  double best = 1e300;
  TubePoint site{};
  for (const TubePoint& p : tree.points())
    if (p.radiusMm >= 1.0 && glm::distance(p.positionMm, mid) < best) {
      best = glm::distance(p.positionMm, mid);
      site = p;
    }
  if (best < 1e300) style.blobs.push_back({site.positionMm + glm::dvec3(0, 0, site.radiusMm + 5.0), 4.0});
  scene.tree = std::move(tree);
  if (head) addHeadContext(style, scene.volume, seed);
  rasterizeAngiogram(scene.volume, scene.tree, style);
  return scene;
}

}  // namespace tc
