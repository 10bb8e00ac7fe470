// A click answered from the frame's id buffer, and within a few pixels of a thin vessel.
#include <gtest/gtest.h>

#include "model/phantom.h"
#include "ui/pick.h"

namespace tc {
namespace {

TEST(Pick, AClickNearAThinVesselPicksItsNearestPixel) {
  Scene scene = makePhantom();
  const Vessel& v0 = scene.tree.vessels()[0];
  const Vessel& v1 = scene.tree.vessels()[1];
  Frame f;
  f.resize(40, 30);
  std::fill(f.vesselId.begin(), f.vesselId.end(), -1);
  std::fill(f.pointId.begin(), f.pointId.end(), -1);
  for (int y = 0; y < 30; ++y) f.vesselId[f.index(20, y)] = v0.id, f.pointId[f.index(20, y)] = y;  // a vessel one pixel wide
  f.vesselId[f.index(26, 10)] = v1.id, f.pointId[f.index(26, 10)] = 2;
  EXPECT_EQ(pickNear(f, scene, 20, 5).vesselId, v0.id);
  const PickInfo near = pickNear(f, scene, 17, 5);
  EXPECT_TRUE(near.hit);
  EXPECT_EQ(near.vesselId, v0.id);
  EXPECT_EQ(near.pointIndex, 5) << "the nearest covered pixel, on the click's row";
  EXPECT_EQ(pickNear(f, scene, 24, 10).vesselId, v1.id) << "2 px from the second vessel, 4 from the first";
  EXPECT_FALSE(pickNear(f, scene, 10, 5).hit) << "beyond the tolerance";
  EXPECT_FALSE(pickAt(f, scene, 17, 5).hit) << "the exact pick keeps its meaning";
  EXPECT_EQ(pickNear(f, scene, 0, 0, 0).hit, false);
}

}  // namespace
}  // namespace tc
