// The level set where region growing leaks: into the noise of a phantom at eight times its noise
// the grown region sprouts hairs and holes; the surface moved by the level set holds the vessels.
#include <atomic>

#include <gtest/gtest.h>

#include "model/extraction/extract.h"
#include "model/extraction/level_set.h"
#include "model/extraction/tree_evaluation.h"
#include "model/phantom.h"

namespace tc {
namespace {

TreeEvaluation evaluated(const Scene& s, ExtractMethod method, std::size_t* vessels = nullptr) {
  ExtractSettings settings;
  settings.method = method;
  settings.seedsMm = {s.tree.pointsOf(s.tree.roots().front())[2].positionMm};
  const double voxel = s.volume.spacingMm.x;
  const ExtractResult r = extractTree(s.volume, settings);
  if (vessels) *vessels = r.tree.vesselCount();
  return evaluateTree(r.tree, s.tree, voxel, 0.25 * voxel);
}

TEST(LevelSet, HoldsTheVesselsWhereRegionGrowingLeaksIntoNoise) {
  PhantomOptions po;
  po.noiseScale = 8;  // SNR about 4
  const Scene s = makePhantom(po);
  const double voxel = s.volume.spacingMm.x;
  std::size_t grownVessels = 0, levelSetVessels = 0;
  const TreeEvaluation grown = evaluated(s, ExtractMethod::Region, &grownVessels), ls = evaluated(s, ExtractMethod::LevelSet, &levelSetVessels);
  RecordProperty("region growing", grown.toString());
  RecordProperty("level set", ls.toString());
  EXPECT_LT(grown.extractedRight, 0.9) << "region growing's porous, hairy region: " << grown.toString();
  EXPECT_GT(grown.meanRadiusError, 1.5 * ls.meanRadiusError) << grown.toString();
  EXPECT_GT(grownVessels, 2 * levelSetVessels) << "a vessel per hair";
  EXPECT_GE(ls.overlap, 0.9) << ls.toString();
  EXPECT_LE(ls.meanDistanceMm, 0.6 * voxel) << ls.toString();
  EXPECT_LE(ls.meanRadiusError, 0.2) << ls.toString();
  EXPECT_LT(levelSetVessels, 200u);
}

TEST(LevelSet, KeepsACleanPhantomsTree) {
  const Scene s = makePhantom();
  const TreeEvaluation ls = evaluated(s, ExtractMethod::LevelSet);
  EXPECT_GE(ls.overlap, 0.9) << ls.toString();
  EXPECT_LE(ls.meanRadiusError, 0.2) << ls.toString();
}

TEST(LevelSet, StopsWhenCancelled) {
  PhantomOptions po;
  po.size = 48;
  const Scene s = makePhantom(po);
  VoxelMask region(s.volume.voxelCount(), 0);
  region[region.size() / 2] = 1;
  std::atomic<bool> cancel{true};
  ExtractionControl control;
  control.cancel = &cancel;
  EXPECT_THROW(levelSetRegion(s.volume, region, 900, 3000, 1500, {}, control), ExtractionCancelled);
}

}  // namespace
}  // namespace tc
