#pragma once
// The window under test: the viewer as a child process whose event log is polled, xdotool
// driving it, openbox managing it, and the pictures it writes read back.
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "run_tubecast.h"
#include "test_paths.h"

namespace tc::test {

namespace fs = std::filesystem;

struct Image {
  int w = 0, h = 0, channels = 0;
  std::vector<std::uint8_t> rgb;
  std::vector<std::int32_t> ids;
};

// The image's first `channels` channels as `T` (RGB as UINT8, or the id buffer as INT32).
template <typename T>
bool readInto(const fs::path& p, int channels, OIIO::TypeDesc type, Image& im, std::vector<T>& pixels) {
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) return false;
  im.w = in->spec().width;
  im.h = in->spec().height;
  pixels.resize(static_cast<std::size_t>(im.w) * im.h * channels);
  return in->read_image(0, 0, 0, channels, type, pixels.data());
}

inline Image readPng(const fs::path& p) {
  Image im;
  im.channels = 3;
  readInto(p, 3, OIIO::TypeDesc::UINT8, im, im.rgb);
  return im;
}

inline Image readIds(const fs::path& p) {
  Image im;
  readInto(p, 1, OIIO::TypeDesc::INT32, im, im.ids);
  return im;
}

inline int maxDiff(const Image& a, const Image& b) {
  if (a.rgb.size() != b.rgb.size() || a.rgb.empty()) return 999;
  int worst = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) worst = std::max(worst, std::abs(int(a.rgb[i]) - int(b.rgb[i])));
  return worst;
}

inline std::size_t pixelsDiffering(const Image& a, const Image& b, int tolerance) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < a.rgb.size() && i + 2 < b.rgb.size(); i += 3)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c])) > tolerance) {
        ++n;
        break;
      }
  return n;
}

// A pixel deep inside the vessel covering most of the image: its (2 margin + 1)^2 neighbourhood
// has that one id; id -1 when there is none.
struct VesselPixel {
  int x = -1, y = -1, id = -1;
};
inline VesselPixel deepVesselPixel(const Image& ids, int margin) {
  VesselPixel best;
  int bestCount = 0;
  std::map<int, int> count;
  for (int id : ids.ids) ++count[id];
  const auto at = [&](int x, int y) { return ids.ids[static_cast<std::size_t>(y) * static_cast<std::size_t>(ids.w) + static_cast<std::size_t>(x)]; };
  for (int y = margin; y < ids.h - margin; ++y)
    for (int x = margin; x < ids.w - margin; ++x) {
      const int id = at(x, y);
      if (id < 0 || count[id] <= bestCount) continue;
      bool uniform = true;
      for (int dy = -margin; dy <= margin && uniform; ++dy)
        for (int dx = -margin; dx <= margin && uniform; ++dx) uniform = at(x + dx, y + dy) == id;
      if (uniform) best = {x, y, id}, bestCount = count[id];
    }
  return best;
}

inline std::string sh(const std::string& cmd) {
  std::string out;
  std::FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  pclose(p);
  return out;
}

// Ctrl+O, the path typed into the open dialog, Return. (xdotool --window sends synthetic
// events: the modifier is pressed as its own key.)

// The viewer as a child process, its stdout in a file we poll.
class Window {
 public:
  Window(const std::string& args, const fs::path& dir) : log_(dir / "events.log") {
    const std::string cmd = std::string("exec ") + TUBECAST_BINARY + " " + args + " > '" + log_.string() + "' 2>&1";
    pid_ = fork();
    if (pid_ == 0) {
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~Window() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  std::string log() const {
    std::ifstream in(log_);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  // Waits until the log holds `text` (after `from` bytes); returns its line.
  std::string waitFor(const std::string& text, std::size_t& from, double seconds = 20) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      const std::string s = log();
      const auto at = s.find(text, from);
      if (at != std::string::npos) {
        const auto eol = s.find('\n', at);
        const auto bol = s.rfind('\n', at);
        from = eol == std::string::npos ? s.size() : eol + 1;
        return s.substr(bol == std::string::npos ? 0 : bol + 1, (eol == std::string::npos ? s.size() : eol) - (bol == std::string::npos ? 0 : bol + 1));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return {};
  }
  // Waits for the built-in phantom (or what `loaded` names) to load and the window to appear;
  // its X id, or empty.
  std::string ready(std::size_t& at, const std::string& loaded = "loaded built-in phantom") {
    if (waitFor(loaded, at).empty()) return {};
    const std::string win = id();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    return win;
  }
  // Presses S and reads the screenshot the log names (empty if none came).
  Image screenshot(const std::string& win, std::size_t& at) {
    sh("xdotool key --window " + win + " s");
    const std::string line = waitFor("screenshot ", at);
    return line.empty() ? Image{} : readPng(line.substr(line.find(' ') + 1));
  }
  // Ctrl+O focuses the volume field (awaited in the log, not guessed with a sleep); then types
  // `file` (unless empty) and presses Return.
  void openWithCtrlO(const std::string& win, const fs::path& file, std::size_t& at) {
    sh("xdotool keydown --window " + win + " ctrl key --window " + win + " o keyup --window " + win + " ctrl");
    if (waitFor("open field focused", at).empty()) return;  // logged once the field has the keyboard
    if (!file.empty()) sh("xdotool type --window " + win + " '" + file.string() + "'");
    sh("xdotool key --window " + win + " Return");
  }
  // The viewer's resident memory (kB), or -1 once it has exited.
  long residentKb() {
    if (pid_ <= 0) return -1;
    if (waitpid(pid_, nullptr, WNOHANG) != 0) {
      pid_ = -1;
      return -1;
    }
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    for (std::string line; std::getline(in, line);)
      if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return -1;
  }
  std::string id() {
    for (int i = 0; i < 100; ++i) {
      const std::string out = sh("xdotool search --name '^tubecast' | head -1");
      if (!out.empty() && std::isdigit(static_cast<unsigned char>(out[0]))) return out.substr(0, out.find('\n'));
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return {};
  }

 private:
  fs::path log_;
  pid_t pid_ = -1;
};

// A window manager (openbox) for the session, as on a desktop: minimising means what it means
// (without one, Xvfb ignores the request), and the window manager may take keys and clicks
// (Alt+drag) before the viewer sees them.
class WindowManager {
 public:
  WindowManager() {
    pid_ = fork();
    if (pid_ == 0) {
      execlp("sh", "sh", "-c", "exec openbox >/dev/null 2>&1", static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
  }
  ~WindowManager() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool running() const {
    int status = 0;
    return pid_ > 0 && waitpid(pid_, &status, WNOHANG) == 0;
  }

 private:
  pid_t pid_ = -1;
};

}  // namespace tc::test
