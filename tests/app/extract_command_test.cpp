// `tubecast extract` end to end: a tree from the phantom's volume alone, the vesselness alone,
// and bad requests refused with one line and status 2.
#include <filesystem>

#include <gtest/gtest.h>

#include "model/io/tree_io.h"
#include "run_tubecast.h"
#include "test_paths.h"

namespace tc {
namespace {

using test::runTubecast;

TEST(ExtractCommand, TreeFromThePhantomAndTheVesselnessAlone) {
  const auto dir = test::scratchDir("extract-command");
  ASSERT_EQ(runTubecast("phantom --size 64 -o " + dir.string()).status, 0);
  const std::string volume = (dir / "phantom.mha").string();
  const test::RunResult r = runTubecast("extract " + volume + " -o " + (dir / "x.tre").string() + " --mask-out " + (dir / "mask.mha").string() +
                                  " --evaluate " + (dir / "phantom.tre").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("overlap OV"), std::string::npos) << r.output;
  EXPECT_GT(readTree((dir / "x.tre").string()).vesselCount(), 3u);
  EXPECT_TRUE(std::filesystem::exists(dir / "mask.mha"));
  const test::RunResult v = runTubecast("extract " + volume + " --vesselness-out " + (dir / "v.mha").string() + " --scales 1");
  ASSERT_EQ(v.status, 0) << v.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "v.mha"));
  const test::RunResult streamed =
      runTubecast("extract " + volume + " --vesselness-out " + (dir / "vs.mha").string() + " --scales 1 --vesselness-engine streamed");
  ASSERT_EQ(streamed.status, 0) << streamed.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "vs.mha"));
  EXPECT_FALSE(std::filesystem::exists(dir / "nothing.tre"));
}

TEST(ExtractCommand, BadRequestsGetOneLineAndStatus2) {
  const auto dir = test::scratchDir("extract-bad");
  ASSERT_EQ(runTubecast("phantom --size 32 -o " + dir.string()).status, 0);
  const std::string volume = (dir / "phantom.mha").string(), out = " -o " + (dir / "x.tre").string();
  for (const std::string& args : {volume + out + " --seed 1e5,0,0", volume + out + " --seed 1,2", volume + out + " --threshold 5,1",
                                  volume, std::string("nosuch.mha") + out}) {
    const test::RunResult r = runTubecast("extract " + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.tre")) << args << ": never an empty file";
  }
}

}  // namespace
}  // namespace tc
