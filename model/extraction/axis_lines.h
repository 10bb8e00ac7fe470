#pragma once
// Straight lines fitted to runs of a vessel's axis, and the point nearest to several lines: a
// branch point placed where the straight parts of the vessels that meet there cross.
#include <optional>
#include <span>

#include <glm/glm.hpp>

namespace tc {

struct AxisLine {
  glm::dvec3 point{0.0};      // the run's centroid
  glm::dvec3 direction{0.0};  // unit, its principal direction
};

struct StraightRunSettings {
  double skipMm = 0;       // the run starts this far along the axis
  double maxLengthMm = 0;  // and is at most this long
  double straightMm = 0;   // every point of it lies within this of its line
};

// The straight run of `axis` (points in order along it) that starts `skipMm` along it and grows
// point by point while it stays straight; none when fewer than two points are left there.
std::optional<AxisLine> straightRun(std::span<const glm::dvec3> axis, const StraightRunSettings& settings);

// The point with the least sum of squared distances to the lines; none when they are
// (nearly) parallel.
std::optional<glm::dvec3> nearestToLines(std::span<const AxisLine> lines);

}  // namespace tc
