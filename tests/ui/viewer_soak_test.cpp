// Random input for a while (keys, drags, clicks, wheel, right-click menus, resizes, opens of
// good and bad files): the window must not crash, and its resident memory must stay flat after
// the warm-up (the first minute, or half of a shorter run). ctest runs it for 90 s; TUBECAST_SOAK_SECONDS sets another length
// (scripts/soak runs ten minutes) and TUBECAST_SOAK_SEED another input sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <random>
#include <thread>

#include "test_paths.h"
#include "window_harness.h"

namespace tc {
namespace {

namespace fs = std::filesystem;
using namespace test;

double envNumber(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atof(v) : fallback;
}

// One random user action on window `win`; `files` are opened by Ctrl+O.
class RandomUser {
 public:
  RandomUser(Window& w, std::string win, std::vector<fs::path> files, unsigned seed) : w_(w), win_(std::move(win)), files_(std::move(files)), rng_(seed) {}

  // Meets once what a long run meets eventually (the largest window; every mode, with and
  // without loopback, the vessel views and the side-by-side view, on the scene with a tree and on
  // a volume alone; each file), so that the warm-up holds every buffer size.
  void tour() {
    x("windowsize " + win_ + " 999 849 sleep 1");
    everyMode();
    for (const fs::path& f : files_) {
      std::size_t from = w_.log().size();
      w_.openWithCtrlO(win_, f, from);
      x("sleep 0.5 mousemove --window " + win_ + " 3 3 click 1");
      if (f == files_.front()) everyMode();
    }
    x("windowsize " + win_ + " 760 500");
  }

  // The same state every time: the built-in phantom opened afresh (the volume field cleared),
  // the selective view at the starting size, after a second's rest; false if it did not load.
  bool checkpoint() {
    bool loaded = false;
    for (int attempt = 0; attempt < 5 && !loaded; ++attempt) {  // a load in flight refuses another
      x("key --window " + win_ + " Escape mousemove --window " + win_ + " 3 3 click 1 sleep 1");
      std::size_t from = w_.log().size();
      x("keydown --window " + win_ + " ctrl key --window " + win_ + " o keyup --window " + win_ + " ctrl");
      if (w_.waitFor("open field focused", from, 10).empty()) continue;
      // Both fields cleared (random keys may have typed into the tubes field too).
      // Each selected whole with Ctrl+A first: the volume field selects its text when it takes
      // focus, but not when it already had it.
      // A pause after each key: the window reads keys once a frame, and a busy frame (the machine
      // shared) can merge Ctrl's press, A and Ctrl's release into one.
      const std::string clear = " keydown --window " + win_ + " ctrl sleep 0.3 key --window " + win_ + " a sleep 0.3 keyup --window " + win_ +
                                " ctrl sleep 0.3 key --window " + win_ + " BackSpace sleep 0.3";
      x("sleep 0.15" + clear + " key --window " + win_ + " Tab sleep 0.15" + clear + " key --window " + win_ + " Return");
      loaded = !w_.waitFor("loaded built-in phantom", from, 30).empty();
    }
    if (!loaded) return false;
    x("mousemove --window " + win_ + " 3 3 click 1 windowsize " + win_ + " 760 500 key --window " + win_ + " 1 key --window " + win_ +
      " Escape sleep 1");
    width_ = 760;
    height_ = 500;
    return true;
  }

