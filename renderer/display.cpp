#include "renderer/display.h"

#include <algorithm>
#include <cmath>

namespace tc {

// Keep in step with shaders/display.frag.
namespace {

// The line behind the pixel, seen through its samples' opacity `a`.
void overLine(const float* line, float a, const float* background, float rgb[3]) {
  for (int k = 0; k < 3; ++k) rgb[k] += (1.0f - a) * (line[k] - background[k]);
}

}  // namespace

void displayPixel(float value, float depthMm, int vesselId, const DisplayOptions& o, float rgb[3], const float* rgba, const float* line,
                  bool lineInFront) {
  const bool lined = line && line[3] > 0.0f;
  if (lined && (lineInFront || (!rgba && std::isnan(value)))) {  // on top, or nothing sampled in front of it
    std::copy(line, line + 3, rgb);
    return;
  }
  if (vesselId < 0 && std::isnan(value) && !(rgba && rgba[3] > 0.0f)) {
    std::copy(o.background, o.background + 3, rgb);
    if (lined) overLine(line, 0.0f, o.background, rgb);
    return;
  }
  float alpha = 1.0f;  // how much of a line behind the samples they hide
  if (rgba) {
    for (int k = 0; k < 3; ++k) rgb[k] = rgba[k] + (1.0f - rgba[3]) * o.background[k];
    alpha = rgba[3];
  } else if (std::isnan(value)) {
    // A vessel with no image data under it (outside the volume): a dim slate, so it can still
    // be seen and picked.
    rgb[0] = 0.16f;
    rgb[1] = 0.18f;
    rgb[2] = 0.24f;
  } else {
    const float lo = static_cast<float>(o.level - 0.5 * o.window);
    const float g = std::clamp((value - lo) / static_cast<float>(std::max(o.window, 1e-12)), 0.0f, 1.0f);
    rgb[0] = rgb[1] = rgb[2] = g;
    alpha = g;
    if (o.depthCue && !std::isnan(depthMm)) {
      // Near is warm (orange), far is cool (blue), modulating the grey value.
      const float d = std::clamp(static_cast<float>((depthMm - o.depthNearMm) / std::max(o.depthFarMm - o.depthNearMm, 1e-9)), 0.0f, 1.0f);
      rgb[0] = g * (1.0f - 0.7f * d);
      rgb[1] = g * (0.75f - 0.15f * d);
      rgb[2] = g * (0.35f + 0.65f * d);
    }
  }
  if (lined) overLine(line, alpha, o.background, rgb);
  if (o.highlightVesselId >= 0 && vesselId == o.highlightVesselId) {
    // Selected vessel: blend towards yellow, keeping its shading visible.
    rgb[0] = 0.5f * rgb[0] + 0.5f;
    rgb[1] = 0.5f * rgb[1] + 0.45f;
    rgb[2] = 0.5f * rgb[2];
  }
}

namespace {

// Round half up by hand (the same as std::lround on [0, 255], without a libm call per channel).
std::uint8_t toByte(float c) { return static_cast<std::uint8_t>(255.0f * std::clamp(c, 0.0f, 1.0f) + 0.5f); }

// The pixels [x0, x1) of row y.
void displayPixels(const Frame& f, const DisplayOptions& o, int y, int x0, int x1, const std::uint8_t (&background)[3], std::uint8_t* rgb) {
  const bool colour = f.hasColour(), lines = f.hasLines();
  const std::size_t begin = f.index(x0, y), end = begin + static_cast<std::size_t>(x1 - x0);
  for (std::size_t i = begin; i < end; ++i) {
    std::uint8_t* out = rgb + 3 * i;
    // Most of a full-window frame: nothing sampled, no line, where displayPixel's background
    // branch gives the background (the same test, kept here without its pointers: a helper
    // shared by both measured 10 % slower at 1920x1080).
    if (f.vesselId[i] < 0 && std::isnan(f.value[i]) && !(colour && f.rgba[4 * i + 3] > 0.0f) && !(lines && f.lines[4 * i + 3] > 0.0f)) {
      out[0] = background[0], out[1] = background[1], out[2] = background[2];
      continue;
    }
    float c[3] = {0.0f, 0.0f, 0.0f};
    displayPixel(f.value[i], f.depthMm[i], f.vesselId[i], o, c, colour ? &f.rgba[4 * i] : nullptr, lines ? &f.lines[4 * i] : nullptr, f.linesInFront);
    for (int k = 0; k < 3; ++k) out[k] = toByte(c[k]);
  }
}

// Rows [y0, y1). A tile that the cast left all background (and no line crosses) is filled
// without reading the frame: most of a full-window frame.
void displayRows(const Frame& f, const DisplayOptions& o, int y0, int y1, std::uint8_t* rgb) {
  const std::uint8_t background[3] = {toByte(o.background[0]), toByte(o.background[1]), toByte(o.background[2])};
  const int ts = f.backgroundTiles.tileSize();
  const bool knowsTiles = !f.hasLines() && f.backgroundTiles.holdsFor(f.width, f.height, ts);
  for (int y = y0; y < y1; ++y) {
    if (!knowsTiles) {
      displayPixels(f, o, y, 0, f.width, background, rgb);
      continue;
    }
    for (int x0 = 0; x0 < f.width; x0 += ts) {
      const int x1 = std::min(f.width, x0 + ts);
      if (!f.backgroundTiles.clean(Tile{x0, y / ts * ts, x1, y / ts * ts + 1})) {
        displayPixels(f, o, y, x0, x1, background, rgb);
        continue;
      }
      std::uint8_t* out = rgb + 3 * f.index(x0, y);
      for (int x = x0; x < x1; ++x, out += 3) out[0] = background[0], out[1] = background[1], out[2] = background[2];
    }
  }
}

}  // namespace

void displayFrameInto(const Frame& f, const DisplayOptions& o, std::vector<std::uint8_t>& rgb, TilePool* pool) {
  rgb.resize(static_cast<std::size_t>(f.width) * static_cast<std::size_t>(f.height) * 3);
  constexpr int kRows = 16;  // per task: pixels are independent, so any split gives the same bytes
  if (!pool) {
    displayRows(f, o, 0, f.height, rgb.data());
    return;
  }
  pool->run((f.height + kRows - 1) / kRows, [&](int chunk, int) { displayRows(f, o, chunk * kRows, std::min(f.height, (chunk + 1) * kRows), rgb.data()); });
}

std::vector<std::uint8_t> displayFrame(const Frame& f, const DisplayOptions& o, TilePool* pool) {
  std::vector<std::uint8_t> rgb;
  displayFrameInto(f, o, rgb, pool);
  return rgb;
}

}  // namespace tc
