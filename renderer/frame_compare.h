#pragma once
// Error of a frame against a reference frame of the same camera (the brute-force definition at
// a fine step): value error in % of the volume's stored range over pixels where both have a
// value, pixels whose coverage differs, pixels both cover under different vessel ids (through
// every vessel, two vessels on a ray with nearly the same maximum may swap names), and the
// depth of the maximum. Colour
// frames (both with rgba) are compared by colour instead: the largest channel difference of
// premultiplied RGBA in % of full scale, over pixels where either has colour or a ray.
#include <cstdint>

#include "renderer/frame.h"

namespace tc {

struct FrameError {
  std::uint64_t compared = 0;        // pixels with a value in both
  std::uint64_t referenceCovered = 0;  // pixels the reference covers (a vessel id, or a value for block frames)
  std::uint64_t coverageMismatch = 0;  // pixels covered (a vessel id, or a value) in one only
  std::uint64_t nameMismatch = 0;      // pixels both cover, under different vessel ids
  double meanPct = 0, p99Pct = 0, maxPct = 0;
  double depthMeanMm = 0, depthP99Mm = 0;
  double coverageMismatchPct() const { return referenceCovered ? 100.0 * coverageMismatch / referenceCovered : 0.0; }
  double nameMismatchPct() const { return referenceCovered ? 100.0 * nameMismatch / referenceCovered : 0.0; }
};

// Only pixels with x and y multiples of `stride` are compared (the reference may be strided).
FrameError compareFrames(const Frame& frame, const Frame& reference, double valueRange, int stride = 1);

}  // namespace tc
