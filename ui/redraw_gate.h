#pragma once
// Whether the window needs drawing. Under a software OpenGL (llvmpipe under Xvfb, or a laptop
// without a driver) each redraw of a large window takes tens of milliseconds of the cores the
// renderer works on, and an idle window that drew ten times a second used half a core (at a 1920x1080 image area). So the
// window is drawn only when something may have changed: an input or window event, a finished
// frame, or work in progress. After each change a few more frames are drawn, as ImGui settles
// hovers, popups and focus over a frame or two.
#include <algorithm>
#include <atomic>

namespace tc {

class RedrawGate {
 public:
  static constexpr int kSettleFrames = 3;
  // Something happened (any thread): an event, or a frame the worker finished.
  void wake() { ++wakes_; }
  // Asked once per pass of the loop: false when the pass can skip drawing. `busy`: work was
  // pending before the loop waited (a render, a load, a playing cine); `typing`: a text field
  // has the keyboard (its cursor blinks).
  bool shouldDraw(bool busy, bool typing) {
    const unsigned wakes = wakes_.load();
    if (wakes != seen_) settle_ = kSettleFrames;
    seen_ = wakes;
    if (!busy && !typing && settle_ <= 0) return false;
    settle_ = std::max(0, settle_ - 1);
    return true;
  }

 private:
  std::atomic<unsigned> wakes_{0};
  unsigned seen_ = 0;
  int settle_ = kSettleFrames;
};

}  // namespace tc
