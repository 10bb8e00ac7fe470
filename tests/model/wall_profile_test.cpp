// The wall profile behind the opening margin: on a rasterized straight vessel whose tree
// radius is true, halved, or whose image is flat; and on the real aorta, whose centerline radii
// (VMTK's inscribed spheres) fall short of its lumen.
#include <gtest/gtest.h>

#include <cmath>

#include "model/io/tree_io.h"
#include "model/io/volume_io.h"
#include "model/tree_rasterizer.h"
#include "model/tubes_frame.h"
#include "model/wall_profile.h"
#include "test_paths.h"

namespace tc {
namespace {

VesselTree straightVessel(double radiusMm) {
  VesselTreeBuilder b;
  std::vector<TubePoint> pts;
  for (int i = 0; i <= 60; ++i) pts.push_back({{0, 0, -15 + 0.5 * i}, radiusMm});
  b.addVessel(1, Vessel::kNoParent, -1, pts);
  return std::move(b).build();
}

// A 3 mm vessel rasterized without noise or bias; `treeRadius` is what the tree says.
WallProfile profileOf(double treeRadius, bool flat = false) {
  const VesselTree truth = straightVessel(3.0);
  Volume v = volumeAround(truth, 0.5, 12.0);
  AngiogramStyle style;
  style.noiseSigma = 0;
  style.biasAmplitude = 0;
  if (flat) style.blood = style.tissue;
  rasterizeAngiogram(v, truth, style);
  return wallProfile(v, straightVessel(treeRadius), kProfileMultiples);
}

TEST(WallProfile, ATrueRadiusPutsTheWallsFootJustOutsideIt) {
  const WallProfile p = profileOf(3.0);
  ASSERT_GT(p.samples, 100u);
  EXPECT_NEAR(p.median.front(), 1500, 30);
  EXPECT_NEAR(p.median.back(), 300, 30);
  const double foot = multipleReachingBackground(p);
  EXPECT_GT(foot, 1.0);
  EXPECT_LT(foot, 1.25);
  EXPECT_NEAR(marginFromProfile(p), foot + 0.25, 1e-12);
}

TEST(WallProfile, AnUnderstatedRadiusWidensTheMargin) {
  // The tree says half the lumen's radius: the image reaches twice as far in its multiples.
  const double foot = multipleReachingBackground(profileOf(1.5));
  EXPECT_GT(foot, 2.0);
  EXPECT_LT(foot, 2.5);
  EXPECT_DOUBLE_EQ(marginFromProfile(profileOf(1.0)), 2.5) << "at most the paper's widest";
}

TEST(WallProfile, AFlatImageSaysNothingAndTheMarginStaysModerate) {
  const WallProfile p = profileOf(3.0, true);
  EXPECT_TRUE(std::isnan(multipleReachingBackground(p)));
  EXPECT_DOUBLE_EQ(marginFromProfile(p), 1.5);
  EXPECT_TRUE(std::isnan(multipleReachingBackground(WallProfile{})));
}

TEST(WallProfile, TheRealAortasLumenReachesBeyondItsCenterlineRadii) {
  const Volume v = readVolume(test::dataPath("vmtk-aorta-cta/aorta.mha"));
  const VesselTree t = placeTree(readTree(test::dataPath("vmtk-aorta-cta/aorta-centerline.vtp")), TubesFrame::Ras, v);
  const WallProfile p = wallProfile(v, t, kProfileMultiples);
  // At the stated radius the lumen's value is still more than half way up the wall.
  EXPECT_GT(p.median[3] - p.median.back(), 0.5 * (p.median.front() - p.median.back()));
  EXPECT_GT(marginFromProfile(p), 1.3);
  EXPECT_LT(marginFromProfile(p), 2.0);
}

}  // namespace
}  // namespace tc
