#pragma once
// Arcball rotation (Shoemake): a drag from one point to another of the image rotates the scene
// about the focal point as if rolling a ball under the pointer; no gimbal lock.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "renderer/camera.h"

namespace tc {

// A point of the image (pixels, y down) on the unit ball seen by the camera (x right, y up).
inline glm::dvec3 arcballPoint(double x, double y, double width, double height) {
  const double r = 0.5 * std::min(width, height);
  const glm::dvec2 p((x - 0.5 * width) / r, (0.5 * height - y) / r);
  const double d2 = glm::dot(p, p);
  if (d2 <= 1.0) return {p.x, p.y, std::sqrt(1.0 - d2)};
  const glm::dvec2 q = p / std::sqrt(d2);
  return {q.x, q.y, 0.0};
}

// Moves the camera so that the scene turns with a drag from (x0, y0) to (x1, y1).
inline void arcballDrag(Camera& c, double x0, double y0, double x1, double y1, double width, double height) {
  const glm::dvec3 a = arcballPoint(x0, y0, width, height), b = arcballPoint(x1, y1, width, height);
  const glm::dvec3 axis = glm::cross(a, b);
  const double len = glm::length(axis);
  if (len < 1e-12) return;
  const double angle = std::atan2(len, glm::dot(a, b));
  // Camera basis: right, up, towards the eye.
  const glm::dvec3 f = c.forward();
  const glm::dvec3 right = glm::normalize(glm::cross(f, c.viewUp));
  const glm::dvec3 up = glm::cross(right, f);
  const glm::dvec3 worldAxis = glm::normalize(axis.x * right + axis.y * up - axis.z * f);
  // The scene turns by +angle, so the camera turns by -angle about the same axis.
  c.rotateAboutFocal(glm::dmat3(glm::rotate(glm::dmat4(1.0), -angle, worldAxis)));
}

}  // namespace tc
