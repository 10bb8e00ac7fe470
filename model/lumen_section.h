#pragma once
// The lumen in one cross-section: rays from a centre in the plane of two unit axes find the
// wall, where the value first falls to a threshold (linearly between the two samples about
// it). Centerline correction (equation 1 of the vessel-visualization paper) moves points to the
// centre of these hitpoints; the vessel views measure diameters and areas from them.
#include <limits>
#include <optional>
#include <vector>

#include "volume.h"

namespace tc {

struct WallSearch {
  int rays = 16;
  double wallValue = 0;  // in the volume's units
  double reachMm = 10;
  double stepMm = 0.1;
  // A value this high bounds the lumen too (calcified plaque, brighter than blood); inf: none.
  double ceilingValue = std::numeric_limits<double>::infinity();
};

// One hitpoint per ray (ray i at angle 2 pi i / rays from `u` towards `w`), none where the ray
// stays above the wall value within the reach or leaves the volume.
std::vector<std::optional<glm::dvec3>> wallHits(const Volume& volume, const glm::dvec3& centreMm, const glm::dvec3& u, const glm::dvec3& w,
                                                const WallSearch& search);

// Hits much farther than the median ray ran down a branch or into a touching vessel, not to this
// vessel's wall: those beyond `factor` x the median distance are dropped.
void dropFarHits(std::vector<std::optional<glm::dvec3>>& hits, const glm::dvec3& centreMm, double factor = 1.5);

// The area (mm^2) of the polygon of the present hits, as a fan about `centreMm`.
double hitPolygonArea(const std::vector<std::optional<glm::dvec3>>& hits, const glm::dvec3& centreMm);

}  // namespace tc
