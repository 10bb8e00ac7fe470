// The command line's own errors: every usage error exits 1, a mistyped command is named with the
// nearest one, a tree given as the volume points to --tubes, and --size reads the same everywhere.
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "model/io/tree_io.h"
#include "model/io/volume_io.h"
#include "render_fixtures.h"
#include "run_tubecast.h"
#include "test_paths.h"

namespace tc {
namespace {

using test::runTubecast;

TEST(CommandLine, UsageErrorsExitOne) {
  for (const char* args : {"render --bogus -o x.png", "render", "extract", "phantom --size", "bench --frames many"}) {
    const auto r = runTubecast(args);
    EXPECT_EQ(r.status, 1) << args << ": " << r.output;
  }
  EXPECT_EQ(runTubecast("--help").status, 0);
  EXPECT_EQ(runTubecast("render --help").status, 0);
}

TEST(CommandLine, AMistypedCommandIsNamed) {
  auto r = runTubecast("rendr x.mha");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("unknown command 'rendr'; did you mean 'render'?"), std::string::npos) << r.output;
  r = runTubecast("frobnicate");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("extract"), std::string::npos) << "the commands are listed: " << r.output;
}

TEST(CommandLine, ATreeGivenAsTheVolumePointsToTubes) {
  const auto dir = test::scratchDir("cli-tree-as-volume");
  ASSERT_EQ(runTubecast("phantom -o " + dir.string()).status, 0);
  for (const std::string& tree : {(dir / "phantom.tre").string(), test::dataPath("vmtk-aorta-cta/aorta-centerline.vtp"),
                                 test::dataPath("coronary-centrelines-vtk/721A_Centreline.vtk")}) {
    const auto r = runTubecast("render " + tree + " -o " + (dir / "x.png").string());
    EXPECT_EQ(r.status, 2) << tree;
    EXPECT_NE(r.output.find("--tubes"), std::string::npos) << r.output;
  }
}

TEST(CommandLine, SizeHasOneRangeEverywhere) {
  const auto dir = test::scratchDir("cli-size");
  ASSERT_EQ(runTubecast("phantom -o " + dir.string()).status, 0);
  const std::string volume = (dir / "phantom.mha").string(), tree = (dir / "phantom.tre").string();
  const std::string commands[] = {"render " + volume + " --tubes " + tree + " -o " + (dir / "x.png").string() + " --size ",
                                  "reformat " + volume + " --tubes " + tree + " --vessel 1 --view cross -o " + (dir / "y.png").string() + " --size ",
                                  "view " + volume + " --size "};
  for (const std::string& c : commands)
    for (const char* bad : {"0x10", "10x", "10x10x3", "16385x10", "-5x10", "x", "12 x 12"}) {
      const auto r = runTubecast(c + "'" + bad + "'");
      EXPECT_EQ(r.status, 1) << c << bad << ": a usage error: " << r.output;
      EXPECT_NE(r.output.find("expected WxH with 1..16384 each"), std::string::npos) << c << bad << ": " << r.output;
    }
  EXPECT_EQ(runTubecast(commands[0] + "3x2").status, 0);
  const auto r = runTubecast("bench --sizes 16385 --frames 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("1..16384"), std::string::npos) << r.output;
}


// A .vtp declares no frame: the one that puts the tree inside the volume is chosen and named;
// a .tre stays in ITK's LPS frame unasked.
TEST(CommandLine, TheTreesFrameIsChosenWhereTheFormatDeclaresNone) {
  const auto dir = test::scratchDir("cli-frame");
  const std::string aorta = test::dataPath("vmtk-aorta-cta/aorta.mha");
  auto r = test::runTubecast("render " + aorta + " --tubes " + test::dataPath("vmtk-aorta-cta/aorta-centerline.vtp") + " --size 64x64 -o " + (dir / "a.png").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("frame ras chosen (it puts 100% of the points inside"), std::string::npos) << r.output;
  r = test::runTubecast("render " + aorta + " --tubes " + test::dataPath("vmtk-aorta-cta/aorta-centerline.vtp") + " --tubes-frame ras --size 64x64 -o " + (dir / "b.png").string());
  EXPECT_EQ(r.output.find("chosen"), std::string::npos) << "a frame given is not chosen again: " << r.output;
  ASSERT_EQ(test::runTubecast("phantom --size 32 -o " + dir.string()).status, 0);
  r = test::runTubecast("render " + (dir / "phantom.mha").string() + " --tubes " + (dir / "phantom.tre").string() + " --size 64x64 -o " + (dir / "c.png").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("chosen"), std::string::npos) << r.output;
}


// bench takes WxH sizes and times the default view (render's camera, held still) apart from
// the turn, with the projection's tests per covered pixel in its JSON; --paths limits the sweep.
TEST(CommandLine, BenchTakesWxHAndTimesTheDefaultView) {
  const auto dir = test::scratchDir("cli-bench");
  const std::string json = (dir / "b.json").string();
  // A small volume and one straight vessel through it: the brute-force references stay cheap
  // (under the sanitizers too).
  ASSERT_EQ(runTubecast("phantom --size 32 -o " + dir.string()).status, 0);
  const Volume v = readVolume((dir / "phantom.mha").string());
  const glm::dvec3 n(v.dims[0] - 1, v.dims[1] - 1, v.dims[2] - 1);
  writeTree((dir / "line.tre").string(), test::treeOf({test::straight(1, v.worldFromIndex(n * 0.2), v.worldFromIndex(n * 0.8), 12, 1.0)}));
  const auto r = test::runTubecast("bench " + (dir / "phantom.mha").string() + " --tubes " + (dir / "line.tre").string() +
                                   " --scenes '' --paths selective --sizes 48x32 --steps 0.5 --margins 1 --threads 1 --frames 2 --render-modes none "
                                   "--reformat-size 0 --scaling none --flow-particles 0 --json " + json);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(json);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"mode\": \"selective-default-view\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"view\": \"default\""), std::string::npos);
  EXPECT_NE(text.find("\"width\": 48,\n      \"height\": 32"), std::string::npos) << text;
  EXPECT_NE(text.find("\"tests_per_covered_px\""), std::string::npos);
  EXPECT_EQ(text.find("block-"), std::string::npos) << "only the selective path was asked for";
  EXPECT_EQ(test::runTubecast("bench --paths slow --frames 1").status, 2);
}


