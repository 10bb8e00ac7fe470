#pragma once
// The display pass on the CPU (the fallback of the GLSL pass in shaders/display.frag, which
// it matches within one grey level): window/level to 8 bits, an optional depth cue, the
// highlight of a selected vessel, and background where no ray was cast.
#include <cstdint>
#include <vector>

#include "renderer/frame.h"
#include "renderer/tile_pool.h"

namespace tc {

struct DisplayOptions {
  double window = 1.0, level = 0.5;  // in the Frame's value units
  bool depthCue = false;             // colour by depth of the maximum: near warm, far cool
  double depthNearMm = 0.0, depthFarMm = 1.0;
  int highlightVesselId = -1;        // tinted; -1 none
  float background[3] = {0.0f, 0.0f, 0.0f};  // 0..1
};

// The colour of one pixel, 0..1 (shared by the CPU pass and documented for the shader).
// `rgba` (premultiplied) is the pixel's composited colour in a colour frame, null otherwise: it
// is shown over the background instead of the window/level grey. `line` (RGB and coverage) is
// a flow line behind the pixel's samples, null if none: they cover it by their opacity (a colour
// frame's alpha, else the grey, bright tissue hiding it); `lineInFront` draws it on top.
void displayPixel(float value, float depthMm, int vesselId, const DisplayOptions& o, float rgb[3], const float* rgba = nullptr,
                  const float* line = nullptr, bool lineInFront = false);

// RGB, 3 bytes per pixel, row-major from the top; rows in parallel on `pool` when given (the
// same bytes).
std::vector<std::uint8_t> displayFrame(const Frame& frame, const DisplayOptions& options, TilePool* pool = nullptr);
// The same into `rgb`, resized to fit: a caller that keeps it from frame to frame allocates and
// clears no memory (a fresh 1920x1080 buffer is 6 MB of pages to fault in).
void displayFrameInto(const Frame& frame, const DisplayOptions& options, std::vector<std::uint8_t>& rgb, TilePool* pool = nullptr);

}  // namespace tc
