// `tubecast render` end to end: outputs, camera round trip, hiding, and clear errors.
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "run_tubecast.h"
#include "test_paths.h"

namespace tc {
namespace {

using test::RunResult;
using test::runTubecast;

std::vector<unsigned char> readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

template <typename T>
std::vector<T> readImage(const std::filesystem::path& p, OIIO::TypeDesc type, int& w, int& h, int& channels) {
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) return {};
  w = in->spec().width;
  h = in->spec().height;
  channels = in->spec().nchannels;
  std::vector<T> px(static_cast<std::size_t>(w) * h * channels);
  in->read_image(0, 0, 0, channels, type, px.data());
  return px;
}

TEST(RenderCommand, WritesImageIdsValuesDepthAndCamera) {
  const auto dir = test::scratchDir("render");
  const std::string base = "render --size 64x48 -o " + (dir / "a.png").string();
  auto r = runTubecast(base + " --ids-out " + (dir / "ids.tif").string() + " --value-out " + (dir / "v.tif").string() +
                       " --depth-out " + (dir / "d.exr").string() + " --camera-out " + (dir / "cam.json").string() + " --stats");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("pixels covered"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("project"), std::string::npos);
  int w, h, c;
  const auto ids = readImage<std::int32_t>(dir / "ids.tif", OIIO::TypeDesc::INT32, w, h, c);
  ASSERT_EQ(w, 64);
  ASSERT_EQ(h, 48);
  ASSERT_EQ(c, 1);
  auto in = OIIO::ImageInput::open((dir / "ids.tif").string());
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::INT32);
  int coveredPixels = 0;
  for (auto id : ids) coveredPixels += id >= 0;
  EXPECT_GT(coveredPixels, 20);
  const auto values = readImage<float>(dir / "v.tif", OIIO::TypeDesc::FLOAT, w, h, c);
  for (std::size_t i = 0; i < ids.size(); ++i) EXPECT_EQ(ids[i] < 0, std::isnan(values[i])) << i;

