#include "renderer/frame.h"

#include <limits>

namespace tc {

void Frame::resize(int w, int h) {
  width = w;
  height = h;
  const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  value.assign(n, std::numeric_limits<float>::quiet_NaN());
  depthMm.assign(n, std::numeric_limits<float>::quiet_NaN());
  vesselId.assign(n, -1);
  pointId.assign(n, -1);
  if (!rgba.empty()) rgba.assign(4 * n, 0.0f);
  backgroundTiles.forget();
}

void Frame::setColour(bool on) {
  const auto n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (on) {
    if (rgba.size() != 4 * n) rgba.assign(4 * n, 0.0f);
  } else {
    std::vector<float>().swap(rgba);
  }
}

}  // namespace tc
