#pragma once
// A pinhole (perspective) or orthographic camera in world millimetres, with VTK's fields so a
// view can be reproduced in VTK or ParaView: position, focal point, view up, vertical view
// angle in degrees, parallel projection and parallel scale (half the view height in mm).
#include <optional>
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
  // Near and far planes, in mm along the view direction from the eye. Nothing nearer than
  // nearMm is drawn: an eye inside a vessel sees it from the near plane on.
  double nearMm = 0.01, farMm = 1000.0;
  int width = 500;
  int height = 500;

  // Looks at the bounding sphere of `b` from azimuth/elevation (degrees; 0/0 is anterior, the
  // eye on the patient's front, -y in LPS, superior up), fitting the sphere in view; zoom > 1
  // moves closer. Near/far come from the same sphere.
  static Camera fitted(const Bounds& b, double azimuthDeg, double elevationDeg, double zoom, double viewAngleDeg,
                       int width, int height, bool parallel = false);

  glm::dvec3 forward() const { return glm::normalize(focalPoint - position); }
  double distance() const { return glm::distance(position, focalPoint); }

  // Orbit about the focal point: azimuth about the view up, elevation about the right axis;
  // the view up is kept orthogonal so the camera never rolls.
  void orbit(double azimuthDeg, double elevationDeg);
  // Rotates the eye about the focal point by `rotation` (an arcball drag), view up with it.
  void rotateAboutFocal(const glm::dmat3& rotation);
  // Zoom by factor f > 1 (closer): perspective dollies towards the focal point, orthographic
  // shrinks the parallel scale.
  void zoom(double f);
  // Moves eye and focal point so the scene follows the pointer by (dx, dy) pixels (y down).
  void pan(double dxPixels, double dyPixels);
  // Near/far planes from a scene's bounding box (as VTK's ResetCameraClippingRange).
  void clipTo(const Bounds& scene);

  // Millimetres per pixel at the focal distance.
  double pixelSizeAtFocalMm() const;

  std::string toString() const;
};

// Precomputed per-frame ray set-up: pixel (x, y), y down from the top row, through its centre.
// Perspective rays start at the eye; orthographic rays start on the plane through the eye.
class RayGenerator {
 public:
  explicit RayGenerator(const Camera& c);
  Ray ray(int x, int y) const { return rayAt(x + 0.5, y + 0.5); }
  // The ray through continuous pixel coordinates (u, v): pixel (x, y) spans [x, x+1) x [y, y+1).
  Ray rayAt(double u, double v) const {
    const double sx = (2.0 * u / width_ - 1.0) * halfWidth_;
    const double sy = (1.0 - 2.0 * v / height_) * halfHeight_;
    if (parallel_) return {eye_ + sx * right_ + sy * up_, forward_};
    return {eye_, glm::normalize(forward_ + sx * right_ + sy * up_)};
  }
  // Where a world point appears: continuous pixel coordinates (as rayAt takes them) and its
  // distance t along that pixel's ray. Empty behind the near plane.
  std::optional<glm::dvec3> pixelOf(const glm::dvec3& p) const {
    const glm::dvec3 d = p - eye_;
    const double z = glm::dot(d, forward_);
    if (z <= near_) return std::nullopt;
    const double sx = glm::dot(d, right_) / (parallel_ ? halfWidth_ : z * halfWidth_), sy = glm::dot(d, up_) / (parallel_ ? halfHeight_ : z * halfHeight_);
    return glm::dvec3(0.5 * (sx + 1.0) * width_, 0.5 * (1.0 - sy) * height_, parallel_ ? z : glm::length(d));
  }
  // t along the ray where it meets the near plane.
  double nearT(const Ray& r) const { return near_ / glm::dot(r.direction, forward_); }

  const glm::dvec3& eye() const { return eye_; }
  const glm::dvec3& forward() const { return forward_; }
  const glm::dvec3& right() const { return right_; }
  const glm::dvec3& up() const { return up_; }
  double halfWidth() const { return halfWidth_; }    // tan of the half angle, or mm (orthographic)
  double halfHeight() const { return halfHeight_; }
  double nearMm() const { return near_; }
  bool parallel() const { return parallel_; }
  int width() const { return static_cast<int>(width_); }
  int height() const { return static_cast<int>(height_); }

 private:
  glm::dvec3 eye_, forward_, right_, up_;
  double halfWidth_, halfHeight_;
  double width_, height_;
  double near_;
  bool parallel_;
};

}  // namespace tc
