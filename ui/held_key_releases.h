#pragma once
// ImGui 1.86 (Debian's) sees a key through a held-down flag that it samples once a frame, so a
// key pressed and released between two frames is never seen: a quick Enter in a text field
// during a slow frame (or xdotool's) is lost, and the field keeps the keyboard. This holds back a
// release that comes before any frame has seen its press, and hands it over at the next frame.
#include <vector>

namespace tc {

class HeldKeyReleases {
 public:
  struct Release {
    int key, scancode, mods;
  };
  void pressed(int key);
  // True when the release must wait for the next frame (it is then kept here).
  bool hold(const Release& r);
  // Called once a frame has been drawn: the releases held back, to pass on now.
  std::vector<Release> frameDrawn();

 private:
  std::vector<int> unseenPresses_;  // pressed since the last frame was drawn
  std::vector<Release> held_;
};

}  // namespace tc
