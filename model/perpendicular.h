#pragma once
// A unit vector perpendicular to a unit direction: the phantoms' and the wall profile's start
// for a frame about a centreline.
#include <cmath>

#include <glm/glm.hpp>

namespace tc {

inline glm::dvec3 anyPerpendicular(const glm::dvec3& d) {
  const glm::dvec3 a = std::abs(d.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  return glm::normalize(glm::cross(d, a));
}

}  // namespace tc