  void act() {
    const int kind = pick(100);
    if (kind < 40) key();
    else if (kind < 55) drag(1);
    else if (kind < 60) drag(3);
    else if (kind < 72) click("");
    else if (kind < 77) click("ctrl");
    else if (kind < 82) rightClickMenu();
    else if (kind < 88) wheel();
    else if (kind < 93) resize();
    else open();
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  std::string at() { return " " + std::to_string(pick(width_)) + " " + std::to_string(pick(height_)); }
  void x(const std::string& args) { sh("xdotool " + args); }

  void everyMode() {
    for (int m = 0; m < 5; ++m) x("key --window " + win_ + " m sleep 0.4 key --window " + win_ + " l sleep 0.4 key --window " + win_ + " l");
    x("key --window " + win_ + " v sleep 0.5 key --window " + win_ + " 3 sleep 0.5 key --window " + win_ + " 1 key --window " + win_ + " v");
  }
  void key() {
    static const char* keys[] = {"r", "h", "i", "a", "d", "p", "bracketright", "bracketleft", "m", "l", "v", "1", "2", "3",
                                 "Escape", "F1", "shift+slash", "s", "Left", "Right", "Up", "Down", "plus", "minus"};
    const std::string k = keys[pick(static_cast<int>(std::size(keys)))];
    if (pick(10) == 0) x("keydown --window " + win_ + " ctrl key --window " + win_ + " z keyup --window " + win_ + " ctrl");
    else x("key --window " + win_ + " " + k);
  }
  void drag(int button) {
    std::string moves;
    for (int i = 0; i < 4; ++i) moves += " mousemove --window " + win_ + at() + " sleep 0.03";
    x("mousemove --window " + win_ + at() + " mousedown " + std::to_string(button) + moves + " mouseup " + std::to_string(button));
  }
  void click(const std::string& modifier) {
    if (modifier.empty()) x("mousemove --window " + win_ + at() + " click 1");
    else x("mousemove --window " + win_ + at() + " keydown " + modifier + " click 1 keyup " + modifier);
  }
  void rightClickMenu() {
    x("mousemove --window " + win_ + at() + " click 3 sleep 0.1");
    x(pick(2) ? "mousemove --window " + win_ + at() + " click 1" : "key --window " + win_ + " Escape");
  }
  void wheel() { x("mousemove --window " + win_ + at() + " click --repeat " + std::to_string(1 + pick(4)) + " " + (pick(2) ? "4" : "5")); }
  void resize() {
    width_ = 300 + pick(700);
    height_ = 250 + pick(600);
    x("windowsize " + win_ + " " + std::to_string(width_) + " " + std::to_string(height_));
  }
  void open() {
    std::size_t from = w_.log().size();
    w_.openWithCtrlO(win_, files_[static_cast<std::size_t>(pick(static_cast<int>(files_.size())))], from);
    x("mousemove --window " + win_ + " 3 3 click 1");  // the keyboard back to the view
  }

  Window& w_;
  std::string win_;
  std::vector<fs::path> files_;
  std::mt19937 rng_;
  int width_ = 760, height_ = 500;
};

TEST(Viewer, RandomInputSoak) {
  ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "no X display: run through xvfb-run (as ctest does)";
  const double seconds = envNumber("TUBECAST_SOAK_SECONDS", 90);
  const unsigned seed = static_cast<unsigned>(envNumber("TUBECAST_SOAK_SEED", 20011));
  const fs::path dir = test::scratchDir("viewer-soak");
  ASSERT_EQ(runTubecast("phantom --size 48 -o " + (dir / "ph").string()).status, 0);
  std::ofstream(dir / "bad.mha") << "ObjectType = Image\nNDims = 3\nDimSize = 10 10\n";
  std::ofstream(dir / "bad.tre") << "ObjectType = Scene\nNDims = 3\nNObjects = 1\nObjectType = Tube\nNPoints = 5\nPoints =\n1 2\n";
  // The first is opened without a tree (the tubes field stays empty): the block view of a volume.
  const std::vector<fs::path> files = {dir / "ph" / "phantom.mha", dir / "bad.mha", dir / "bad.tre", dir / "missing.mha"};
  const WindowManager manager;
  ASSERT_TRUE(manager.running()) << "openbox did not start (scripts/install-deps installs it)";
  Window w("--size 400x400 --log-events --screenshots " + (dir / "shots").string(), dir);
  std::size_t at = 0;
  const std::string win = w.ready(at);
  ASSERT_FALSE(win.empty()) << w.log();
  RandomUser user(w, win, files, seed);
  user.tour();

  // Resident memory at checkpoints (every 15 s, the same scene and view each time, at rest):
  // the first after the warm-up, when every scene and buffer size has been met once, against
  // the last.
  const double warm = std::min(60.0, seconds / 2);
  std::vector<long> checkpointsKb;
  long peakKb = 0, actions = 0;
  std::ofstream trace;  // TUBECAST_SOAK_TRACE=FILE: seconds and resident MB after every action
  if (const char* path = std::getenv("TUBECAST_SOAK_TRACE")) trace.open(path);
  const auto start = std::chrono::steady_clock::now();
  double nextCheckpoint = warm;
  for (double t = 0; t < seconds; t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()) {
    user.act();
    ++actions;
    long rss = w.residentKb();
    ASSERT_GT(rss, 0) << "the window exited after " << actions << " actions (seed " << seed << "):\n" << w.log().substr(w.log().size() > 4000 ? w.log().size() - 4000 : 0);
    if (trace) trace << t << ' ' << rss / 1024.0 << '\n';
    peakKb = std::max(peakKb, rss);
    if (t >= nextCheckpoint) {
      ASSERT_TRUE(user.checkpoint()) << "the built-in phantom did not open again:\n" << w.log().substr(w.log().size() > 4000 ? w.log().size() - 4000 : 0);
      rss = w.residentKb();
      ASSERT_GT(rss, 0);
      checkpointsKb.push_back(rss);
      nextCheckpoint = t + 15;
    }
  }
  ASSERT_TRUE(user.checkpoint()) << "the built-in phantom did not open again:\n" << w.log().substr(w.log().size() > 4000 ? w.log().size() - 4000 : 0);
  checkpointsKb.push_back(w.residentKb());
  std::string series;
  for (long kb : checkpointsKb) series += " " + std::to_string(kb / 1024);
  const std::string log = w.log();
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = log.find(what); p != std::string::npos; p = log.find(what, p + 1)) ++n;
    return n;
  };
  std::printf("soak: %ld actions in %.0f s (seed %u): %zu events, %zu loads, %zu failed loads, %zu screenshots, %zu modes; "
              "resident MB at the checkpoints%s; peak %.1f MB\n",
              actions, seconds, seed, count("\n"), count("\nloaded "), count("\nload failed"), count("\nscreenshot "), count("\nmode "),
              series.c_str(), peakKb / 1024.0);
#ifndef TUBECAST_SANITIZED  // AddressSanitizer's quarantine holds freed memory by design
  EXPECT_LE(checkpointsKb.back(), checkpointsKb.front() + checkpointsKb.front() / 10 + 16 * 1024) << "resident memory grew after the warm-up";
#endif
  if (!HasFailure()) fs::remove_all(dir);
  else std::printf("kept %s\n", dir.c_str());
}

}  // namespace
}  // namespace tc
