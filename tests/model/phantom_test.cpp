#include <cstring>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "model/io/tree_io.h"
#include "model/io/volume_io.h"
#include "model/phantom.h"
#include "model/tubes_frame.h"
#include "test_paths.h"

namespace tc {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Phantom, SameBytesTwice) {
  const auto dir = test::scratchDir("phantom-twice");
  for (const char* sub : {"a", "b"}) {
    const Scene s = makePhantom();
    writeVolume((dir / sub).string() + ".mha", s.volume);
    writeTree((dir / sub).string() + ".tre", s.tree);
  }
  EXPECT_EQ(slurp(dir / "a.mha"), slurp(dir / "b.mha"));
  EXPECT_EQ(slurp(dir / "a.tre"), slurp(dir / "b.tre"));
  std::filesystem::remove_all(dir);
}

TEST(Phantom, ShowsWhatTheViewerNeeds) {
  AngiogramStyle pathology;
  const VesselTree t = makePhantomTree({}, &pathology);
  EXPECT_GE(t.treeDepth(), 3) << "at least three generations";
  EXPECT_GE(t.vesselCount(), 60u);
  EXPECT_NEAR(t.radiusMax(), 1.8, 0.2) << "a root of 3.5 % of the box";
  EXPECT_LE(t.radiusMin(), 0.45) << "terminals near the voxel size";
  EXPECT_GE(t.radiusMin(), 0.3 - 1e-9);
  EXPECT_EQ(pathology.aneurysms.size(), 1u) << "in the image, not in the tree";
  EXPECT_EQ(pathology.blobs.size(), 1u) << "the clot";
}

TEST(Phantom, TreeLinesUpWithVolume) {
  const Scene s = makePhantom();
  const Alignment a = checkAlignment(s.tree, s.volume);
  EXPECT_GT(a.fractionInside, 0.99);
  EXPECT_GT(a.medianAtCenterline, 3 * a.volumeMedian) << "centerlines sit in bright lumen";
}

TEST(Phantom, BrainScaleTreeHasEnoughVesselsAndPoints) {
  PhantomOptions o;
  o.size = 512;
  const VesselTree t = makePhantomTree(o);
  EXPECT_GE(t.vesselCount(), 200u);
  EXPECT_GE(t.pointCount(), 20000u);
}

}  // namespace
}  // namespace tc
