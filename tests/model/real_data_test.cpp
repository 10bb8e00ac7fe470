// Every reader on every real dataset in ../shared/data, checked against what its SOURCE.md states.
#include <gtest/gtest.h>

#include "model/io/tree_io.h"
#include "model/io/volume_io.h"
#include "model/phantom.h"
#include "model/scene_loader.h"
#include "model/tubes_frame.h"
#include "test_paths.h"

namespace tc {
namespace {

using test::dataPath;

TEST(RealData, AortaCtaMetaImage) {
  const Volume v = readVolume(dataPath("vmtk-aorta-cta/aorta.mha"));
  EXPECT_EQ(v.dims, (std::array<std::int64_t, 3>{157, 393, 34}));
  EXPECT_NEAR(v.spacingMm.x, 0.878906, 1e-6);
  EXPECT_NEAR(v.spacingMm.z, 1.50009, 1e-6);
  EXPECT_NEAR(v.originMm.x, -156.445, 1e-6);
  EXPECT_EQ(v.direction[0][0], -1.0) << "TransformMatrix flips x";
  EXPECT_EQ(v.direction[1][1], -1.0) << "TransformMatrix flips y";
  EXPECT_EQ(v.sourceType, ElementType::Float32);
  EXPECT_NEAR(v.valueMin(), 0.0, 1e-6);
  EXPECT_NEAR(v.valueMax(), 2570.2, 0.05);
  EXPECT_LE(v.quantizationErrorMax, 0.5 * v.valueScale + 1e-9);
  EXPECT_NEAR(volumePercentile(v, 0.5), 234, 5) << "SOURCE.md: 50th percentile about 234";
}

TEST(RealData, AortaCenterlinesMergeIntoThreeBranches) {
  const VesselTree t = readTree(dataPath("vmtk-aorta-cta/aorta-centerline.vtp"));
  // Two outlet paths of 211 and 198 points sharing a 62-point trunk: trunk + two branches.
  ASSERT_EQ(t.vesselCount(), 3u);
  EXPECT_EQ(t.roots().size(), 1u);
  EXPECT_EQ(t.pointsOf(t.roots()[0]).size(), 62u);
  // No point lost, the trunk kept once: 409 - 62 points, plus one attachment copy per child.
  EXPECT_EQ(t.pointCount(), 409u - 62u + 2u);
  EXPECT_NEAR(t.radiusMin(), 2.776, 1e-3);
  EXPECT_NEAR(t.radiusMax(), 7.578, 1e-3);
}

TEST(RealData, AortaBranchFileUsesGroupIds) {
  for (const char* f : {"vmtk-aorta-cta/aorta-centerline-branches.vtp", "vmtk-aorta-cta/aorta-centerline-attribute-branches.vtp"}) {
    const VesselTree t = readTree(dataPath(f));
    // Groups 0 (trunk), 1 (bifurcation zone), 2 and 3 (the two branches).
    ASSERT_EQ(t.vesselCount(), 4u) << f;
    EXPECT_EQ(t.roots().size(), 1u) << f;
    EXPECT_EQ(t.treeDepth(), 3) << f;
    EXPECT_EQ(t.children(t.indexOfId(1)).size(), 2u) << f << ": both branches leave the bifurcation zone";
    // Groups 0 and 1 appear once per centerline; each is kept once (78 + 21 points), the two
    // branches whole (116 + 103), and branch 3 starts with a copy of its attachment point.
    EXPECT_EQ(t.pointCount(), 78u + 21u + 116u + 103u + 1u) << f;
  }
}

TEST(RealData, AortaPairLinesUpInRasFrame) {
  const Volume v = readVolume(dataPath("vmtk-aorta-cta/aorta.mha"));
  for (const char* f : {"vmtk-aorta-cta/aorta-centerline.vtp", "vmtk-aorta-cta/aorta-centerline-branches.vtp"}) {
    const VesselTree raw = readTree(dataPath(f));
    const Alignment ras = checkAlignment(placeTree(raw, TubesFrame::Ras, v), v);
    EXPECT_GT(ras.fractionInside, 0.9) << f;
    EXPECT_GT(ras.medianAtCenterline, 1600) << f << ": contrast-filled lumen";
    const Alignment lps = checkAlignment(placeTree(raw, TubesFrame::Lps, v), v);
    EXPECT_LT(lps.fractionInside, 0.01) << f << ": SOURCE.md: the header's LPS frame puts every point outside";
  }
}

TEST(RealData, ALoadedSceneIsTitledByItsFileNames) {
  SceneRequest r;
  r.volumePath = dataPath("vmtk-aorta-cta/aorta.mha");
  r.treePath = dataPath("vmtk-aorta-cta/aorta-centerline-branches.vtp");
  r.frame = TubesFrame::Ras;
  const LoadedScene s = loadScene(r);
  EXPECT_EQ(s.title, "aorta.mha + aorta-centerline-branches.vtp") << "labels burned into images stay short";
  EXPECT_EQ(s.name, r.volumePath + " + " + r.treePath) << "logs keep the paths";
  EXPECT_EQ(loadScene({}).title, "built-in phantom");
}

TEST(RealData, CarotidPcMraLegacyVtkBigEndian) {
  const Volume v = readVolume(dataPath("vtk-carotid-pcmra/carotid.vtk"));
  EXPECT_EQ(v.dims, (std::array<std::int64_t, 3>{76, 49, 45}));
  EXPECT_EQ(v.originMm, glm::dvec3(100, 80, 1));
  EXPECT_NEAR(v.valueMin(), 0.0, 1e-9);
  EXPECT_NEAR(v.valueMax(), 580.0, 1e-3);
  EXPECT_NEAR(volumePercentile(v, 0.5), 117, 2);
  EXPECT_NEAR(volumePercentile(v, 0.99), 258, 3);
  ASSERT_EQ(v.vectors.size(), 167580u * 3);
  double maxSpeed = 0;
  for (std::size_t i = 0; i < v.vectors.size(); i += 3)
    maxSpeed = std::max(maxSpeed, static_cast<double>(glm::length(glm::vec3(v.vectors[i], v.vectors[i + 1], v.vectors[i + 2]))));
  EXPECT_NEAR(maxSpeed, 22.7, 0.1);
}

TEST(RealData, CoronaryLegacyVtkPolylinesShareTheBranchPoint) {
  const VesselTree t = readTree(dataPath("coronary-centrelines-vtk/721A_Centreline.vtk"));
  ASSERT_EQ(t.vesselCount(), 3u);
  EXPECT_EQ(t.roots().size(), 1u);
  EXPECT_EQ(t.children(t.roots()[0]).size(), 2u);
  EXPECT_EQ(t.pointCount(), 357u + 2u) << "children start at point 75, which each repeats";
  EXPECT_NEAR(t.radiusMin(), 0.5, 1e-6);
  EXPECT_NEAR(t.radiusMax(), 2.56, 0.01);
  for (int child : t.children(t.roots()[0])) EXPECT_EQ(t.vessels()[static_cast<std::size_t>(child)].parentPoint, 75);
}

TEST(RealData, BravaSwcWithCrlf) {
  const VesselTree t = readTree(dataPath("brava-cerebral-arteries-swc/BG0003_ColorCoded.CNG.swc"));
  EXPECT_EQ(t.roots().size(), 1u);
  // 110 branch points, each with two children: 1 + 2 * 110 vessels.
  EXPECT_EQ(t.vesselCount(), 221u);
  EXPECT_EQ(t.pointCount(), 3470u + 220u);
  EXPECT_NEAR(t.radiusMin(), 0.31, 1e-6);
  EXPECT_NEAR(t.radiusMax(), 3.10, 1e-6);
  const Bounds b = t.bounds(false);
  EXPECT_NEAR(b.lo.x, 20.8, 0.05);
  EXPECT_NEAR(b.hi.z, 177.9, 0.05);
}

TEST(RealData, MouseLightSwcOffsetHeaderAndSizes) {
  const VesselTree native = readTree(dataPath("mouselight-neurons-swc/2014-06-24_G-011_consensus.native.swc"));
  const Bounds b = native.bounds(false);
  EXPECT_NEAR(b.lo.x, 73954.84 - 431, 2.0) << "# OFFSET is added to the listed coordinates";
  const VesselTree big = readTree(dataPath("mouselight-neurons-swc/2014-06-24_G-001_consensus.ccf.swc"));
  EXPECT_EQ(big.roots().size(), 1u);
  // 596 fork points; zero-length edges merged, so at most 22,935 + one copy per child vessel.
  EXPECT_EQ(big.vesselCount(), 1194u);
  EXPECT_LE(big.pointCount(), 22935u + 1193u);
  EXPECT_GE(big.pointCount(), 22935u);
  const VesselTree small = readTree(dataPath("mouselight-neurons-swc/2014-06-24_G-011_consensus.ccf.swc"));
  EXPECT_EQ(small.vesselCount(), 31u);
  const Bounds sb = small.bounds(false);
  EXPECT_NEAR(sb.lo.x, 4352, 1.0);
  EXPECT_NEAR(sb.hi.z, 6882, 1.0);
}

TEST(RealData, BravaAngiogramLinesUpWithItsTree) {
  VesselTree t = readTree(dataPath("brava-cerebral-arteries-swc/BG0003_ColorCoded.CNG.swc"));
  const Scene s = makeAngiogramAround(std::move(t), 1.0);
  const Alignment a = checkAlignment(s.tree, s.volume);
  EXPECT_EQ(a.fractionInside, 1.0);
  EXPECT_GT(a.medianAtCenterline, a.volumeP99 * 0.9) << "vessels are bright";
}

// The bench's large-tree scene: the MouseLight axon G-001, its micrometres read as hundredths of
// a millimetre, in an angiogram of its own (the same as app/bench_scenes.cpp, at a coarser
// spacing here): every branch kept, a head-sized box, the tree inside it and bright.
TEST(RealData, NeuronAngiogramLinesUpWithItsTree) {
  const VesselTree axon = readTree(dataPath("mouselight-neurons-swc/2014-06-24_G-001_consensus.ccf.swc"));
  const Scene s = makeAngiogramAround(axon.transformed([](const glm::dvec3& p) { return 0.01 * p; }), 1.0);
  EXPECT_EQ(s.tree.vesselCount(), 1194u);
  const glm::dvec3 size = s.tree.bounds(true).size();
  EXPECT_GT(size.x, 80.0);
  EXPECT_LT(size.x, 120.0);
  const Alignment a = checkAlignment(s.tree, s.volume);
  EXPECT_EQ(a.fractionInside, 1.0);
  EXPECT_GT(a.medianAtCenterline, a.volumeP99 * 0.9) << "vessels are bright";
}

}  // namespace
}  // namespace tc
