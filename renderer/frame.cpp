#include "frame.h"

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
}

}  // namespace tc
