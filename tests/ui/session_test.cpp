// Sessions: a window's state survives the JSON round trip; bad fields are named; `render
// --session` renders what the session shows, and refuses options the session already sets.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "model/transfer_presets.h"
#include "render_fixtures.h"
#include "run_tubecast.h"
#include "ui/session.h"

namespace tc {
namespace {

namespace fs = std::filesystem;

ViewerState changedState(const Scene& scene) {
  ViewerState st;
  st.reset(scene, 320, 240);
  st.camera.position += glm::dvec3(5, -3, 2);
  st.camera.viewAngleDeg = 31;
  st.hideSubtree(scene, 1);
  st.settings.tubes.margin = 2.25;
  st.settings.tubes.extraMarginMm = 0.5;
  st.settings.sampling.stepVoxels = 0.75;
  st.settings.sampling.vessels = RayVessels::Nearest;
  st.settings.mode.compositing = Compositing::Dvr;
  st.settings.mode.shading = true;
  st.settings.mode.loopback.enabled = true;
  st.settings.mode.transferFunction = std::make_shared<const TransferFunction>(defaultTransferFunction(scene.volume, scene.tree));
  st.mode = ViewMode::SideBySide;
  st.display.window = 400;
  st.display.level = 900;
  st.display.depthCue = true;
  return st;
}

TEST(Session, RoundTripKeepsTheView) {
  const Scene& scene = test::smallPhantom();
  const ViewerState before = changedState(scene);
  const Session saved = sessionOf(before, scene, "vol.mha", "tree.tre", "ras");
  const Session loaded = sessionFromJson(sessionToJson(saved), "s.json");
  EXPECT_EQ(loaded.volume, fs::absolute("vol.mha").lexically_normal().string());
  EXPECT_EQ(loaded.tubesFrame, "ras");
  ViewerState after;
  after.reset(scene, 320, 240);
  applySession(loaded, scene, "s.json", after);
  EXPECT_NEAR(glm::length(after.camera.position - before.camera.position), 0.0, 1e-9);
  EXPECT_EQ(after.camera.viewAngleDeg, 31);
  EXPECT_EQ(after.visibility, before.visibility);
  EXPECT_EQ(after.settings.tubes.margin, 2.25);
  EXPECT_EQ(after.settings.tubes.extraMarginMm, 0.5);
  EXPECT_EQ(after.settings.sampling.stepVoxels, 0.75);
  EXPECT_EQ(after.settings.sampling.vessels, RayVessels::Nearest);
  EXPECT_EQ(after.settings.mode.compositing, Compositing::Dvr);
  EXPECT_TRUE(after.settings.mode.shading);
  EXPECT_TRUE(after.settings.mode.loopback.enabled);
  ASSERT_TRUE(after.settings.mode.transferFunction);
  EXPECT_TRUE(*after.settings.mode.transferFunction == *before.settings.mode.transferFunction);
  EXPECT_EQ(after.mode, ViewMode::SideBySide);
  EXPECT_NEAR(after.display.window, 400, 1e-6);
  EXPECT_NEAR(after.display.level, 900, 1e-6);
  EXPECT_TRUE(after.display.depthCue);
  EXPECT_FALSE(after.autoWindowPending);
}

TEST(Session, KeepsTheWindowsLayout) {
  Session s;
  s.layout = {false, true, true, 0.5};
  const Session loaded = sessionFromJson(sessionToJson(s), "s.json");
  EXPECT_FALSE(loaded.layout.annotate);
  EXPECT_TRUE(loaded.layout.rasCoordinates);
  EXPECT_TRUE(loaded.layout.vesselViews);
  EXPECT_EQ(loaded.layout.resolutionScale, 0.5);
  const Scene& scene = test::smallPhantom();
  ViewerState st;
  st.reset(scene, 64, 64);
  applySession(loaded, scene, "s.json", st);
  EXPECT_EQ(st.resolutionScale, 0.5);
  // An older session without the layout opens with the window's defaults.
  const Session old = sessionFromJson("{\"tubecast_session\": 1}", "s.json");
  EXPECT_TRUE(old.layout.annotate);
  EXPECT_FALSE(old.layout.vesselViews);
  EXPECT_EQ(old.layout.resolutionScale, 1.0);
}

TEST(Session, BadFieldsAreNamed) {
  const auto message = [](const std::string& text) {
    try {
      sessionFromJson(text, "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(message("{\"position\": [0,0,0]}").find("not a tubecast session"), std::string::npos);
  EXPECT_NE(message("{\"tubecast_session\": 1, \"margin\": -3}").find("s.json.margin"), std::string::npos);
  EXPECT_NE(message("{\"tubecast_session\": 1, \"ray_vessels\": \"some\"}").find("s.json.ray_vessels"), std::string::npos);
  EXPECT_NE(message("{\"tubecast_session\": 1, \"hidden\": [\"x\"]}").find("s.json.hidden"), std::string::npos);
  EXPECT_NE(message("{\"tubecast_session\": 1, \"mode\": {\"compositing\": \"xray\"}}").find("s.json.mode.compositing"), std::string::npos);
  EXPECT_NE(message("{\"tubecast_session\": 2}").find("version"), std::string::npos);
  EXPECT_NE(message("{\"tubecast_session\": 1, \"window_layout\": {\"resolution_scale\": 4}}").find("s.json.window_layout.resolution_scale"),
            std::string::npos);
  const Scene& scene = test::smallPhantom();
  ViewerState st;
  st.reset(scene, 64, 64);
  Session s;
  s.hiddenIds = {987654};
  EXPECT_THROW(applySession(s, scene, "s.json", st), InputError);
}

TEST(Session, RenderTakesTheSessionAndRefusesWhatItSets) {
  const fs::path dir = fs::temp_directory_path() / ("tubecast-session-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Session session;  // the built-in phantom, wider margins, the paper's rule
  session.settings.tubes.margin = 2;
  session.settings.sampling.vessels = RayVessels::Nearest;
  const std::string path = (dir / "s.json").string();
  writeSession(path, session);
  const std::string out = (dir / "a.png").string();
  test::RunResult r = test::runTubecast("render --session " + path + " --size 64x64 --ids-out " + (dir / "ids.tif").string() + " -o " + out);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
  r = test::runTubecast("render --session " + path + " --margin 2 -o " + out);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("excludes"), std::string::npos) << r.output;
  r = test::runTubecast("render --session " + (dir / "missing.json").string() + " -o " + out);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("missing.json"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tc
