// The grown cerebral tree: Murray's law at every branch, no vessel entering another, roots from
// below, inside its box and filling it, the same tree for the same seed.
#include <gtest/gtest.h>

#include <cmath>

#include "model/cerebral_tree.h"

namespace tc {
namespace {

VesselTree grownTree() {
  CerebralTreeOptions o;
  o.rootRadiusMm = 1.28;
  o.territories = 600;
  return growCerebralTree(o);
}

TEST(CerebralTree, EveryBranchKeepsMurraysLaw) {
  const VesselTree t = grownTree();
  ASSERT_GT(t.vesselCount(), 30u);
  int branches = 0;
  for (std::size_t v = 0; v < t.vesselCount(); ++v) {
    const Vessel& child = t.vessels()[v];
    if (child.parentId == Vessel::kNoParent) continue;
    const int parent = t.indexOfId(child.parentId);
    ASSERT_GE(parent, 0);
    const auto pp = t.pointsOf(parent);
    const std::size_t at = static_cast<std::size_t>(child.parentPoint);
    ASSERT_LT(at + 1, pp.size()) << "a branch leaves before its parent ends";
    const double r0 = pp[at].radiusMm, r1 = pp[at + 1].radiusMm, r2 = t.pointsOf(static_cast<int>(v))[0].radiusMm;
    EXPECT_NEAR(std::pow(r1, 3) + std::pow(r2, 3), std::pow(r0, 3), 1e-9 * std::pow(r0, 3)) << "vessel " << child.id;
    ++branches;
  }
  EXPECT_GT(branches, 30);
}

// The path length through the tree from the root to point k of vessel v, and the chain of
// (vessel, point) from there up to the root.
struct TreePaths {
  const VesselTree& t;
  std::vector<std::vector<double>> arc;  // per vessel, per point
  explicit TreePaths(const VesselTree& tree) : t(tree), arc(tree.vesselCount()) {
    for (std::size_t v = 0; v < t.vesselCount(); ++v) {  // parents come first
      const auto pts = t.pointsOf(static_cast<int>(v));
      const Vessel& ves = t.vessels()[v];
      double a = ves.parentId == Vessel::kNoParent ? 0 : arc[static_cast<std::size_t>(t.indexOfId(ves.parentId))][static_cast<std::size_t>(ves.parentPoint)];
      for (std::size_t k = 0; k < pts.size(); ++k) {
        if (k > 0) a += glm::distance(pts[k].positionMm, pts[k - 1].positionMm);
        arc[v].push_back(a);
      }
    }
  }
  std::vector<std::pair<int, int>> chain(int v, int k) const {
    std::vector<std::pair<int, int>> c{{v, k}};
    for (;;) {
      const Vessel& ves = t.vessels()[static_cast<std::size_t>(c.back().first)];
      if (ves.parentId == Vessel::kNoParent) return c;
      c.push_back({t.indexOfId(ves.parentId), ves.parentPoint});
    }
  }
  // Through the tree between two points; infinite across roots.
  double between(int va, int ka, int vb, int kb) const {
    for (const auto& [ca, ia] : chain(va, ka))
      for (const auto& [cb, ib] : chain(vb, kb))
        if (ca == cb) {
          const double join = arc[static_cast<std::size_t>(ca)][static_cast<std::size_t>(std::min(ia, ib))];
          return arc[static_cast<std::size_t>(va)][static_cast<std::size_t>(ka)] + arc[static_cast<std::size_t>(vb)][static_cast<std::size_t>(kb)] - 2 * join;
        }
    return 1e300;
  }
};

TEST(CerebralTree, NoVesselEntersAnother) {
  const VesselTree t = grownTree();
  const TreePaths paths(t);
  // Points of different vessels keep their spheres apart, except near where the tree joins
  // them (a few radii along the tree from their shared branch point).
  std::size_t overlaps = 0, pairs = 0;
  for (std::size_t a = 0; a < t.vesselCount(); ++a)
    for (std::size_t b = a + 1; b < t.vesselCount(); ++b) {
      const auto pa = t.pointsOf(static_cast<int>(a)), pb = t.pointsOf(static_cast<int>(b));
      for (std::size_t i = 0; i < pa.size(); ++i)
        for (std::size_t j = 0; j < pb.size(); ++j) {
          const double touch = pa[i].radiusMm + pb[j].radiusMm;
          if (glm::distance(pa[i].positionMm, pb[j].positionMm) >= touch) continue;
          ++pairs;
          if (paths.between(static_cast<int>(a), static_cast<int>(i), static_cast<int>(b), static_cast<int>(j)) < 4.0 * touch + 2.0) continue;
          ++overlaps;
        }
    }
  EXPECT_GT(pairs, 0u) << "branches do meet their parents";
  EXPECT_EQ(overlaps, 0u);
}

TEST(CerebralTree, RootsRiseFromBelowAndTheTreeFillsItsBox) {
  const CerebralTreeOptions o;
  const VesselTree t = grownTree();
  EXPECT_EQ(t.roots().size(), 3u);
  for (int r : t.roots()) EXPECT_LT(t.pointsOf(r)[0].positionMm.z, o.lo.z + 0.2 * (o.hi.z - o.lo.z));
  // Each eighth of the box holds vessel points.
  int octants[8] = {};
  for (const TubePoint& p : t.points()) {
    const glm::dvec3 c = 0.5 * (o.lo + o.hi);
    EXPECT_TRUE(p.positionMm.x > o.lo.x && p.positionMm.x < o.hi.x && p.positionMm.z > o.lo.z && p.positionMm.z < o.hi.z);
    ++octants[(p.positionMm.x > c.x) + 2 * (p.positionMm.y > c.y) + 4 * (p.positionMm.z > c.z)];
  }
  for (int k = 0; k < 8; ++k) EXPECT_GT(octants[k], 50) << "octant " << k;
}

TEST(CerebralTree, VesselsRunOnwardAndDoNotCurlBack) {
  const VesselTree t = grownTree();
  for (std::size_t v = 0; v < t.vesselCount(); ++v) {
    const auto pts = t.pointsOf(static_cast<int>(v));
    double arc = 0;
    for (std::size_t k = 1; k < pts.size(); ++k) arc += glm::distance(pts[k].positionMm, pts[k - 1].positionMm);
    const double chord = glm::distance(pts.front().positionMm, pts.back().positionMm);
    if (arc > 5.0) {
      EXPECT_LT(arc / chord, 1.6) << "vessel " << t.vessels()[v].id << " winds (arc " << arc << " mm)";
    }
  }
}

TEST(CerebralTree, TheSameSeedGrowsTheSameTree) {
  const VesselTree a = grownTree(), b = grownTree();
  ASSERT_EQ(a.pointCount(), b.pointCount());
  for (std::size_t i = 0; i < a.pointCount(); ++i) EXPECT_EQ(a.points()[i].positionMm, b.points()[i].positionMm);
}

}  // namespace
}  // namespace tc
