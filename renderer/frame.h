#pragma once
// What a cast produces per pixel, row-major from the top-left: the chosen sample's value (stored
// units of the volume; NaN where no ray was cast) and depth (mm from the eye along the ray; NaN
// if none), and the vessel and point ids (-1 where none). MIP and CVP choose the maximum they
// keep; compositing modes (DVR, MIDA, peeling) choose the sample that contributed most, and
// also fill `rgba`: premultiplied colour and opacity, 4 floats per pixel (empty otherwise).
// `lines` (empty if none) holds flow lines the rays ended at: RGB and coverage, 4 floats per
// pixel; the display shows what the rays sampled over them (or, `linesInFront`, them on top).
#include <cstdint>
#include <vector>

#include "renderer/clean_tiles.h"

namespace tc {

struct Frame {
  int width = 0, height = 0;
  std::vector<float> value;
  std::vector<float> depthMm;
  std::vector<std::int32_t> vesselId;
  std::vector<std::int32_t> pointId;
  std::vector<float> rgba;
  std::vector<float> lines;
  bool linesInFront = false;
  // The tiles the last selective cast left all background (CastPass keeps it; resize and the
  // block casts, which write every pixel, forget it).
  CleanTiles backgroundTiles;

  void resize(int w, int h);
  void setColour(bool on);  // allocates (zeroed) or frees rgba
  bool hasColour() const { return !rgba.empty(); }
  bool hasLines() const { return !lines.empty(); }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); }
};

// A cache line each: the cast passes keep one per thread and count every ray, and two threads'
// counters on one line made every count a cache-line transfer between cores.
struct alignas(64) CastStats {
  std::uint64_t raysCast = 0;
  std::uint64_t samples = 0;
  double castMs = 0.0;
};

// The sum of per-thread counts, with the pass's wall time.
inline CastStats totalOf(const std::vector<CastStats>& perThread, double castMs) {
  CastStats total;
  for (const CastStats& s : perThread) {
    total.raysCast += s.raysCast;
    total.samples += s.samples;
  }
  total.castMs = castMs;
  return total;
}

}  // namespace tc
