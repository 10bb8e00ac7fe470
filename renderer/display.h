#pragma once
// The display pass on the CPU: window/level to 8-bit grey, an optional depth cue, background
// where no ray was cast. (The GLSL version of this pass is in shaders/.)
#include <cstdint>
#include <vector>

#include "frame.h"

namespace tc {

struct DisplayOptions {
  double window = 1.0, level = 0.5;  // in the Frame's value units
  bool depthCue = false;             // colour by depth of the maximum: near warm, far cool
  double depthNearMm = 0.0, depthFarMm = 1.0;
  std::uint8_t background[3] = {0, 0, 0};
};

// RGB, 3 bytes per pixel, row-major from the top.
std::vector<std::uint8_t> displayFrame(const Frame& frame, const DisplayOptions& options);

}  // namespace tc
