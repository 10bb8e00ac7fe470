#pragma once
// Drawing screen segments into one tile: each segment is a band of constant width with round
// ends; a pixel within it takes the segment's point under its centre (perspective-correct view
// depth), nearest first, ties to the segment drawn first. While a tile's segments are drawn, each
// pixel keeps only its depth, the segment and the screen parameter; its colour is found once when
// the tile is done. Eight pixels at a time where the CPU has AVX (of one row, or of two rows
// where the segment's box is under four pixels wide); the scalar path makes the same choices to
// the bit.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/camera.h"
#include "renderer/lines/line_colour.h"
#include "renderer/lines/line_image.h"
#include "renderer/tile_pool.h"

namespace tc {

// A segment on the screen, in float: ends in pixels, their view depths, and the value each end
// is coloured by (LineColouring). 32 bytes, aligned: a tile reads its segments scattered over
// the projection's chunks, each within one cache line.
struct alignas(32) ScreenSegment {
  glm::vec2 a, b;
  float za, zb;
  float colourA, colourB;
};
static_assert(sizeof(ScreenSegment) == 32);

// floor, inline (std::floor is a library call without SSE4.1), and within int's range (an end
// just in front of the near plane may lie far off the image).
inline int floorPixel(float v) {
  v = std::clamp(v, -1e9f, 1e9f);
  const int i = static_cast<int>(v);
  return i - (v < static_cast<float>(i));
}

// The pixels (inclusive) whose centres a segment's band of half width `half` may cover, within
// the image [0, width) x [0, height); empty where x0 > x1 or y0 > y1.
struct PixelBox {
  int x0, y0, x1, y1;
  bool empty() const { return x0 > x1 || y0 > y1; }
};
inline PixelBox pixelBox(const ScreenSegment& s, float half, int width, int height) {
  return {std::max(0, floorPixel(std::min(s.a.x, s.b.x) - half)), std::max(0, floorPixel(std::min(s.a.y, s.b.y) - half)),
          std::min(width - 1, floorPixel(std::max(s.a.x, s.b.x) + half)), std::min(height - 1, floorPixel(std::max(s.a.y, s.b.y) + half))};
}

class SegmentTile {
 public:
  // The band's half width in pixels, whether the camera is orthographic, and the colours; then
  // a tile at a time: begin, draw its segments, resolve.
  void setStyle(float halfWidthPx, bool parallel, const LineColouring& colouring = {}) {
    half2_ = halfWidthPx * halfWidthPx;
    half_ = halfWidthPx;
    parallel_ = parallel;
    colouring_ = colouring;
  }
  void begin(const Tile& tile);
  // Draws s (its index in the caller's list: `id`); returns the pixels it won.
  std::uint64_t draw(const ScreenSegment& s, std::uint32_t id);
  // The colours and depths (distances along each pixel's ray) of the covered pixels into `out`;
  // segments[id] is the segment drawn with that id.
  void resolve(const ScreenSegment* const* segments, const RayGenerator& rays, LineImage& out) const;

  // Whether the eight-wide kernel runs (where the CPU has it; the scalar one otherwise).
  static bool haveEightWide();
  void setEightWide(bool on) { eightWide_ = on && haveEightWide(); }

 private:
  // The rows of a segment's box in the tile, and in each the pixels whose centres its band can
  // cover, conservatively: the band with its round ends lies within the infinite band about its
  // line, which crosses a row over an interval.
  struct Rows {
    int x0, x1, y0, y1;
    float invLen2 = 0;  // 1 / the segment's squared length on the screen (0 for a dot)
    bool whole = true;  // every pixel of the box's rows (a segment along the rows)
    float slope = 0, reach = 0;  // the line's x per row, and its half extent along a row
    bool span(const ScreenSegment& s, int y, int& lo, int& hi) const;
  };
  Rows rowsOf(const ScreenSegment& s) const;
  std::uint64_t drawScalar(const ScreenSegment& s, std::uint32_t id, const Rows& rows);
  std::uint64_t drawX8(const ScreenSegment& s, std::uint32_t id, const Rows& rows);
  std::size_t at(int x, int y) const {
    return static_cast<std::size_t>(y - tile_.y0) * static_cast<std::size_t>(stride_) + static_cast<std::size_t>(x - tile_.x0);
  }

  float half_ = 1, half2_ = 1;
  bool parallel_ = false;
  LineColouring colouring_;
  bool eightWide_ = haveEightWide();
  Tile tile_{0, 0, 0, 0};
  int stride_ = 0;  // a row's pixels, padded to a multiple of 8 and 8 more (whole loads past its end)
  std::vector<float> z_, u_;
  std::vector<std::uint32_t> id_;
};

}  // namespace tc
