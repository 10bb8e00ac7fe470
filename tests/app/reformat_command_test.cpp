// `tubecast reformat` and `tubecast measure` end to end: every view of the real aorta written,
// the stenosis phantom's profile as CSV against its known diameters, and bad requests refused
// with one line and status 2.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "model/stenosis_phantom.h"
#include "run_tubecast.h"
#include "test_paths.h"

namespace tc {
namespace {

using test::runTubecast;

const std::string kAorta = test::dataPath("vmtk-aorta-cta/aorta.mha") + " --tubes " + test::dataPath("vmtk-aorta-cta/aorta-centerline.vtp");

TEST(ReformatCommand, EveryViewOfTheAorta) {
  const auto dir = test::scratchDir("reformat-views");
  for (const char* view : {"cross", "straightened", "stretched", "projected", "axial", "coronal", "sagittal"}) {
    const std::string out = (dir / (std::string(view) + ".png")).string();
    const test::RunResult r = runTubecast("reformat " + kAorta + " --tubes-frame ras --vessel 1 --view " + view + " --size 128x96 --slab 2 --cursor 30 -o " + out);
    ASSERT_EQ(r.status, 0) << view << ": " << r.output;
    EXPECT_TRUE(std::filesystem::exists(out)) << view;
  }
  const std::string values = (dir / "values.tif").string();
  ASSERT_EQ(runTubecast("reformat " + kAorta + " --tubes-frame ras --vessel 2 --to-vessel 1 --view straightened --angle 45 -o " + (dir / "between.png").string() +
                        " --value-out " + values).status, 0);
  EXPECT_TRUE(std::filesystem::exists(values));
}

TEST(MeasureCommand, ProfileOfTheStenosisPhantomAsCsv) {
  const auto dir = test::scratchDir("measure-stenosis");
  ASSERT_EQ(runTubecast("phantom --stenosis -o " + dir.string()).status, 0);
  const std::string csv = (dir / "profile.csv").string();
  const test::RunResult r = runTubecast("measure " + (dir / "stenosis.mha").string() + " --tubes " + (dir / "stenosis.tre").string() + " --vessel 1 --csv " + csv);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("stenosis 70"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("stenosis 49"), std::string::npos) << r.output;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "arc_mm,x_mm,y_mm,z_mm,tx,ty,tz,nx,ny,nz,radius_tree_mm,d_min_mm,d_max_mm,area_mm2");
  const StenosisPhantomOptions truth;
  int rows = 0, checked = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 14u) << line;
    const double arc = v[0];
    EXPECT_NEAR(v[10], stenosisRadiusAt(truth, arc), 0.01) << line;
    const bool flat = std::abs(stenosisRadiusAt(truth, arc + 0.5) - stenosisRadiusAt(truth, arc - 0.5)) < 0.05;
    if (arc < 8 || arc > 72 || !flat) continue;
    ++checked;
    EXPECT_NEAR(v[11], 2 * stenosisRadiusAt(truth, arc), 0.3) << line;
    EXPECT_NEAR(v[13], M_PI * stenosisRadiusAt(truth, arc) * stenosisRadiusAt(truth, arc), 0.1 * M_PI * 9) << line;
  }
  EXPECT_GT(rows, 300);
  EXPECT_GT(checked, 100);
}

TEST(PlaqueTfCommand, CoronaryPhantomToBothFunctionsAndAColouredView) {
  const auto dir = test::scratchDir("plaque-tf");
  const test::RunResult p = runTubecast("phantom --coronary --from-tree " + test::dataPath("coronary-centrelines-vtk/721A_Centreline.vtk") + " -o " + dir.string());
  ASSERT_EQ(p.status, 0) << p.output;
  EXPECT_NE(p.output.find("calcified, stenosis 70 %"), std::string::npos) << p.output;
  const std::string scene = (dir / "coronary.mha").string() + " --tubes " + (dir / "coronary.tre").string();
  const std::string tf2 = (dir / "tf2d.json").string(), tf3 = (dir / "tf3d.json").string();
  const test::RunResult r = runTubecast("plaque-tf " + scene + " --tf2d-out " + tf2 + " --tf3d-out " + tf3);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("wall mu 1"), std::string::npos) << r.output;
  ASSERT_EQ(runTubecast("reformat " + scene + " --vessel 1 --view cross --cursor 77 --tf " + tf2 + " --size 64x64 -o " + (dir / "x.png").string()).status, 0);
  ASSERT_EQ(runTubecast("render " + scene + " --mode dvr --tf " + tf3 + " --size 64x64 -o " + (dir / "d.png").string()).status, 0);
  EXPECT_EQ(runTubecast("phantom --coronary -o " + dir.string()).status, 2) << "needs a tree";
}

TEST(ReformatCommand, BadRequestsGetOneLineAndStatus2) {
  const auto dir = test::scratchDir("reformat-bad");
  const std::string out = " -o " + (dir / "x.png").string();
  for (const std::string& args : {"reformat " + kAorta + " --tubes-frame ras --vessel 99" + out, "reformat " + kAorta + " --tubes-frame ras --vessel 1 --point 100000" + out,
                                  "measure " + kAorta + " --tubes-frame ras --vessel 99", std::string("measure nosuch.mha --tubes nosuch.tre --vessel 1")}) {
    const test::RunResult r = runTubecast(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << ": " << r.output;
  }
  // The tree forced into the wrong frame: the loader's warning names the right one, then the refusal.
  const test::RunResult r = runTubecast("reformat " + kAorta + " --tubes-frame lps --vessel 1" + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("lies outside the volume"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

}  // namespace
}  // namespace tc
