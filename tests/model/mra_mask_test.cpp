// The cerebral MRA mask (case study 6.1) step by step and on a head phantom with skin and noise
// specks; bone removal by a click; a skeleton of several parts made into one tree per part.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "model/extraction/extract.h"
#include "model/extraction/mask_filters.h"
#include "model/extraction/mra_mask.h"
#include "model/extraction/thinning.h"
#include "model/extraction/tree_evaluation.h"
#include "model/input_error.h"
#include "model/phantom.h"
#include "render_fixtures.h"

namespace tc {
namespace {

std::size_t indexOf(const Volume& v, const glm::dvec3& mm) {
  const glm::dvec3 i = glm::round(v.indexFromWorld(mm));
  return static_cast<std::size_t>(i.x + static_cast<double>(v.dims[0]) * (i.y + static_cast<double>(v.dims[1]) * i.z));
}

TEST(MraMask, EqualisedThresholdIsAQuarterOfTheRangeForAFlatHistogram) {
  // Values evenly over 0..1000: the equalised image's mean is half the range, T half of that.
  const Volume ramp = test::volumeOf({100, 10, 10}, glm::dvec3(1.0), glm::dvec3(0), glm::dmat3(1.0), [](glm::dvec3 p) { return 10.0 * p.x; });
  EXPECT_NEAR(equalisedHistogramThreshold(ramp, 0.5), 250.0, 10.0);
  // Half the voxels air (0): they map to 0 and pull the mean down, not up.
  const Volume air = test::volumeOf({100, 10, 10}, glm::dvec3(1.0), glm::dvec3(0), glm::dmat3(1.0), [](glm::dvec3 p) { return p.x < 50 ? 0.0 : 20.0 * (p.x - 50); });
  EXPECT_LT(equalisedHistogramThreshold(air, 0.5), 250.0);
}

TEST(MraMask, ClusteringKeepsTheCentreAndDropsTheRing) {
  // Arteries within 12 mm of the axis; skin patches on a ring 60 mm out.
  std::vector<glm::dvec2> centres{{1, 2}, {-5, 4}, {8, -3}, {-2, -11}, {3, 7}};
  for (int k = 0; k < 8; ++k) centres.push_back(glm::dvec2(60 * std::cos(k * 0.785), 60 * std::sin(k * 0.785)));
  const std::vector<char> keep = clusteredAboutAxis(centres, glm::dvec2(0), 1.2);
  for (std::size_t i = 0; i < centres.size(); ++i) EXPECT_EQ(keep[i], i < 5 ? 1 : 0) << "component " << i;
  EXPECT_EQ(clusteredAboutAxis({{3, 3}}, glm::dvec2(0), 1.2), std::vector<char>{1});
}

TEST(MraMask, MoreComponentsThanSixteenBitsHoldAreAllLabelled) {
  // A voxel at every even index: 65 x 65 x 16 = 67,600 components, none touching another.
  const Volume grid = test::volumeOf({130, 130, 32}, glm::dvec3(1.0), glm::dvec3(0), glm::dmat3(1.0), [](glm::dvec3) { return 0.0; });
  VoxelMask mask(grid.voxelCount(), 0);
  std::size_t i = 0;
  for (std::int64_t z = 0; z < 32; ++z)
    for (std::int64_t y = 0; y < 130; ++y)
      for (std::int64_t x = 0; x < 130; ++x, ++i) mask[i] = x % 2 == 0 && y % 2 == 0 && z % 2 == 0;
  const ChosenComponents c = chooseComponents(grid, mask, 1, [](const std::vector<ComponentBox>& boxes) {
    std::vector<char> keep(boxes.size(), 0);
    keep.back() = 1;
    return keep;
  });
  EXPECT_EQ(c.components, 67600u);
  EXPECT_EQ(c.chosen, 1u);
  EXPECT_EQ(std::count(c.mask.begin(), c.mask.end(), std::uint8_t{1}), 1) << "one component of one voxel chosen";
}

TEST(MraMask, ProximityRampFallsToZeroAtATenthOfTheLargestDistance) {
  const Volume grid = test::volumeOf({101, 1, 1}, glm::dvec3(1.0), glm::dvec3(0), glm::dmat3(1.0), [](glm::dvec3) { return 0.0; });
  const ProximityRamp ramp(grid, glm::dvec3(0, 0, 0), 0.0, 10.0);
  const auto w = [&](int x) { return ramp.at(grid.worldFromIndex(glm::dvec3(x, 0, 0))); };
  EXPECT_DOUBLE_EQ(w(0), 1.0);
  EXPECT_NEAR(w(5), 0.5, 1e-12);  // F = 5/100, 1 - 10 F
  EXPECT_DOUBLE_EQ(w(10), 0.0);
  EXPECT_DOUBLE_EQ(w(100), 0.0);
}

// The head phantom: the vessels, skin patches at the sides and bright specks in the tissue.
TEST(MraMask, HeadPhantomKeepsTheArteriesAndDropsSkinAndSpecks) {
  PhantomOptions po;
  po.head = true;
  const Scene s = makePhantom(po);
  MraMaskSettings settings;
  settings.focusMm = s.tree.points()[s.tree.pointCount() / 2].positionMm;
  const MraMask m = cerebralMraMask(s.volume, settings);
  EXPECT_GE(m.components, 9u) << "the arteries and eight skin patches survive the noise filter";
  EXPECT_LT(m.components, 20u) << "the 40 specks fall under 0.01 % of the volume and are dropped";
  EXPECT_LT(m.arteryComponents, m.components);
  std::size_t thick = 0, inside = 0;
  for (const TubePoint& p : s.tree.points())
    if (p.radiusMm >= 2.0 * s.volume.spacingMm.x) ++thick, inside += m.arteries[indexOf(s.volume, p.positionMm)];
  EXPECT_GE(static_cast<double>(inside), 0.95 * static_cast<double>(thick)) << "the vessels of radius >= 2 voxels are in the mask";
  const auto n = s.volume.dims;
  std::size_t skin = 0;
  for (std::int64_t y = 0; y < n[1]; ++y)
    for (std::int64_t x = 0; x < n[0]; ++x) {
      const double ex = (x / double(n[0] - 1) - 0.5) / 0.46, ey = (y / double(n[1] - 1) - 0.5) / 0.46;
      if (std::hypot(ex, ey) > 0.9) skin += m.arteries[static_cast<std::size_t>(x + n[0] * (y + n[1] * (n[2] / 2)))];
    }
  EXPECT_EQ(skin, 0u) << "no skin in the arteries";
  const WeightMask w = mraWeights(s.volume, m.arteries, settings);
  EXPECT_EQ(w[indexOf(s.volume, *settings.focusMm)], 255) << "the focus weighs 1";
  const Volume shown = weightVolume(s.volume, w);
  EXPECT_DOUBLE_EQ(shown.valueMax(), 1.0) << "the mask's file holds weights 0..1";
  EXPECT_DOUBLE_EQ(shown.valueMin(), 0.0);
}

TEST(MraMask, ExtractsTheHeadPhantomsTrees) {
  PhantomOptions po;
  po.head = true;
  const Scene s = makePhantom(po);
  ExtractSettings settings;
  settings.method = ExtractMethod::MraMask;
  const ExtractResult r = extractTree(s.volume, settings);
  const double voxel = s.volume.spacingMm.x;
  const TreeEvaluation e = evaluateTree(r.tree, s.tree, voxel, 0.25 * voxel);
  RecordProperty("evaluation", e.toString());
  EXPECT_GE(e.overlap, 0.85) << e.toString();
  EXPECT_GE(r.tree.vesselCount(), 40u);
  const WeightMask w = mraWeights(s.volume, r.mask, settings.mra);
  std::size_t inside = 0;
  for (const TubePoint& p : r.tree.points()) inside += w[indexOf(s.volume, p.positionMm)] == 255;
  EXPECT_GE(static_cast<double>(inside), 0.99 * static_cast<double>(r.tree.pointCount())) << "the tree lies in the mask";
}

TEST(BoneRemoval, AClickOnTheBoneTakesItOutOfTheRegionAndTheVolume) {
  PhantomOptions po;
  po.bone = true;
  const Scene s = makePhantom(po);
  const Sphere bone = phantomBone(s.tree, po);
  const double r = bone.radiusMm;
  const glm::dvec3 centre = bone.centreMm;
  const TubePoint at = s.tree.pointsOf(s.tree.roots().front())[2];
  ExtractSettings settings;
  settings.seedsMm = {at.positionMm};
  settings.boneSeedsMm = {centre + glm::dvec3(0, 0.875 * r, 0)};  // on the cortex
  const ExtractResult cleaned = extractTree(s.volume, settings);
  EXPECT_TRUE(cleaned.bone[indexOf(s.volume, centre)]) << "the marrow goes with the cortex";
  EXPECT_FALSE(cleaned.bone[indexOf(s.volume, at.positionMm)]) << "the vessel beside it stays";
  for (const TubePoint& p : cleaned.tree.points()) ASSERT_GT(glm::distance(p.positionMm, centre), 0.9 * r) << "no centreline inside the bone";
  const Volume shown = cleanedVolume(s.volume, cleaned.bone);
  EXPECT_LT(shown.sampleValue(s.volume.indexFromWorld(centre + glm::dvec3(0, 0.875 * r, 0))), 600.0) << "the bone is gone from the rendering";
  EXPECT_GT(shown.sampleValue(s.volume.indexFromWorld(at.positionMm)), 1000.0);
  settings.boneSeedsMm = {glm::dvec3(1e4, 0, 0)};
  EXPECT_THROW(extractTree(s.volume, settings), InputError) << "a bone click outside the volume";
}

TEST(SkeletonTree, EachPartOfTheSkeletonIsATree) {
  // Two parallel cylinders apart, one seed on the first: both become trees, the seeded one first.
  const Volume v = test::volumeOf({60, 30, 20}, glm::dvec3(0.5), glm::dvec3(0), glm::dmat3(1.0), [](glm::dvec3 p) {
    const bool a = p.x > 2 && p.x < 27 && std::hypot(p.y - 4, p.z - 5) < 1.5;
    const bool b = p.x > 2 && p.x < 27 && std::hypot(p.y - 11, p.z - 5) < 1.2;
    return a || b ? 1000.0 : 0.0;
  });
  VoxelMask mask;
  for (std::uint16_t x : v.stored()) mask.push_back(x > v.storedMin ? 1 : 0);
  const DistanceMap d = insideDistanceMm(v, mask);
  VoxelMask skel = mask;
  thin3d(skel, v.dims, d);
  const VesselTree t = skeletonToTree(v, skel, d, {glm::dvec3(3, 4, 5)});
  ASSERT_EQ(t.roots().size(), 2u);
  EXPECT_NEAR(t.pointsOf(t.roots()[0]).front().positionMm.y, 4.0, 1.0) << "the seeded part first";
}

}  // namespace
}  // namespace tc
