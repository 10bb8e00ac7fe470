// The grown cerebral tree: Murray's law and angles at every branch, no vessel entering another,
// roots from below, inside its box, the same tree for the same seed.
#include <gtest/gtest.h>

#include <cmath>

#include "model/cerebral_tree.h"

namespace tc {
namespace {

TEST(CerebralTree, MurraySplitKeepsTheCubeLawAndItsOptimalAngles) {
  const MurraySplit even = murraySplit(2.0, 1.0);
  EXPECT_NEAR(std::pow(even.r1, 3) + std::pow(even.r2, 3), 8.0, 1e-12);
  EXPECT_NEAR(even.angle1, even.angle2, 1e-12);
  EXPECT_NEAR(even.angle1 * 180 / M_PI, 37.5, 0.1) << "Murray's symmetric optimum";
  const MurraySplit uneven = murraySplit(2.0, 0.5);
  EXPECT_NEAR(std::pow(uneven.r1, 3) + std::pow(uneven.r2, 3), 8.0, 1e-12);
  EXPECT_LT(uneven.angle1, uneven.angle2) << "the thinner daughter turns further";
}

VesselTree grownTree() {
  CerebralTreeOptions o;
  o.rootRadiusMm = 1.28;
  o.maxVessels = 150;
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

TEST(CerebralTree, NoVesselEntersAnother) {
  const VesselTree t = grownTree();
  // Points of different vessels keep their spheres apart, except where a branch leaves its
  // parent (within a few radii of the branch point).
  std::vector<glm::dvec3> branchPoints;
  for (const Vessel& v : t.vessels())
    if (v.parentId != Vessel::kNoParent) branchPoints.push_back(t.pointsOf(t.indexOfId(v.parentId))[static_cast<std::size_t>(v.parentPoint)].positionMm);
  std::size_t overlaps = 0;
  for (std::size_t a = 0; a < t.vesselCount(); ++a)
    for (std::size_t b = a + 1; b < t.vesselCount(); ++b)
      for (const TubePoint& p : t.pointsOf(static_cast<int>(a)))
        for (const TubePoint& q : t.pointsOf(static_cast<int>(b))) {
          if (glm::distance(p.positionMm, q.positionMm) >= p.radiusMm + q.radiusMm) continue;
          bool nearBranch = false;
          for (const glm::dvec3& c : branchPoints) nearBranch |= glm::distance(c, p.positionMm) < 4.0 * 1.28 + 2;
          overlaps += !nearBranch;
        }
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

TEST(CerebralTree, TheSameSeedGrowsTheSameTree) {
  const VesselTree a = grownTree(), b = grownTree();
  ASSERT_EQ(a.pointCount(), b.pointCount());
  for (std::size_t i = 0; i < a.pointCount(); ++i) EXPECT_EQ(a.points()[i].positionMm, b.points()[i].positionMm);
}

}  // namespace
}  // namespace tc
