// Resource limits and data safety: the memory cap is configurable (--memory-limit, before or
// after the subcommand, or TUBECAST_MEMORY_LIMIT) and a refused file names the claim that was
// too large; writes go to a temporary file first, so a failed write never truncates a file.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "model/io/file_access.h"
#include "model/load_limits.h"
#include "run_tubecast.h"
#include "test_paths.h"
#include "ui/image_output.h"

namespace tc {
namespace {

namespace fs = std::filesystem;
using test::runTubecast;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t filesIn(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(ResourceLimits, ByteSizesParse) {
  EXPECT_EQ(parseByteSize("512M", "x"), 512ull << 20);
  EXPECT_EQ(parseByteSize("4G", "x"), 4ull << 30);
  EXPECT_EQ(parseByteSize("1.5gb", "x"), 3ull << 29);
  EXPECT_EQ(parseByteSize("1000", "x"), 1000u);
  for (const char* bad : {"", "abc", "-1G", "4Q", "0", "nan"}) EXPECT_THROW(parseByteSize(bad, "x"), InputError) << bad;
}

TEST(ResourceLimits, MemoryCapRefusesAVolumeAndNamesTheClaim) {
  const fs::path dir = test::scratchDir("limits");
  ASSERT_EQ(runTubecast("phantom --size 64 -o " + dir.string()).status, 0);
  const std::string volume = (dir / "phantom.mha").string();  // 64x64x32 voxels
  ASSERT_EQ(runTubecast("info " + volume).status, 0);
  for (const std::string& args : {"--memory-limit 100k info " + volume, "info " + volume + " --memory-limit 100k",
                                  "render " + volume + " --path block --size 8x8 --memory-limit 100k -o " + (dir / "x.png").string()}) {
    const auto r = runTubecast(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(volume + ": DimSize claims"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("memory cap of 102400 bytes"), std::string::npos) << r.output;
  }
  const auto env = runTubecast("info " + volume + " --memory-limit 1G");
  EXPECT_EQ(env.status, 0) << env.output;
  const auto viaEnv = test::runTubecast("info " + volume, "TUBECAST_MEMORY_LIMIT=100k");
  EXPECT_EQ(viaEnv.status, 2) << viaEnv.output;
  const auto bad = runTubecast("--memory-limit lots info " + volume);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--memory-limit: 'lots', expected a size"), std::string::npos) << bad.output;
  const auto image = runTubecast("render --size 16384x16384 --memory-limit 1G -o " + (dir / "big.png").string());
  EXPECT_EQ(image.status, 2);
  EXPECT_NE(image.output.find("--size 16384x16384: the image claims"), std::string::npos) << image.output;
  fs::remove_all(dir);
}

TEST(DataSafety, AFailedWriteKeepsTheOldFile) {
  const fs::path dir = test::scratchDir("safety");
  const fs::path tree = dir / "tree.tre";
  writeFileAtomically(tree.string(), [](std::ostream& out) { out << "the old tree\n"; });
  EXPECT_THROW(writeFileAtomically(tree.string(),
                                   [](std::ostream& out) {
                                     out << "half of a new tr";
                                     throw InputError("disk full halfway");
                                   }),
               InputError);
  EXPECT_EQ(contents(tree), "the old tree\n");
  EXPECT_EQ(filesIn(dir), 1u) << "no temporary file is left behind";

  const fs::path png = dir / "shot.png";
  const std::uint8_t pixels[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 9, 9, 9};
  writeImage(png.string(), 2, 2, 3, PixelType::UInt8, pixels);
  const std::string before = contents(png);
  ASSERT_FALSE(before.empty());
  EXPECT_THROW(writeImage(png.string(), 0, 0, 3, PixelType::UInt8, pixels), InputError);  // OIIO refuses 0x0
  EXPECT_EQ(contents(png), before);
  EXPECT_THROW(writeImage((dir / "no-such-folder" / "shot.png").string(), 2, 2, 3, PixelType::UInt8, pixels), InputError);
  EXPECT_EQ(filesIn(dir), 2u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tc
