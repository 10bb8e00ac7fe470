#pragma once
// Flow lines drawn for one camera: per pixel the nearest line's colour (RGB 0..1) and its depth
// in mm along the pixel's ray, the Frame's depth convention (infinity where no line). The casts
// read the depth as each ray's end, so that the volume in front of a line is composited over it.
#include <limits>
#include <vector>

namespace tc {

struct LineImage {
  int width = 0, height = 0;
  std::vector<float> depthMm;
  std::vector<float> rgb;

  void reset(int w, int h) {
    width = w;
    height = h;
    depthMm.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), std::numeric_limits<float>::infinity());
    rgb.assign(3 * depthMm.size(), 0.0f);
  }
  bool covered(std::size_t i) const { return depthMm[i] < std::numeric_limits<float>::infinity(); }
};

}  // namespace tc
