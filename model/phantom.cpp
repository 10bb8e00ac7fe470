#include "phantom.h"

#include "cerebral_tree.h"
#include "deterministic_random.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tc {

using Random = DeterministicRandom;

// The cerebral-like tree grown in the phantom's box; its aneurysm and clot beside mid-size
// vessels.
VesselTree makePhantomTree(const PhantomOptions& o, AngiogramStyle* pathology) {
  const glm::dvec3 extent = glm::dvec3(o.size, o.size, std::max(1, o.size / 2)) * o.spacingMm;
  CerebralTreeOptions c;
  c.lo = -0.5 * extent;
  c.hi = 0.5 * extent;
  c.seed = o.seed;
  c.roots = 1;
  c.rootRadiusMm = std::clamp(0.035 * extent.x, 1.0, 4.0);
  c.territories = o.size >= 384 ? 2000 : 600;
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
  scene.volume = volumeAround(tree, spacingMm, kAngiogramPadMm);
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
