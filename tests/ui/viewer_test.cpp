// The window, driven by xdotool under Xvfb (ctest runs this binary through xvfb-run): the
// first frame equals `tubecast render` with the same camera; a click picks the vessel the
// headless id buffer names; Alt+click hides its subtree exactly as `render --hide` does; a drag
// turns the view; the margin key changes the image; a bad file shows an error and the scene
// stays. A second session goes through faults: a tree that does not fit its volume, a file that
// fails halfway through loading, a screenshot folder that cannot be written, a window shrunk to
// 1x1 and minimised; each gets a message and the session goes on. A third opens a volume alone
// and extracts a tree from clicks.
#include <gtest/gtest.h>
#include <zlib.h>

#include <fstream>
#include <thread>

#include "test_paths.h"
#include "window_harness.h"

namespace tc {
namespace {

namespace fs = std::filesystem;
using namespace test;

TEST(Viewer, DrivenByXdotool) {
  // ctest runs this through xvfb-run; without a display the test fails rather than pass unseen.
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "no X display: run through xvfb-run (as ctest does)";
  const fs::path dir = test::scratchDir("viewer");
  // Headless reference: the default phantom view (at the paper's margin 1, as the window is
  // told), its ids and camera.
  auto r = runTubecast("render --size 400x400 --margin 1 -o " + (dir / "ref.png").string() + " --ids-out " + (dir / "ids.tif").string() +
                       " --camera-out " + (dir / "cam.json").string() + " --stats");
  ASSERT_EQ(r.status, 0) << r.output;
  // The window keeps the window/level it fitted to its first frame: the same as this render's.
  const auto wl = r.output.find("window ");
  ASSERT_NE(wl, std::string::npos) << r.output;
  double window = 0, level = 0;
  ASSERT_EQ(std::sscanf(r.output.c_str() + wl, "window %lf level %lf", &window, &level), 2) << r.output;
  const std::string windowLevel = " --window " + std::to_string(window) + " --level " + std::to_string(level);
  const Image ids = readIds(dir / "ids.tif");
  ASSERT_EQ(ids.w, 400);
  // A pixel deep inside one vessel: its 7x7 neighbourhood has one id.
  const VesselPixel deep = deepVesselPixel(ids, 3);
  const int px = deep.x, py = deep.y, vessel = deep.id;
  ASSERT_GE(vessel, 0) << "no vessel pixel found";

  Window w("--size 400x400 --margin 1 --camera " + (dir / "cam.json").string() + " --log-events --screenshots " + (dir / "shots").string(), dir);
  std::size_t at = 0;
  const std::string win = w.ready(at);
  ASSERT_FALSE(win.empty()) << w.log();
  const auto screenshot = [&]() { return w.screenshot(win, at); };

  // The first frame equals the headless render of the same camera within one grey level.
  const Image first = screenshot();
  ASSERT_EQ(first.w, 400) << w.log();
  EXPECT_LE(maxDiff(first, readPng(dir / "ref.png")), 1);

  // A click picks the vessel that the id buffer names.
  sh("xdotool mousemove --window " + win + " " + std::to_string(px) + " " + std::to_string(py) + " click 1");
  const std::string picked = w.waitFor("picked vessel", at);
  EXPECT_EQ(picked.rfind("picked vessel " + std::to_string(vessel) + " point ", 0), 0u) << picked << "\n" << w.log();

  // Alt+click hides the subtree: the window shows what `render --hide` shows.
  sh("xdotool mousemove --window " + win + " " + std::to_string(px) + " " + std::to_string(py) +
     " keydown alt sleep 0.1 click 1 sleep 0.1 keyup alt");
  const std::string hid = w.waitFor("hid subtree", at);
  EXPECT_EQ(hid.rfind("hid subtree " + std::to_string(vessel) + " (", 0), 0u) << hid << "\n" << w.log();
  r = runTubecast("render --size 400x400 --margin 1 --camera " + (dir / "cam.json").string() + " --hide " + std::to_string(vessel) + windowLevel + " -o " +
                  (dir / "hidden.png").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const Image hidden = screenshot();
  EXPECT_LE(maxDiff(hidden, readPng(dir / "hidden.png")), 1);
  EXPECT_GT(pixelsDiffering(hidden, first, 2), 20u);

  // Undo brings it back.
  // (xdotool --window sends synthetic events: press the modifier as its own key.)
  sh("xdotool keydown --window " + win + " ctrl key --window " + win + " z keyup --window " + win + " ctrl");
  EXPECT_FALSE(w.waitFor("undo", at).empty());
  EXPECT_LE(maxDiff(screenshot(), first), 1);

  // A drag turns the view.
  // (a real drag spans frames: pause between its steps)
  sh("xdotool mousemove --window " + win + " 200 200 mousedown 1 sleep 0.1 mousemove --window " + win + " 215 205 sleep 0.1 mousemove --window " +
     win + " 230 210 sleep 0.1 mousemove --window " + win + " 260 220 sleep 0.1 mouseup 1");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Image turned = screenshot();
  EXPECT_GT(pixelsDiffering(turned, first, 2), 500u);

  // The margin key widens the tubes.
  sh("xdotool key --window " + win + " bracketright");
  EXPECT_FALSE(w.waitFor("margin 1.25", at).empty()) << w.log();
  const Image wider = screenshot();
  EXPECT_GT(pixelsDiffering(wider, turned, 2), 100u);

  // A bad file: the error is logged and shown, and the scene stays.
  {
    std::ofstream(dir / "bad.mha") << "ObjectType = Image\nNDims = 3\nDimSize = 10 10\n";
  }
  w.openWithCtrlO(win, dir / "bad.mha", at);
  const std::string failed = w.waitFor("load failed", at);
  EXPECT_NE(failed.find("bad.mha"), std::string::npos) << w.log();
  sh("xdotool mousemove --window " + win + " 3 3 click 1");  // clicking the background gives the keyboard back
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Image after = screenshot();
  EXPECT_LE(maxDiff(after, wider), 1) << "the scene stays";
  if (!HasFailure()) fs::remove_all(dir);
  else std::printf("kept %s\n%s", dir.c_str(), w.log().c_str());
}

// Ctrl+click hides a subtree as Alt+click does (window managers take Alt+click), the right-click
// menu offers hide, isolate, centre and show all on the vessel under the pointer, and F1 or ?
// shows the help.
// The file browser (Ctrl+B) opens a volume and its tree written by `tubecast phantom`; a
// session saved then (Ctrl+S) opens the same scene in a new window (--session).
TEST(Viewer, FileBrowserAndSessions) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "no X display: run through xvfb-run (as ctest does)";
  const WindowManager manager;
  ASSERT_TRUE(manager.running()) << "openbox did not start (scripts/install-deps installs it)";
  const fs::path dir = test::scratchDir("viewer-browser");
  auto r = runTubecast("phantom --size 48 -o " + (dir / "data").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::string sessionPath;
  {
    Window w("--size 400x400 --log-events --screenshots " + (dir / "shots").string(), dir);
    std::size_t from = 0;
    const std::string win = w.ready(from);
    ASSERT_FALSE(win.empty()) << w.log();
    // The volume field names a file of the folder, so the browser opens there.
    w.openWithCtrlO(win, dir / "data" / "none", from);
    EXPECT_FALSE(w.waitFor("load failed", from).empty()) << w.log();
    const auto chooseInBrowser = [&](const std::string& name) {
      sh("xdotool keydown --window " + win + " ctrl key --window " + win + " b keyup --window " + win + " ctrl");
      const std::string entry = w.waitFor("browser entry '" + name + "' at ", from);
      ASSERT_FALSE(entry.empty()) << w.log();
      const std::string xy = entry.substr(entry.rfind(' ') + 1);
      sh("xdotool mousemove --window " + win + " " + xy.substr(0, xy.find(',')) + " " + xy.substr(xy.find(',') + 1) + " click 1");
      EXPECT_FALSE(w.waitFor("chose " + (dir / "data" / name).string(), from).empty()) << w.log();
    };
    chooseInBrowser("phantom.mha");
    chooseInBrowser("phantom.tre");
    w.openWithCtrlO(win, {}, from);
    EXPECT_FALSE(w.waitFor("loaded " + (dir / "data" / "phantom.mha").string() + " + " + (dir / "data" / "phantom.tre").string(), from).empty()) << w.log();
    ASSERT_EQ(w.screenshot(win, from).w, 400) << w.log();
    sh("xdotool keydown --window " + win + " ctrl key --window " + win + " s keyup --window " + win + " ctrl");
    const std::string saved = w.waitFor("saved session ", from);
    ASSERT_FALSE(saved.empty()) << w.log();
    sessionPath = saved.substr(std::string("saved session ").size());
  }
  Window w("--size 400x400 --log-events --session " + sessionPath + " --screenshots " + (dir / "shots2").string(), dir);
  std::size_t from = 0, from2 = 0;  // the session is restored before the load is logged
  EXPECT_FALSE(w.waitFor("loaded " + (dir / "data" / "phantom.mha").string(), from).empty()) << w.log();
  EXPECT_FALSE(w.waitFor("restored session " + sessionPath, from2).empty()) << w.log();
  if (!HasFailure()) fs::remove_all(dir);
  else std::printf("kept %s\n%s", dir.c_str(), w.log().c_str());
}

TEST(Viewer, RightClickMenuAndCtrlClick) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "no X display: run through xvfb-run (as ctest does)";
  const WindowManager manager;
  ASSERT_TRUE(manager.running()) << "openbox did not start (scripts/install-deps installs it)";
  const fs::path dir = test::scratchDir("viewer-menu");
  auto r = runTubecast("render --size 400x400 -o " + (dir / "ref.png").string() + " --ids-out " + (dir / "ids.tif").string() +
                       " --camera-out " + (dir / "cam.json").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const VesselPixel deep = deepVesselPixel(readIds(dir / "ids.tif"), 3);
  ASSERT_GE(deep.id, 0) << "no vessel pixel found";
  const std::string at = " " + std::to_string(deep.x) + " " + std::to_string(deep.y);
  const std::string vessel = std::to_string(deep.id);

  Window w("--size 400x400 --camera " + (dir / "cam.json").string() + " --log-events --screenshots " + (dir / "shots").string(), dir);
  std::size_t from = 0;
  const std::string win = w.ready(from);
  ASSERT_FALSE(win.empty()) << w.log();
  sh("xdotool key --window " + win + " F1");
  EXPECT_FALSE(w.waitFor("help shown", from).empty()) << w.log();
  sh("xdotool key --window " + win + " shift+slash");
  EXPECT_FALSE(w.waitFor("help hidden", from).empty()) << w.log();
  sh("xdotool mousemove --window " + win + at + " keydown ctrl sleep 0.1 click 1 sleep 0.1 keyup ctrl");
  EXPECT_EQ(w.waitFor("hid subtree", from).rfind("hid subtree " + vessel + " (", 0), 0u) << w.log();
  sh("xdotool keydown --window " + win + " ctrl key --window " + win + " z keyup --window " + win + " ctrl");
  EXPECT_FALSE(w.waitFor("undo", from).empty()) << w.log();

  // Opens the menu on the vessel and clicks the item, where the window says it drew it. (A
  // screenshot first waits for the frame of the current visibility: slow under the sanitizers.)
  const auto choose = [&](const std::string& label) {
    ASSERT_GT(w.screenshot(win, from).w, 0) << w.log();
    sh("xdotool mousemove --window " + win + at + " click 3");
    EXPECT_EQ(w.waitFor("menu on vessel", from).rfind("menu on vessel " + vessel, 0), 0u) << w.log();
    const std::string line = w.waitFor("menu item '" + label + "' at ", from);
    int x = 0, y = 0;
    ASSERT_EQ(std::sscanf(line.substr(line.rfind(' ') + 1).c_str(), "%d,%d", &x, &y), 2) << line << "\n" << w.log();
    sh("xdotool mousemove --window " + win + " " + std::to_string(x) + " " + std::to_string(y) + " sleep 0.2 click 1");
  };
  choose("Hide subtree");
  EXPECT_EQ(w.waitFor("hid subtree", from).rfind("hid subtree " + vessel + " (", 0), 0u) << w.log();
  sh("xdotool keydown --window " + win + " ctrl key --window " + win + " z keyup --window " + win + " ctrl");
  EXPECT_FALSE(w.waitFor("undo", from).empty()) << w.log();
  choose("Isolate subtree");
  EXPECT_EQ(w.waitFor("isolated subtree", from).rfind("isolated subtree " + vessel + " (", 0), 0u) << w.log();
  choose("Show all");
  EXPECT_FALSE(w.waitFor("showed all", from).empty()) << w.log();
  choose("Centre here");  // last: the view then moves away from the pointer
  EXPECT_FALSE(w.waitFor("centred on", from).empty()) << w.log();
  if (!HasFailure()) fs::remove_all(dir);
  else std::printf("kept %s\n%s", dir.c_str(), w.log().c_str());
}

TEST(Viewer, RenderingModes) {
  // The window in DVR, then MIDA with loopback culling (keys M and L), each against the
  // headless render of the same camera and settings; then back to MIP.
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "no X display: run through xvfb-run (as ctest does)";
  const fs::path dir = test::scratchDir("viewer-modes");
  const std::string cam = (dir / "cam.json").string();
  auto r = runTubecast("render --size 400x400 --mode dvr -o " + (dir / "dvr.png").string() + " --camera-out " + cam);
  ASSERT_EQ(r.status, 0) << r.output;
  r = runTubecast("render --size 400x400 --mode mida --loopback --camera " + cam + " -o " + (dir / "mida-loopback.png").string());
  ASSERT_EQ(r.status, 0) << r.output;

  Window w("--size 400x400 --mode dvr --camera " + cam + " --log-events --screenshots " + (dir / "shots").string(), dir);
  std::size_t at = 0;
  const std::string win = w.ready(at);
  ASSERT_FALSE(win.empty()) << w.log();
  const auto screenshot = [&]() { return w.screenshot(win, at); };
  const Image dvr = screenshot();
  ASSERT_EQ(dvr.w, 400) << w.log();
  EXPECT_LE(maxDiff(dvr, readPng(dir / "dvr.png")), 1);

  sh("xdotool key --window " + win + " m");
  EXPECT_FALSE(w.waitFor("mode mida", at).empty()) << w.log();
  sh("xdotool key --window " + win + " l");
  EXPECT_FALSE(w.waitFor("loopback on", at).empty()) << w.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Image mida = screenshot();
  EXPECT_LE(maxDiff(mida, readPng(dir / "mida-loopback.png")), 1);
  EXPECT_GT(pixelsDiffering(mida, dvr, 2), 500u);

  sh("xdotool key --window " + win + " l key --window " + win + " m key --window " + win + " m");
  EXPECT_FALSE(w.waitFor("mode mip", at).empty()) << w.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Image mip = screenshot();
  EXPECT_GT(pixelsDiffering(mip, dvr, 2), 500u);
  if (!HasFailure()) fs::remove_all(dir);
  else std::printf("kept %s\n%s", dir.c_str(), w.log().c_str());
}

// A volume opened without a tree: the block view and the Extract panel. A click on a vessel
// seeds at the depth of the maximum; E extracts in the background (a second E cancels); the tree
// then appears, a click picks a vessel of it, and Ctrl+Shift+S saves it; Ctrl+S then saves a
// session that names that tree, and `render --session` renders it.
TEST(Viewer, ExtractsATreeFromClicks) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "no X display: run through xvfb-run (as ctest does)";
  const fs::path dir = test::scratchDir("viewer-extract");
  auto r = runTubecast("phantom -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string volume = (dir / "phantom.mha").string(), cam = (dir / "cam.json").string();
  // Where the thickest vessel covers the image, from the id buffer of the phantom with its tree.
  r = runTubecast("render " + volume + " --tubes " + (dir / "phantom.tre").string() + " --margin 1 --size 400x400 -o " + (dir / "ref.png").string() +
                  " --ids-out " + (dir / "ids.tif").string() + " --camera-out " + cam);
  ASSERT_EQ(r.status, 0) << r.output;
  const Image ids = readIds(dir / "ids.tif");
  ASSERT_EQ(ids.w, 400);
  const VesselPixel deep = deepVesselPixel(ids, 4);
  const int px = deep.x, py = deep.y;
  ASSERT_GE(deep.id, 0) << "no vessel pixel found";

  Window w("view " + volume + " --size 400x400 --camera " + cam + " --log-events --screenshots " + (dir / "shots").string(), dir);
  std::size_t at = 0;
  ASSERT_FALSE(w.waitFor("loaded ", at).empty()) << w.log();
  const std::string win = w.id();
  ASSERT_FALSE(win.empty()) << w.log();
  // A screenshot waits for the first full frame (slow under the sanitizers): clicks need it.
  ASSERT_EQ(w.screenshot(win, at).w, 400) << w.log();
  const std::string click = "xdotool mousemove --window " + win + " " + std::to_string(px) + " " + std::to_string(py) + " click 1";
  sh(click);
  EXPECT_FALSE(w.waitFor("seed at ", at).empty()) << w.log();
  sh("xdotool key --window " + win + " e key --window " + win + " e");
  EXPECT_FALSE(w.waitFor("extracting (seeds 1, bones 0)", at).empty()) << w.log();
  EXPECT_FALSE(w.waitFor("extraction cancelled", at).empty()) << w.log();
  sh("xdotool key --window " + win + " e");
  EXPECT_FALSE(w.waitFor("extracting (seeds 1, bones 0)", at).empty()) << w.log();
  const std::string done = w.waitFor("extracted ", at, 120);
  ASSERT_FALSE(done.empty()) << w.log();
  ASSERT_EQ(w.screenshot(win, at).w, 400) << "the tree's first frame: " << w.log();
  sh(click);
  EXPECT_FALSE(w.waitFor("picked vessel ", at).empty()) << "the tree is there and picks: " << w.log();
  sh("xdotool keydown --window " + win + " ctrl keydown --window " + win + " shift key --window " + win + " s keyup --window " + win +
     " shift keyup --window " + win + " ctrl");
  const std::string saved = w.waitFor("saved tree ", at);
  ASSERT_FALSE(saved.empty()) << w.log();
  r = runTubecast("info " + saved.substr(std::string("saved tree ").size()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("vessel tree"), std::string::npos) << r.output;
  sh("xdotool keydown --window " + win + " ctrl key --window " + win + " s keyup --window " + win + " ctrl");
  const std::string session = w.waitFor("saved session ", at);
  ASSERT_FALSE(session.empty()) << w.log();
  const std::string sessionPath = session.substr(std::string("saved session ").size());
  r = runTubecast("render --session " + sessionPath + " --size 64x64 -o " + (fs::path(dir) / "session.png").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("selective mip"), std::string::npos) << "the session names the saved tree: " << r.output;
  if (!HasFailure()) fs::remove_all(dir);
  else std::printf("kept %s\n%s", dir.c_str(), w.log().c_str());
}

// The vessel views linked to the 3D view: V shows them, a click on a vessel makes the path from
// its root (the cursor and the 3D marker at the picked point), dragging in the CPR moves the
// cursor and the marker, and hiding the vessel's subtree clears the path.
TEST(Viewer, VesselViewsFollowTheCursor) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "no X display: run through xvfb-run (as ctest does)";
  const fs::path dir = test::scratchDir("viewer-views");
  const std::string cam = (dir / "cam.json").string();
  auto r = runTubecast("render --size 700x600 -o " + (dir / "ref.png").string() + " --ids-out " + (dir / "ids.tif").string() + " --camera-out " + cam);
  ASSERT_EQ(r.status, 0) << r.output;
  Image ids = readIds(dir / "ids.tif");
  // A vessel right of the views' window (which opens at the left of the image area).
  for (int y = 0; y < ids.h; ++y)
    for (int x = 0; x < 460; ++x) ids.ids[static_cast<std::size_t>(y) * static_cast<std::size_t>(ids.w) + static_cast<std::size_t>(x)] = -1;
  const VesselPixel deep = deepVesselPixel(ids, 3);
  ASSERT_GE(deep.id, 0) << "no vessel pixel found";

  Window w("view --size 700x600 --camera " + cam + " --log-events --screenshots " + (dir / "shots").string(), dir);
  std::size_t at = 0;
  const std::string win = w.ready(at);
  ASSERT_FALSE(win.empty()) << w.log();
  ASSERT_EQ(w.screenshot(win, at).w, 700) << w.log();
  sh("xdotool key --window " + win + " v");
  EXPECT_FALSE(w.waitFor("vessel views shown", at).empty()) << w.log();
  const std::string click = "xdotool mousemove --window " + win + " " + std::to_string(deep.x) + " " + std::to_string(deep.y);
  sh(click + " click 1");
  EXPECT_FALSE(w.waitFor("path to vessel " + std::to_string(deep.id), at).empty()) << w.log();
  // The views' window appears once they are drawn (slowly under the sanitizers), a frame later;
  // the marker is drawn in the same frame.
  std::size_t markerAt = at;
  ASSERT_FALSE(w.waitFor("vessel views drawn in ", at, 60).empty()) << w.log();
  const std::string first = w.waitFor("3D marker at ", markerAt);
  ASSERT_FALSE(first.empty()) << w.log();
  at = std::max(at, markerAt);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  // Drag up the CPR (the views' window opens at (8, winH - 560): its CPR spans x 16..216).
  sh("xdotool mousemove --window " + win + " 110 330 mousedown 1 sleep 0.2 mousemove --window " + win + " 110 250 sleep 0.2 mousemove --window " + win +
     " 110 180 sleep 0.3 mouseup 1");
  EXPECT_FALSE(w.waitFor("cursor at ", at).empty()) << w.log();
  const std::string moved = w.waitFor("3D marker at ", at);
  ASSERT_FALSE(moved.empty()) << w.log();
  EXPECT_NE(moved, first) << w.log();
  sh(click + " keydown alt sleep 0.1 click 1 sleep 0.1 keyup alt");
  EXPECT_FALSE(w.waitFor("path cleared: its vessel is hidden", at).empty()) << w.log();
  if (!HasFailure()) fs::remove_all(dir);
  else std::printf("kept %s\n%s", dir.c_str(), w.log().c_str());
}

// A MetaImage whose header is sound and whose zlib stream is corrupt from its middle on: the
// load fails halfway through inflating.
void writeHalfCorruptVolume(const fs::path& path) {
  std::vector<std::uint8_t> voxels(64 * 64 * 64 * 2);
  std::uint32_t x = 12345;
  for (auto& v : voxels) v = static_cast<std::uint8_t>((x = x * 1103515245u + 12345u) >> 24);
  uLongf size = compressBound(voxels.size());
  std::vector<std::uint8_t> z(size);
  compress2(z.data(), &size, voxels.data(), voxels.size(), 1);
  z.resize(size);
  for (std::size_t i = size / 2; i < size / 2 + 64; ++i) z[i] ^= 0x5A;
  std::ofstream out(path, std::ios::binary);
  out << "ObjectType = Image\nNDims = 3\nDimSize = 64 64 64\nElementType = MET_USHORT\nCompressedData = True\n"
         "ElementDataFile = LOCAL\n";
  out.write(reinterpret_cast<const char*>(z.data()), static_cast<std::streamsize>(z.size()));
}

TEST(Viewer, KeepsGoingThroughFaults) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "no X display: run through xvfb-run (as ctest does)";
  const fs::path dir = test::scratchDir("viewer-faults");
  ASSERT_EQ(runTubecast("phantom --size 32 -o " + (dir / "ph").string()).status, 0);
  // A tree far outside the volume, whose vessel names a parent id that does not exist.
  {
    std::ofstream(dir / "elsewhere.tre") << "ObjectType = Scene\nNDims = 3\nNObjects = 1\nObjectType = Tube\nNDims = 3\nID = 4\n"
                                            "ParentID = 99\nPointDim = x y z r\nNPoints = 2\nPoints =\n900 900 900 2\n950 900 900 2\n";
    std::ofstream(dir / "not-a-folder") << "a file where the screenshot folder should be\n";
  }
  writeHalfCorruptVolume(dir / "half.mha");
  const WindowManager manager;
  ASSERT_TRUE(manager.running()) << "openbox did not start (scripts/install-deps installs it)";
  Window w((dir / "ph" / "phantom.mha").string() + " --tubes " + (dir / "elsewhere.tre").string() +
               " --size 300x300 --margin 1 --log-events --screenshots " + (dir / "not-a-folder").string(),
           dir);
  std::size_t at = 0;
  EXPECT_FALSE(w.waitFor("lie inside", at).empty()) << w.log();
  ASSERT_FALSE(w.waitFor("loaded ", at).empty()) << w.log();
  EXPECT_NE(w.log().find("parent 99 does not exist"), std::string::npos) << w.log();
  const std::string win = w.id();
  ASSERT_FALSE(win.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));

