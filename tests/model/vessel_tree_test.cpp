#include <gtest/gtest.h>

#include "model/input_error.h"
#include "model/vessel_tree.h"

namespace tc {
namespace {

std::vector<TubePoint> line(int n, double x0 = 0, double r = 1.0) {
  std::vector<TubePoint> p;
  for (int i = 0; i < n; ++i) p.push_back({{x0 + i, 0, 0}, r});
  return p;
}

VesselTree smallTree() {
  VesselTreeBuilder b;
  b.addVessel(1, Vessel::kNoParent, -1, line(5));
  b.addVessel(2, 1, 2, line(4, 2, 0.5));
  b.addVessel(3, 2, 3, line(3, 5, 0.25));
  b.addVessel(4, 1, 4, line(3, 4, 0.5));
  return std::move(b).build();
}

TEST(VesselTree, DerivesRootsChildrenSubtreeAndDepth) {
  const VesselTree t = smallTree();
  ASSERT_EQ(t.roots().size(), 1u);
  EXPECT_EQ(t.children(0).size(), 2u);
  const auto sub = t.subtree(t.indexOfId(2));
  ASSERT_EQ(sub.size(), 2u);
  EXPECT_EQ(t.vessels()[static_cast<std::size_t>(sub[1])].id, 3);
  EXPECT_EQ(t.depth(t.indexOfId(3)), 2);
  EXPECT_EQ(t.treeDepth(), 3);
  EXPECT_DOUBLE_EQ(t.radiusMin(), 0.25);
  EXPECT_DOUBLE_EQ(t.radiusMax(), 1.0);
  const Bounds b = t.bounds(false);
  EXPECT_DOUBLE_EQ(b.lo.x, 0.0);
  EXPECT_DOUBLE_EQ(b.hi.x, 7.0);
}

void expectBuildError(VesselTreeBuilder b, const std::string& fragment) {
  try {
    std::move(b).build();
    FAIL() << "expected an error containing '" << fragment << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(VesselTree, RejectsDuplicateIds) {
  VesselTreeBuilder b;
  b.addVessel(1, -1, -1, line(2));
  b.addVessel(1, -1, -1, line(2));
  expectBuildError(std::move(b), "vessel 1: duplicate id");
}

TEST(VesselTree, RejectsSelfParent) {
  VesselTreeBuilder b;
  b.addVessel(1, 1, -1, line(2));
  expectBuildError(std::move(b), "is its own parent");
}

TEST(VesselTree, RejectsCycles) {
  VesselTreeBuilder b;
  b.addVessel(1, 3, -1, line(2));
  b.addVessel(2, 1, -1, line(2));
  b.addVessel(3, 2, -1, line(2));
  expectBuildError(std::move(b), "cycle");
}

TEST(VesselTree, RejectsNonPositiveAndNanRadiiNamingVesselAndPoint) {
  VesselTreeBuilder b;
  auto pts = line(4);
  pts[2].radiusMm = -0.3;
  b.addVessel(7, -1, -1, pts);
  expectBuildError(std::move(b), "vessel 7: point 2: radius -0.3");
  VesselTreeBuilder c;
  pts[2].radiusMm = std::nan("");
  c.addVessel(7, -1, -1, pts);
  expectBuildError(std::move(c), "vessel 7: point 2: radius");
  VesselTreeBuilder d;
  pts[2].radiusMm = 1;
  pts[1].positionMm.y = std::numeric_limits<double>::infinity();
  d.addVessel(7, -1, -1, pts);
  expectBuildError(std::move(d), "vessel 7: point 1: position y");
}

TEST(VesselTree, RejectsEmptyVessels) {
  VesselTreeBuilder b;
  b.addVessel(5, -1, -1, {});
  expectBuildError(std::move(b), "vessel 5: no points");
}

TEST(VesselTree, MissingParentBecomesRootWithWarning) {
  VesselTreeBuilder b;
  b.addVessel(1, -1, -1, line(2));
  b.addVessel(2, 99, 0, line(2));
  const VesselTree t = std::move(b).build();
  EXPECT_EQ(t.roots().size(), 2u);
  ASSERT_EQ(t.warnings().size(), 1u);
  EXPECT_NE(t.warnings()[0].find("parent 99 does not exist"), std::string::npos);
}

TEST(VesselTree, ResamplingKeepsEndsAndSpacing) {
  const VesselTree t = smallTree();
  const VesselTree fine = t.resampled(0.25);
  const auto pts = fine.pointsOf(0);
  EXPECT_EQ(pts.size(), 17u) << "4 mm at 0.25 mm";
  EXPECT_DOUBLE_EQ(pts.front().positionMm.x, 0.0);
  EXPECT_DOUBLE_EQ(pts.back().positionMm.x, 4.0);
  EXPECT_EQ(fine.vessels()[1].parentPoint, 8) << "attachment at 2 mm -> point 8";
  const VesselTree coarse = t.resampled(10.0);
  EXPECT_EQ(coarse.pointsOf(0).size(), 2u) << "a vessel keeps at least its two ends";
  EXPECT_EQ(coarse.vesselCount(), t.vesselCount());
}

}  // namespace
}  // namespace tc
