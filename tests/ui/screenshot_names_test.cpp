// Screenshot names skip what an earlier session left in the folder.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "test_paths.h"
#include "ui/screenshot_names.h"

namespace tc {
namespace {

TEST(ScreenshotNames, NeverOverwriteAnEarlierSessionsFiles) {
  const auto dir = test::scratchDir("shot-names");
  int count = 0;
  EXPECT_EQ(nextFreeShotBase(dir.string(), "tubecast-", count), (dir / "tubecast-1").string());
  std::ofstream(dir / "tubecast-1.png") << "x";
  std::ofstream(dir / "tubecast-2-depth.exr") << "x";  // a depth image alone also holds its number
  std::ofstream(dir / "tubecast-4.png") << "x";
  count = 0;  // a new session
  EXPECT_EQ(nextFreeShotBase(dir.string(), "tubecast-", count), (dir / "tubecast-3").string());
  EXPECT_EQ(count, 3);
  EXPECT_EQ(nextFreeShotBase(dir.string(), "tubecast-", count), (dir / "tubecast-5").string());
  EXPECT_EQ(nextFreeShotBase(dir.string(), "tubecast-window-", count = 0), (dir / "tubecast-window-1").string());
}

}  // namespace
}  // namespace tc
