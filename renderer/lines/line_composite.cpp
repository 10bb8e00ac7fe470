#include "renderer/lines/line_composite.h"

#include <algorithm>
#include <cmath>

namespace tc {

namespace {

// How much of what lies behind a pixel's samples they hide, 0..1.
float opacityOf(const Frame& f, std::size_t i, const DisplayOptions& d) {
  if (f.hasColour()) return std::clamp(f.rgba[4 * i + 3], 0.0f, 1.0f);
  if (std::isnan(f.value[i])) return 0.0f;
  const double lo = d.level - 0.5 * d.window;
  return static_cast<float>(std::clamp((f.value[i] - lo) / std::max(d.window, 1e-12), 0.0, 1.0));
}

}  // namespace

void compositeLines(std::vector<std::uint8_t>& rgb, const Frame& frame, const DisplayOptions& d, const LineImage& lines, bool inFront) {
  const std::size_t n = std::min(lines.depthMm.size(), rgb.size() / 3);
  for (std::size_t i = 0; i < n; ++i) {
    if (!lines.covered(i)) continue;
    // A ray the line ended before any sample shows the line alone (not the slate of a vessel
    // without data).
    const bool nothing = !frame.hasColour() && std::isnan(frame.value[i]);
    const float a = inFront || nothing ? 0.0f : opacityOf(frame, i, d);
    for (int k = 0; k < 3; ++k) {
      const std::size_t c = 3 * i + static_cast<std::size_t>(k);
      const float shown = static_cast<float>(rgb[c]) / 255.0f, behind = lines.rgb[c] - d.background[k];
      const float out = inFront || nothing ? lines.rgb[c] : shown + (1.0f - a) * behind;
      rgb[c] = static_cast<std::uint8_t>(255.0f * std::clamp(out, 0.0f, 1.0f) + 0.5f);
    }
  }
}

}  // namespace tc