  // The saved camera reproduces the same image.
  r = runTubecast("render --size 64x48 -o " + (dir / "b.png").string() + " --camera " + (dir / "cam.json").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(readBytes(dir / "a.png"), readBytes(dir / "b.png"));

  // Hiding a vessel removes its id from the id image.
  const int victim = *std::max_element(ids.begin(), ids.end());
  r = runTubecast(base + " --hide " + std::to_string(victim) + " --ids-out " + (dir / "ids2.tif").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto ids2 = readImage<std::int32_t>(dir / "ids2.tif", OIIO::TypeDesc::INT32, w, h, c);
  for (auto id : ids2) EXPECT_NE(id, victim);
  std::filesystem::remove_all(dir);
}

TEST(RenderCommand, GlAndCpuDisplayAgreeAndBlockPathRuns) {
  const auto dir = test::scratchDir("render-gl");
  for (const char* gl : {"osmesa", "none"}) {
    const auto r = runTubecast(std::string("render --size 40x40 --depth-cue --gl ") + gl + " -o " + (dir / (std::string(gl) + ".png")).string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(std::string("display ") + gl), std::string::npos) << r.output;
  }
  int w, h, c;
  const auto a = readImage<std::uint8_t>(dir / "osmesa.png", OIIO::TypeDesc::UINT8, w, h, c);
  const auto b = readImage<std::uint8_t>(dir / "none.png", OIIO::TypeDesc::UINT8, w, h, c);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LE(std::abs(int(a[i]) - int(b[i])), 1);
  const auto r = runTubecast("render --path block --block-box vessels --size 40x40 -o " + (dir / "block.png").string());
  EXPECT_EQ(r.status, 0) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(RenderCommand, RealAortaPairRendersBothPaths) {
  const auto dir = test::scratchDir("render-aorta");
  const std::string pair = test::dataPath("vmtk-aorta-cta/aorta.mha") + " --tubes " +
                           test::dataPath("vmtk-aorta-cta/aorta-centerline-branches.vtp") + " --tubes-frame ras";
  for (const char* path : {"selective", "block"}) {
    const auto r = runTubecast("render " + pair + " --size 80x80 --elevation 80 --path " + path + " -o " + (dir / "x.png").string());
    EXPECT_EQ(r.status, 0) << r.output;
  }
  std::filesystem::remove_all(dir);
}

TEST(RenderCommand, BadRequestsGetOneClearLineAndStatus2) {
  const auto dir = test::scratchDir("render-bad");
  const std::string out = " -o " + (dir / "x.png").string();
  struct Case {
    std::string args, message;
  } cases[] = {
      {"render --hide 99999" + out, "--hide: no vessel with id 99999"},
      {"render --isolate 424242" + out, "--isolate: no vessel with id 424242"},
      {"render " + (dir / "missing.mha").string() + out, "missing.mha"},
      {"render " + test::dataPath("vmtk-aorta-cta/aorta.mha") + " --path selective" + out, "--path selective needs a vessel tree"},
      {"render --camera " + (dir / "missing.json").string() + out, "missing.json"},
      {"render -o " + (dir / "x.unknownformat").string(), "x.unknownformat"},
  };
  {
    std::ofstream(dir / "bad.json") << R"({"position": [0, 0]})";
  }
  const Case badCamera{"render --camera " + (dir / "bad.json").string() + out, "bad.json: position"};
  for (const Case& c : {cases[0], cases[1], cases[2], cases[3], cases[4], cases[5], badCamera}) {
    const auto r = runTubecast(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  // A volume alone, no path asked for: the block view, said so, with the way to a tree.
  const auto r = runTubecast("render " + test::dataPath("vmtk-aorta-cta/aorta.mha") + " --size 64x64" + out);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("no vessel tree: the block MIP of the whole volume (`tubecast extract` makes a tree)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("block mip of"), std::string::npos) << r.output;
  std::filesystem::remove_all(dir);
}

TEST(RenderCommand, ModesWriteColourAndTheirTransferFunction) {
  const auto dir = test::scratchDir("render-modes");
  const std::string tf = (dir / "tf.json").string();
  auto r = runTubecast("render --size 64x64 --mode dvr --shading --tf-out " + tf + " -o " + (dir / "dvr.png").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("selective dvr"), std::string::npos) << r.output;
  // The written function reads back, and renders the same picture when given as a file.
  r = runTubecast("render --size 64x64 --mode dvr --shading --tf " + tf + " -o " + (dir / "dvr2.png").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(readBytes(dir / "dvr.png"), readBytes(dir / "dvr2.png"));
  for (const std::string args : {"--mode cvp --cvp-fraction 0.5", "--mode mida --gamma 0.5 --tf cta", "--mode peel --peel-layers 2",
                                 "--mode dvr --pre-integrated --step 2", "--mode mip --loopback --min-thickness 0.5",
                                 "--mode dvr --path block --loopback --mask-threshold 800", "--mode cvp --path block"}) {
    r = runTubecast("render --size 48x48 " + args + " -o " + (dir / "m.png").string());
    EXPECT_EQ(r.status, 0) << args << "\n" << r.output;
  }
  std::filesystem::remove_all(dir);
}

TEST(RenderCommand, BadModeSettingsGetOneClearLine) {
  const auto dir = test::scratchDir("render-modes-bad");
  const std::string out = " -o " + (dir / "x.png").string();
  {
    std::ofstream(dir / "two.json") << R"({"kind": "2d", "widgets": [{"shape": "rectangle", "value": [1, 2], "gradient": [0, 1], "color": [1, 1, 1], "opacity": 0.5}]})";
    std::ofstream(dir / "bad.json") << R"({"kind": "1d", "points": [{"value": 1, "color": [1, 1, 1], "opacity": 1.5}]})";
  }
  struct Case {
    std::string args, message;
  } cases[] = {
      {"render --mode dvr --tf nosuch" + out, "transfer function 'nosuch': not a file or a preset (cta, tof-mra, bone, auto)"},
      {"render --mode dvr --tf " + (dir / "bad.json").string() + out, "bad.json: points[0].opacity: 1.5, expected 0..1"},
      {"render --mode dvr --pre-integrated --tf " + (dir / "two.json").string() + out, "pre-integration takes 1D ones"},
      {"render --mode dvr --path block --loopback --mask " + (dir / "missing.mha").string() + out, "missing.mha"},
      {"render --mode peel --peel-rise 0.1 --peel-fall 0.3" + out, "--peel-fall"},
  };
  for (const Case& c : cases) {
    const auto r = runTubecast(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tc
