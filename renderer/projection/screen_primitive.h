#pragma once
// One round cone of a vessel as the camera sees it in this frame: its conservative pixel
// bound, its centreline projected to the screen (for the thin-vessel rule), and the per-pixel
// test that both the fast projection and the brute-force reference use.
//
// Coverage of pixel (x, y) by a primitive (the definition):
//  - the ray through the pixel centre meets the solid at [tIn, tOut], clipped to the near
//    plane (an eye inside the solid enters at the near plane); or else
//  - the thin-vessel rule: the primitive's centreline, projected, passes through the pixel's
//    square; the interval is then [t - r, t + r] about the centreline point nearest the ray.
//    Vessels thinner than a pixel so never vanish.
#include <cstdint>

#include "renderer/camera.h"
#include "renderer/projection/round_cone.h"

namespace tc {

struct PixelHit {
  double tIn, tOut;
  std::int32_t point;  // the cone's end point nearest the entry, index within the vessel
};

struct ScreenPrimitive {
  const RoundCone* cone = nullptr;  // owned by the caller's TubeSolids
  RoundCone::FromOrigin fromEye;  // perspective: all rays start at the eye
  bool perspective = true;
  std::int32_t vessel = -1;   // vessel index
  std::int32_t point0 = 0;    // index within the vessel of the cone's ends
  std::int32_t point1 = 0;
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive pixel bound (empty if x1 < x0)
  bool mayBeThin = true;      // the projected radius may be under a pixel: the thin rule can apply
  double pxRadius = 0;        // a lower bound of its smallest sphere's projected radius, pixels
  bool hasAxis = false;       // part of the centreline lies in front of the near plane
  double s0 = 0, s1 = 1;      // that part, as parameters along a -> b
  double au = 0, av = 0, bu = 0, bv = 0;  // its projection in continuous pixel coordinates

  bool culled() const { return x1 < x0 || y1 < y0; }
};

// Projects a cone for this camera (keeps a pointer to it). An empty bound means it cannot
// cover any pixel.
ScreenPrimitive projectPrimitive(const RoundCone& cone, const RayGenerator& rays);

// The coverage test of one pixel (definition above). `thinRule` false skips the second part
// (the fast path does so when mayBeThin is false, where it cannot add a pixel).
bool testPixel(const ScreenPrimitive& p, const Ray& ray, double tNear, int x, int y, bool thinRule, PixelHit& hit);
// The same test in two parts, for the projection's inner loop, which names a point only for the
// hits that start a pixel's interval: testPixelInterval fills tIn/tOut, and the point too when
// the thin rule made the hit (`solid` false); otherwise entryPoint(p, ray, tIn) gives it.
bool testPixelInterval(const ScreenPrimitive& p, const Ray& ray, double tNear, int x, int y, bool thinRule, PixelHit& hit, bool& solid);
std::int32_t entryPoint(const ScreenPrimitive& p, const Ray& ray, double tIn);
// The second part of the definition alone (the ray missed the solid, or met it behind the near
// plane): the hit the thin-vessel rule gives, with its point.
bool thinRuleHit(const ScreenPrimitive& p, const Ray& ray, double tNear, int x, int y, PixelHit& hit);

}  // namespace tc
