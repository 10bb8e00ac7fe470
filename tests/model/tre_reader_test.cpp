// .tre specifics the real data do not exercise: object transforms, ElementSpacing, Group parents.
#include <gtest/gtest.h>

#include "model/io/tree_io.h"

namespace tc {
namespace {

TEST(TreReader, AppliesSpacingAndTransformsUpTheParentChain) {
  const std::string text =
      "ObjectType = Scene\nNDims = 3\n"
      "ObjectType = Group\nNDims = 3\nID = 10\nOffset = 100 0 0\nTransformMatrix = 1 0 0 0 1 0 0 0 1\n"
      "ObjectType = Tube\nNDims = 3\nID = 1\nParentID = 10\n"
      "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = 0 0 5\nElementSpacing = 2 2 2\n"
      "PointDim = x y z r\nNPoints = 2\nPoints =\n1 0 0 0.5\n2 0 0 0.5\n"
      "ObjectType = Tube\nNDims = 3\nID = 2\nParentID = 1\nParentPoint = 1\nPointDim = x y z r red\nNPoints = 1\nPoints =\n7 8 9 1 0.5\n";
  const VesselTree t = parseTre(text, "t.tre");
  ASSERT_EQ(t.vesselCount(), 2u);
  EXPECT_EQ(t.roots().size(), 1u) << "a Group parent is a transform parent only";
  // Tube 1: spacing 2 -> (2,0,0); the matrix turns x into y -> (0,2,0); + (0,0,5); + group (100,0,0).
  const TubePoint p = t.pointsOf(0)[0];
  EXPECT_NEAR(p.positionMm.x, 100.0, 1e-12);
  EXPECT_NEAR(p.positionMm.y, 2.0, 1e-12);
  EXPECT_NEAR(p.positionMm.z, 5.0, 1e-12);
  EXPECT_NEAR(p.radiusMm, 1.0, 1e-12) << "radius scales with ElementSpacing[0]";
  EXPECT_EQ(t.vessels()[1].parentPoint, 1);
  EXPECT_EQ(t.parentIndex(1), 0);
}

}  // namespace
}  // namespace tc
