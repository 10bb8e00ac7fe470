#include "renderer/lines/line_colour.h"

#include <algorithm>
#include <cmath>

namespace tc {

void speedColour(double f, float rgb[3]) {
  static const float stops[5][3] = {{0.05f, 0.1f, 0.6f}, {0.0f, 0.6f, 1.0f}, {0.2f, 0.9f, 0.4f}, {1.0f, 0.9f, 0.1f}, {0.95f, 0.15f, 0.1f}};
  const double u = std::clamp(std::isnan(f) ? 0.0 : f, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(u));
  const float a = static_cast<float>(u - k);
  for (int c = 0; c < 3; ++c) rgb[c] = stops[k][c] + a * (stops[k + 1][c] - stops[k][c]);
}

void classColour(FlowClass c, float rgb[3]) {
  const float vortex[3] = {0.95f, 0.12f, 0.1f}, laminar[3] = {0.15f, 0.8f, 0.25f};
  std::copy_n(c == FlowClass::Vortex ? vortex : laminar, 3, rgb);
}

}  // namespace tc
