#include "display.h"

#include <algorithm>
#include <cmath>

namespace tc {

std::vector<std::uint8_t> displayFrame(const Frame& f, const DisplayOptions& o) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height) * 3);
  const double lo = o.level - 0.5 * o.window;
  const double inv = 1.0 / std::max(o.window, 1e-12);
  const double depthInv = 1.0 / std::max(o.depthFarMm - o.depthNearMm, 1e-9);
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    std::uint8_t* px = &rgb[3 * i];
    const float v = f.value[i];
    if (std::isnan(v)) {
      std::copy(o.background, o.background + 3, px);
      continue;
    }
    const double g = std::clamp((v - lo) * inv, 0.0, 1.0);
    double c[3] = {g, g, g};
    if (o.depthCue && !std::isnan(f.depthMm[i])) {
      // Near is warm (orange), far is cool (blue), modulating the grey value.
      const double d = std::clamp((f.depthMm[i] - o.depthNearMm) * depthInv, 0.0, 1.0);
      c[0] = g * (1.0 - 0.7 * d);
      c[1] = g * (0.75 - 0.15 * d);
      c[2] = g * (0.35 + 0.65 * d);
    }
    for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(c[k], 0.0, 1.0)));
  }
  return rgb;
}

}  // namespace tc
