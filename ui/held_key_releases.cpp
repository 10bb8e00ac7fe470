#include "held_key_releases.h"

#include <algorithm>

namespace tc {

void HeldKeyReleases::pressed(int key) {
  // Pressed again before its held release went out: the key is down, so that release is void.
  std::erase_if(held_, [key](const Release& r) { return r.key == key; });
  unseenPresses_.push_back(key);
}

bool HeldKeyReleases::hold(const Release& r) {
  if (std::find(unseenPresses_.begin(), unseenPresses_.end(), r.key) == unseenPresses_.end()) return false;
  held_.push_back(r);
  return true;
}

std::vector<HeldKeyReleases::Release> HeldKeyReleases::frameDrawn() {
  unseenPresses_.clear();
  std::vector<Release> out;
  out.swap(held_);
  return out;
}

}  // namespace tc