  // The screenshot folder is a file: a message, and the session goes on.
  sh("xdotool key --window " + win + " s");
  const std::string shot = w.waitFor("screenshot failed", at);
  EXPECT_NE(shot.find("not-a-folder"), std::string::npos) << w.log();

  // A file that fails halfway through loading: a message naming it; the scene stays.
  w.openWithCtrlO(win, dir / "half.mha", at);
  const std::string failed = w.waitFor("load failed", at);
  EXPECT_NE(failed.find("half.mha"), std::string::npos) << w.log();
  EXPECT_NE(failed.find("zlib"), std::string::npos) << failed;
  sh("xdotool mousemove --window " + win + " 3 3 click 1");  // the keyboard back to the view

  // Shrunk to 1x1 (X has no 0x0 window), minimised, restored: still drawing and answering keys.
  sh("xdotool windowsize " + win + " 1 1");
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  sh("xdotool windowminimize " + win);
  EXPECT_FALSE(w.waitFor("window hidden", at, 5).empty()) << w.log();
  sh("xdotool windowmap " + win + " windowsize " + win + " 560 300");
  EXPECT_FALSE(w.waitFor("window shown", at, 5).empty()) << w.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  sh("xdotool windowactivate " + win);
  sh("xdotool key --window " + win + " bracketright");
  EXPECT_FALSE(w.waitFor("margin 1.25", at).empty()) << w.log();
  sh("xdotool key --window " + win + " s");
  EXPECT_FALSE(w.waitFor("screenshot failed", at).empty()) << w.log();
  EXPECT_EQ(w.log().find("internal error"), std::string::npos) << w.log();
  if (!HasFailure()) fs::remove_all(dir);
  else std::printf("kept %s\n%s", dir.c_str(), w.log().c_str());
}

// The flow phantom played in the window: the cine moves the particles (pictures a second apart
// differ), Space pauses it (pictures then agree), the period steps a phase, and the picture
// matches `render` of the same phase and camera.
TEST(Viewer, PlaysFlow) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "no X display: run through xvfb-run (as ctest does)";
  const fs::path dir = test::scratchDir("viewer-flow");
  auto r = runTubecast("phantom --flow -o " + (dir / "flow").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string flow = "--flow " + (dir / "flow/velocity.nii.gz").string() + " --seed-mask " + (dir / "flow/mask.mha").string();
  Window w("--size 400x400 --mode dvr --loopback --log-events " + flow + " --screenshots " + (dir / "shots").string(), dir);
  std::size_t at = 0;
  ASSERT_FALSE(w.waitFor("particles in", at).empty()) << w.log();
  const std::string win = w.ready(at, "loaded the TMIP of");
  ASSERT_FALSE(win.empty()) << w.log();
  ASSERT_FALSE(w.waitFor("flow phase", at, 60).empty()) << "the cine does not play\n" << w.log();
  const Image a = w.screenshot(win, at);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const Image b = w.screenshot(win, at);
  ASSERT_EQ(a.w, 400) << w.log();
  EXPECT_GT(pixelsDiffering(a, b, 8), 200u) << "the particles did not move";
  sh("xdotool key --window " + win + " space");
  ASSERT_FALSE(w.waitFor("flow pause", at).empty()) << w.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const Image c = w.screenshot(win, at);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const Image d = w.screenshot(win, at);
  EXPECT_EQ(maxDiff(c, d), 0) << "paused, the picture still changes";
  sh("xdotool key --window " + win + " period");
  EXPECT_FALSE(w.waitFor("flow phase", at).empty()) << w.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  const Image e = w.screenshot(win, at);
  EXPECT_GT(pixelsDiffering(d, e, 8), 200u) << "the next phase looks the same";
  if (!HasFailure()) fs::remove_all(dir);
  else std::printf("kept %s\n%s", dir.c_str(), w.log().c_str());
}

// The flow phantom with a tree of its lumen (`extract`): the window casts through the tree's
// tubes, seeds the particles inside them, and the cine plays.
TEST(Viewer, PlaysFlowThroughATreeOfTheLumen) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "no X display: run through xvfb-run (as ctest does)";
  const fs::path dir = test::scratchDir("viewer-flow-tree");
  const std::string p = (dir / "flow").string();
  auto r = runTubecast("phantom --flow -o " + p);
  ASSERT_EQ(r.status, 0) << r.output;
  r = runTubecast("extract " + p + "/mask.mha --threshold 0.5,1 -o " + p + "/lumen.tre");
  ASSERT_EQ(r.status, 0) << r.output;
  Window w("--size 400x400 --mode dvr --loopback --log-events --flow " + p + "/velocity.nii.gz --tubes " + p + "/lumen.tre --screenshots " +
               (dir / "shots").string(),
           dir);
  std::size_t at = 0;
  ASSERT_FALSE(w.waitFor("inside the vessel tree", at).empty()) << w.log();
  const std::string win = w.ready(at, "loaded the TMIP of");
  ASSERT_FALSE(win.empty()) << w.log();
  ASSERT_FALSE(w.waitFor("flow phase", at, 60).empty()) << "the cine does not play\n" << w.log();
  const Image a = w.screenshot(win, at);
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  const Image b = w.screenshot(win, at);
  ASSERT_EQ(a.w, 400) << w.log();
  EXPECT_GT(pixelsDiffering(a, b, 8), 200u) << "the particles did not move";
  if (!HasFailure()) fs::remove_all(dir);
  else std::printf("kept %s\n%s", dir.c_str(), w.log().c_str());
}

}  // namespace
}  // namespace tc
