#pragma once
// A pinhole (perspective) or orthographic camera in world millimetres, with VTK's fields so a
// view can be reproduced in VTK or ParaView: position, focal point, view up, vertical view
// angle in degrees, parallel projection and parallel scale (half the view height in mm).
#include <string>

#include <glm/glm.hpp>

#include "model/vessel_tree.h"

namespace tc {

struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0, 0, 1};  // unit length; t along it is millimetres from the eye
};

struct Camera {
  glm::dvec3 position{0, -100, 0};
  glm::dvec3 focalPoint{0.0};
  glm::dvec3 viewUp{0, 0, 1};
  double viewAngleDeg = 20.0;
  bool parallel = false;
  double parallelScale = 50.0;
  int width = 500;
  int height = 500;

  // Looks at the bounding sphere of `b` from azimuth/elevation (degrees; 0/0 is anterior, the
  // eye on the patient's front, -y in LPS, superior up), fitting the sphere in view; zoom > 1
  // moves closer.
  static Camera fitted(const Bounds& b, double azimuthDeg, double elevationDeg, double zoom, double viewAngleDeg,
                       int width, int height, bool parallel = false);

  std::string toString() const;
};

// Precomputed per-frame ray set-up: pixel (x, y), y down from the top row, through its centre.
class RayGenerator {
 public:
  explicit RayGenerator(const Camera& c);
  Ray ray(int x, int y) const {
    const double sx = (2.0 * (x + 0.5) / width_ - 1.0) * halfWidth_;
    const double sy = (1.0 - 2.0 * (y + 0.5) / height_) * halfHeight_;
    if (parallel_) return {eye_ + sx * right_ + sy * up_, forward_};
    return {eye_, glm::normalize(forward_ + sx * right_ + sy * up_)};
  }

 private:
  glm::dvec3 eye_, forward_, right_, up_;
  double halfWidth_, halfHeight_;
  double width_, height_;
  bool parallel_;
};

}  // namespace tc
