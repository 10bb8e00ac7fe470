#include "camera.h"

#include <cmath>
#include <sstream>

namespace tc {

namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;
}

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
  const double distance = radius / std::sin(halfAngle) / std::max(zoom, 1e-6);
  c.focalPoint = centre;
  c.position = centre + distance * toEye;
  // View up: superior, unless looking along it.
  c.viewUp = std::abs(std::sin(el)) > 0.999 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
  c.parallelScale = radius / std::max(zoom, 1e-6);
  return c;
}

std::string Camera::toString() const {
  std::ostringstream o;
  o << "Camera{pos " << position.x << "," << position.y << "," << position.z << " focal " << focalPoint.x << "," << focalPoint.y << ","
    << focalPoint.z << " angle " << viewAngleDeg << (parallel ? " parallel" : "") << " " << width << "x" << height << "}";
  return o.str();
}

RayGenerator::RayGenerator(const Camera& c)
    : eye_(c.position), width_(c.width), height_(c.height), parallel_(c.parallel) {
  forward_ = glm::normalize(c.focalPoint - c.position);
  right_ = glm::normalize(glm::cross(forward_, c.viewUp));
  up_ = glm::cross(right_, forward_);
  const double aspect = static_cast<double>(c.width) / static_cast<double>(c.height);
  halfHeight_ = c.parallel ? c.parallelScale : std::tan(0.5 * c.viewAngleDeg * 3.14159265358979323846 / 180.0);
  halfWidth_ = halfHeight_ * aspect;
}

}  // namespace tc
