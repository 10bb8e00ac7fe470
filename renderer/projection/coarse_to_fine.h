#pragma once
// Coarse to fine (TubeSettings::coarseToFine): the projection resolves the pixels of even x and
// y exactly (the coarse grid, the same for any tiling), then each pixel between them from the
// grid's pixels on the lines through it (along an even row, down an even column, else both
// diagonals; four pixels a line, at -3, -1, 1 and 3 pixels) where they agree:
//  - all uncovered: the pixel is uncovered;
//  - the same vessels in the same order (every interval, with intervals on), the points of the
//    pixel's grid neighbours within kCoarsePointSpread of each other, and every entry and exit
//    such that interpolating it errs by under kCoarseErrorPx pixel widths at that depth (the
//    error estimated from the lines' second differences): the pixel takes the mean of its grid
//    neighbours' entries and exits, and the point of the one with the nearest entry.
// Elsewhere, and wherever a primitive thinner than kCoarseMinRadiusPx could slip between the
// grid's pixels (its whole bound), the pixel is resolved exactly. Interpolating pays only inside
// thick vessels (on thin ones nearly every pixel is an edge, and both passes cost more than one):
// it is tried only in the blocks of kCoarseBlockPx square that a primitive of at least
// kCoarseThickRadiusPx reaches; every pixel of the other blocks is resolved exactly. The blocks
// are the frame's, so the result is the same for any tiling and thread count.
//
// Against the exact projection (coarse_to_fine_test.cpp, 200 random trees and cameras): 5 in a
// million covered pixels change vessel, 39 in a million entries or exits move by over a pixel's
// width (at most 2.2), and under one point in ten thousand lies more than kCoarsePointSpread
// from the exact one (a pick names a point of the vessel a few points along).
#include <cstddef>
#include <cstdint>

#include "renderer/camera.h"
#include "renderer/projection/footprint.h"

namespace tc {

inline constexpr double kCoarseMinRadiusPx = 2.0;
inline constexpr double kCoarseThickRadiusPx = 16.0;
inline constexpr double kCoarseErrorPx = 0.25;
inline constexpr std::int32_t kCoarsePointSpread = 8;

// The interpolation error allowed at depth t (mm).
class CoarseErrorLimit {
 public:
  explicit CoarseErrorLimit(const RayGenerator& rays)
      : pixelTangent_(2.0 * rays.halfHeight() / rays.height()), parallel_(rays.parallel()) {}
  double at(double t) const { return kCoarseErrorPx * pixelTangent_ * (parallel_ ? 1.0 : t); }

 private:
  double pixelTangent_;  // a pixel's size in tangent units (perspective) or mm (orthographic)
  bool parallel_;
};

// The lines of grid pixels through pixel (x, y), off the grid, as footprint indices: one or
// two; 0 if a pixel of one lies outside the frame (the pixel is then resolved exactly).
int coarseLines(int x, int y, int width, int height, std::size_t (&lines)[2][4]);

// Writes pixel i of `f` from the grid's pixels on its lines by the rule above, with its
// intervals (which `f` must keep) into store `store`, not one of the grid pixels' stores; false
// if they do not agree (nothing is written).
// `covered` is set when the pixel is written covered.
bool interpolateFromNeighbours(Footprint& f, std::size_t i, const std::size_t (&lines)[2][4], int n, const CoarseErrorLimit& limit,
                               int store, bool& covered);

}  // namespace tc
