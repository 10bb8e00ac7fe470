#pragma once
// Path and stream lines into a LineImage on the CPU: each segment clipped at the near plane,
// projected, and drawn as a band of constant width in pixels; every pixel within it takes the
// segment's point under its centre (perspective-correct), nearest first. Sub-pixel runs of
// points are merged first (LineStyle::simplifyPx). Points are projected on every thread in
// chunks of lines and segments binned into the pool's tiles in line order, so the image is the
// same for any thread count.
#include <cstdint>
#include <limits>

#include "model/flow/flow_lines.h"
#include "renderer/camera.h"
#include "renderer/lines/line_colour.h"
#include "renderer/lines/line_image.h"
#include "renderer/tile_pool.h"

namespace tc {

struct LineStyle {
  double widthPx = 2.0;
  LineColour colour = LineColour::Speed;
  double speedTopMmS = std::numeric_limits<double>::quiet_NaN();  // the colour scale's top; NaN: the lines' 98th percentile
  // Runs of points within this many pixels of their chord (on the screen, and in depth by as
  // many pixels' size in mm), over at most 1.5 pixels, are drawn as one segment; 0: every
  // segment as it is.
  double simplifyPx = 0.25;
};

struct LineStats {
  std::uint64_t segments = 0, pixelsWritten = 0;
  double rasterMs = 0;
};

LineStats rasterizeLines(const FlowLines& lines, const Camera& camera, const LineStyle& style, TilePool& pool, LineImage& out);

}  // namespace tc
