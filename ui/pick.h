#pragma once
// Answering a click from the Frame alone (no 3D search): the footprint already recorded which
// vessel and point cover each pixel.
#include <optional>

#include <glm/glm.hpp>

#include "model/scene.h"
#include "renderer/camera.h"
#include "renderer/frame.h"

namespace tc {

struct PickInfo {
  bool hit = false;
  int vesselIndex = -1, vesselId = -1, parentId = -1, depthInTree = 0, pointCount = 0, pointIndex = -1;
  glm::dvec3 positionMm{0.0};
  double radiusMm = 0, value = 0, depthMm = 0;  // value in data units; NaN if none
};

// Pixel (x, y) of the frame (row 0 at the top); outside or background: hit = false.
PickInfo pickAt(const Frame& frame, const Scene& scene, int x, int y);

// The same at the nearest pixel a vessel covers within `tolerancePx` of (x, y) (the pixel itself
// first), so that a vessel thinner than a pixel or two can be clicked.
constexpr int kPickTolerancePx = 4;
PickInfo pickNear(const Frame& frame, const Scene& scene, int x, int y, int tolerancePx = kPickTolerancePx);

// The 3D point (LPS mm) of the maximum a MIP frame found at pixel (x, y): on the pixel's ray of
// `camera` (the camera the frame was rendered with, at the frame's size) at the depth the frame
// stores. Empty where the ray met nothing.
std::optional<glm::dvec3> pointOfMaximum(const Frame& frame, const Camera& camera, int x, int y);

}  // namespace tc
