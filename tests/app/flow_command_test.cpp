// `render --flow` end to end on the real aorta flow and the carotid: path lines in the picture and
// in a .vtp file; the flow phantom from `phantom --flow`; bad flow input gets one line and exit 2.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "run_tubecast.h"
#include "test_paths.h"

namespace tc {
namespace {

using test::runTubecast;

std::string fileText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(FlowCommand, RendersTheRealAortaFlowAndWritesItsLines) {
  const auto dir = test::scratchDir("flow-aorta");
  const std::string f = test::dataPath("4dflownet-aorta-flow");
  const auto r = runTubecast("render --flow " + f + "/velocity.mha --magnitude " + f + "/magnitude.mha --seed-mask " + f +
                             "/mask.mha --mode dvr --loopback --particles 500 --gl none --size 200x200 -o " + (dir / "a.png").string() +
                             " --lines-out " + (dir / "a.vtp").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("500 particles seeded in"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "a.png"));
  const std::string vtp = fileText(dir / "a.vtp");
  EXPECT_NE(vtp.find("<VTKFile type=\"PolyData\""), std::string::npos);
  for (const char* name : {"Name=\"speed\"", "Name=\"time\"", "Name=\"class\"", "Name=\"offsets\""}) EXPECT_NE(vtp.find(name), std::string::npos) << name;
  EXPECT_EQ(vtp.find("NumberOfLines=\"0\""), std::string::npos);
}

TEST(FlowCommand, TheCarotidsVectorsAloneGiveTheirTmipAndStreamLines) {
  const auto dir = test::scratchDir("flow-carotid");
  const auto r = runTubecast("render --flow " + test::dataPath("vtk-carotid-pcmra/carotid.vtk") + " --velocity-unit cm/s --particles 300 --gl none --size 160x160 -o " +
                             (dir / "c.png").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("TMIP of the speed"), std::string::npos) << r.output;
}

TEST(FlowCommand, ThePhantomPlaysFromEachForm) {
  const auto dir = test::scratchDir("flow-phantom-cmd");
  auto r = runTubecast("phantom --flow -o " + (dir / "p").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("19 phases 50 ms apart"), std::string::npos) << r.output;
  const std::string p = (dir / "p").string();
  for (const std::string& field : {"--flow " + p + "/velocity.nii.gz", "--vx " + p + "/vx.nrrd --vy " + p + "/vy.nrrd --vz " + p + "/vz.nrrd",
                                   "--flow " + p + "/velocity_0*.mha " + p + "/velocity_1*.mha --phase-ms 50"}) {
    r = runTubecast("render " + field + " --seed-mask " + p + "/mask.mha --phase 5 --particles 300 --hide-laminar --line-colour class --gl none --size 120x120 -o " +
                    (dir / "x.png").string());
    EXPECT_EQ(r.status, 0) << field << "\n" << r.output;
    EXPECT_NE(r.output.find("at 250.0 ms"), std::string::npos) << r.output;
  }
}

// The lumen mask made into a tree (`extract`) and given with the flow: the TMIP is cast through
// the tree's tubes only (the selective path), and the particles start inside them.
TEST(FlowCommand, ATreeOfTheLumenTakesTheFlowThroughTheSelectivePath) {
  const auto dir = test::scratchDir("flow-phantom-tree");
  const std::string p = (dir / "p").string();
  auto r = runTubecast("phantom --flow -o " + p);
  ASSERT_EQ(r.status, 0) << r.output;
  r = runTubecast("extract " + p + "/mask.mha --threshold 0.5,1 -o " + p + "/lumen.tre");
  ASSERT_EQ(r.status, 0) << r.output;
  r = runTubecast("render --flow " + p + "/velocity.nii.gz --tubes " + p + "/lumen.tre --mode dvr --loopback --phase 5 --particles 300 --gl none --size 120x120 "
                  "--stats -o " + (dir / "s.png").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("selective dvr of TMIP of the speed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("inside the vessel tree"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("pixels covered 0,"), std::string::npos) << r.output;
}

TEST(FlowCommand, BadFlowInputGetsOneLineAndStatus2) {
  const auto dir = test::scratchDir("flow-bad");
  const std::string out = " --gl none --size 64x64 -o " + (dir / "x.png").string();
  struct Case {
    std::string args, says;
  } cases[] = {
      {"--flow " + (dir / "none.mha").string(), "none.mha"},
      {"--flow " + test::dataPath("4dflownet-aorta-flow/magnitude.mha"), "1 component per voxel, expected 3"},
      {"--flow " + test::dataPath("4dflownet-aorta-flow/velocity.mha") + " --phase 3", "--phase 3: the field has 1 phase"},
      {"--flow " + test::dataPath("4dflownet-aorta-flow/velocity.mha") + " " + test::dataPath("vtk-carotid-pcmra/carotid.vtk") + " --phase-ms 40",
       "differs from"},
      {"--flow " + test::dataPath("4dflownet-aorta-flow/velocity.mha") + " --seed-threshold 1e9", "no voxel to seed particles in"},
  };
  for (const Case& c : cases) {
    const auto r = runTubecast("render " + c.args + out);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace tc
