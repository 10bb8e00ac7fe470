// The vessel views' state without a window: a pick makes the path from the root (the cursor at
// the picked point), a pick on the path moves the cursor, the cursor stays on the path, and
// hiding the picked vessel clears the path.
#include <gtest/gtest.h>

#include "model/phantom.h"
#include "ui/vessel_view_state.h"

namespace tc {
namespace {

const Scene& phantom() {
  static const Scene s = makePhantom({});
  return s;
}

int aLeaf(const VesselTree& t) {
  for (int v = 0; v < static_cast<int>(t.vesselCount()); ++v)
    if (t.children(v).empty() && t.depth(v) >= 2) return v;
  return -1;
}

TEST(VesselViewState, APickMakesThePathAndAPickOnItMovesTheCursor) {
  const Scene& s = phantom();
  const int leaf = aLeaf(s.tree);
  ASSERT_GE(leaf, 0);
  const auto pts = s.tree.pointsOf(leaf);
  VesselViewState v;
  const std::string line = v.pick(s, leaf, static_cast<int>(pts.size()) - 1, pts.back().positionMm);
  EXPECT_NE(line.find("path to vessel " + std::to_string(s.tree.vessels()[static_cast<std::size_t>(leaf)].id)), std::string::npos) << line;
  ASSERT_TRUE(v.havePath);
  EXPECT_NEAR(v.cursorMm, v.path.lengthMm(), 1e-9);
  EXPECT_EQ(v.profile.samples.size(), v.path.samples.size());
  // A pick on the path (half way along it) only moves the cursor.
  const PathSample mid = v.path.at(0.5 * v.path.lengthMm());
  const std::string moved = v.pick(s, mid.vesselIndex, mid.point, mid.positionMm);
  EXPECT_NE(moved.find("cursor at"), std::string::npos) << moved;
  EXPECT_NEAR(v.cursorMm, 0.5 * v.path.lengthMm(), v.path.stepMm);
  v.markCursor();
  v.setCursor(v.cursorMm - 2.5);
  EXPECT_NEAR(v.markedLengthMm(), 2.5, 1e-9);
  v.setCursor(-5);
  EXPECT_EQ(v.cursorMm, 0);
  v.setCursor(1e9);
  EXPECT_EQ(v.cursorMm, v.path.lengthMm());
}

TEST(VesselViewState, HidingThePickedVesselClearsThePath) {
  const Scene& s = phantom();
  const int leaf = aLeaf(s.tree);
  VesselViewState v;
  v.pick(s, leaf, 0, s.tree.pointsOf(leaf)[0].positionMm);
  Visibility vis(s.tree);
  EXPECT_EQ(v.followVisibility(vis), "");
  EXPECT_TRUE(v.havePath);
  vis.hideSubtree(s.tree, s.tree.parentIndex(leaf));
  EXPECT_EQ(v.followVisibility(vis), "path cleared: its vessel is hidden");
  EXPECT_FALSE(v.havePath);
  EXPECT_EQ(v.setCursor(3), "");
}

}  // namespace
}  // namespace tc