// bench names its scenes; an unknown one is refused before anything is built. (The large-tree
// scene itself, the MouseLight axon in an angiogram of its own, is checked in the real-data tests:
// a bench run of it makes a 500x500 brute-force reference, too slow under the sanitizers.)
TEST(CommandLine, BenchRefusesAnUnknownScene) {
  const auto r = test::runTubecast("bench --scenes nerve --frames 1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("neuron"), std::string::npos) << "the message lists the scenes: " << r.output;
}

// A neuron's SWC is in micrometres: read as millimetres its angiogram would take terabytes, and
// phantom --from-tree says so (sizes and the way out) instead of running out of memory.
TEST(CommandLine, AnAngiogramTooLargeForMemoryIsRefusedWithItsSize) {
  const auto dir = test::scratchDir("cli-angiogram-too-large");
  const auto r = runTubecast("phantom --from-tree " + test::dataPath("mouselight-neurons-swc/2014-06-24_G-001_consensus.ccf.swc") + " -o " +
                             dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("voxels ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("give a coarser --spacing"), std::string::npos) << r.output;
}

// A tree given without a volume is drawn from its own radii and says so: not through the
// built-in phantom's image, which belongs to another tree. Its frame is lps unless told (said),
// and a frame that needs a volume's grid is refused.
TEST(CommandLine, ATreeWithoutAVolumeIsLabelledTubesOnly) {
  const auto dir = test::scratchDir("cli-tree-alone");
  const std::string swc = test::dataPath("brava-cerebral-arteries-swc/BG0003_ColorCoded.CNG.swc");
  const auto r = runTubecast("render --tubes " + swc + " --size 64x64 -o " + (dir / "t.png").string() + " --stats");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("(tubes only: no image; drawn from the tree's radii)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("built-in phantom"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no volume to choose a frame against: taken as lps"), std::string::npos) << r.output;
  const auto grid = runTubecast("render --tubes " + swc + " --tubes-frame vtk --size 64x64 -o " + (dir / "v.png").string());
  EXPECT_EQ(grid.status, 2) << grid.output;
  EXPECT_NE(grid.output.find("places the tree by a volume's grid"), std::string::npos) << grid.output;
}

}  // namespace
}  // namespace tc
