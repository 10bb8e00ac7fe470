#include "renderer/camera.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

namespace tc {

namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;

glm::dmat3 rotationAbout(const glm::dvec3& axis, double radians) {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), radians, glm::normalize(axis)));
}

// A unit vector orthogonal to `forward`, as close to `up` as possible.
glm::dvec3 orthogonalUp(const glm::dvec3& forward, const glm::dvec3& up) {
  glm::dvec3 u = up - glm::dot(up, forward) * forward;
  if (glm::length(u) < 1e-9) {  // up along the view: take any perpendicular
    u = std::abs(forward.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    u -= glm::dot(u, forward) * forward;
  }
  return glm::normalize(u);
}
}  // namespace

Camera Camera::fitted(const Bounds& b, double azimuthDeg, double elevationDeg, double zoom, double viewAngleDeg, int width,
                      int height, bool parallel) {
  Camera c;
  c.width = width;
  c.height = height;
  c.viewAngleDeg = viewAngleDeg;
  c.parallel = parallel;
  const glm::dvec3 centre = b.empty ? glm::dvec3(0.0) : b.centre();
  const double radius = b.empty ? 1.0 : std::max(1e-6, 0.5 * glm::length(b.size()));
  const double az = azimuthDeg * kDegree, el = elevationDeg * kDegree;
  // Anterior is -y in LPS; azimuth turns about the superior (+z) axis towards the patient's left.
  const glm::dvec3 toEye(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
  const double halfAngle = 0.5 * viewAngleDeg * kDegree;
  // The sphere fits the shorter image side.
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const double halfTan = std::tan(halfAngle) * std::min(1.0, aspect);
  const double distance = radius / std::sin(std::atan(halfTan)) / std::max(zoom, 1e-6);
  c.focalPoint = centre;
  c.position = centre + distance * toEye;
  // View up: superior, unless looking along it; then anterior (-y), as Slicer's superior and
  // inferior views put the face at the top.
  c.viewUp = orthogonalUp(-toEye, std::abs(std::sin(el)) > 0.999 ? glm::dvec3(0, -1, 0) : glm::dvec3(0, 0, 1));
  c.parallelScale = radius / std::max(zoom, 1e-6) / std::min(1.0, aspect);
  c.clipTo(b);
  return c;
}

void Camera::rotateAboutFocal(const glm::dmat3& rotation) {
  position = focalPoint + rotation * (position - focalPoint);
  viewUp = orthogonalUp(forward(), rotation * viewUp);
}

void Camera::orbit(double azimuthDeg, double elevationDeg) {
  const glm::dvec3 f = forward();
  const glm::dvec3 up = orthogonalUp(f, viewUp);
  rotateAboutFocal(rotationAbout(up, -azimuthDeg * kDegree));
  const glm::dvec3 right = glm::normalize(glm::cross(forward(), viewUp));
  rotateAboutFocal(rotationAbout(right, -elevationDeg * kDegree));
}

void Camera::zoom(double f) {
  f = std::clamp(f, 1e-3, 1e3);
  if (parallel) {
    parallelScale /= f;
    return;
  }
  const double d = distance();
  const double nd = d / f;
  position = focalPoint - nd * forward();
  // Keep the near plane in front of the eye and the far plane behind the scene.
  nearMm = std::max(1e-4, nearMm - (d - nd));
  farMm = std::max(nearMm * 2, farMm - (d - nd));
}

double Camera::pixelSizeAtFocalMm() const {
  const double halfHeightMm = parallel ? parallelScale : distance() * std::tan(0.5 * viewAngleDeg * kDegree);
  return 2.0 * halfHeightMm / std::max(1, height);
}

void Camera::pan(double dxPixels, double dyPixels) {
  const glm::dvec3 f = forward();
  const glm::dvec3 right = glm::normalize(glm::cross(f, viewUp));
  const glm::dvec3 up = glm::cross(right, f);
  const double s = pixelSizeAtFocalMm();
  const glm::dvec3 shift = -dxPixels * s * right + dyPixels * s * up;
  position += shift;
  focalPoint += shift;
}

void Camera::clipTo(const Bounds& scene) {
  if (scene.empty) return;
  const double radius = 0.5 * glm::length(scene.size());
  const double along = glm::dot(scene.centre() - position, forward());
  farMm = std::max(along + radius, 1e-3) * 1.01;
  // Near as far forward as the scene allows, but never further than 1/10000 of far so that an
  // eye inside the scene still sees what is just in front of it.
  nearMm = std::max(along - radius, farMm * 1e-4);
  if (parallel) nearMm = along - radius;  // orthographic rays start on the eye's plane, may go back
}

std::string Camera::toString() const {
  std::ostringstream o;
  o << "Camera{pos " << position.x << "," << position.y << "," << position.z << " focal " << focalPoint.x << "," << focalPoint.y << ","
    << focalPoint.z << " angle " << viewAngleDeg << (parallel ? " parallel" : "") << " " << width << "x" << height << "}";
  return o.str();
}

RayGenerator::RayGenerator(const Camera& c)
    : eye_(c.position), width_(c.width), height_(c.height), near_(c.nearMm), parallel_(c.parallel) {
  forward_ = c.forward();
  right_ = glm::normalize(glm::cross(forward_, orthogonalUp(forward_, c.viewUp)));
  up_ = glm::cross(right_, forward_);
  const double aspect = static_cast<double>(c.width) / static_cast<double>(c.height);
  halfHeight_ = c.parallel ? c.parallelScale : std::tan(0.5 * c.viewAngleDeg * kDegree);
  halfWidth_ = halfHeight_ * aspect;
}

}  // namespace tc
