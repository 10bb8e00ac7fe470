#include "axis_lines.h"

#include <algorithm>
#include <cmath>

namespace tc {

namespace {

// The least-squares line of points: the centroid and the scatter's dominant eigenvector (power
// iteration from the chord; a straight run's scatter has one eigenvalue far above the others).
AxisLine fitted(std::span<const glm::dvec3> pts) {
  glm::dvec3 c(0.0);
  for (const glm::dvec3& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  glm::dmat3 scatter(0.0);
  for (const glm::dvec3& p : pts) scatter += glm::outerProduct(p - c, p - c);
  glm::dvec3 d = pts.back() - pts.front();
  for (int k = 0; k < 24; ++k) {
    const double len = glm::length(d);
    if (!(len > 0)) return {c, {}};
    d = scatter * (d / len);
  }
  const double len = glm::length(d);
  return {c, len > 0 ? d / len : glm::dvec3(0.0)};
}

double largestOffset(std::span<const glm::dvec3> pts, const AxisLine& line) {
  double worst = 0;
  for (const glm::dvec3& p : pts) {
    const glm::dvec3 v = p - line.point;
    worst = std::max(worst, glm::length(v - glm::dot(v, line.direction) * line.direction));
  }
  return worst;
}

}  // namespace

std::optional<AxisLine> straightRun(std::span<const glm::dvec3> axis, const StraightRunSettings& s) {
  std::size_t first = 0;
  for (double along = 0; first + 1 < axis.size() && along < s.skipMm; ++first) along += glm::distance(axis[first], axis[first + 1]);
  if (first + 2 > axis.size()) return std::nullopt;
  std::optional<AxisLine> run;
  double length = glm::distance(axis[first], axis[first + 1]);
  for (std::size_t end = first + 2; end <= axis.size(); ++end) {
    if (end > first + 2) length += glm::distance(axis[end - 2], axis[end - 1]);
    if (run && length > s.maxLengthMm) break;
    const std::span<const glm::dvec3> pts = axis.subspan(first, end - first);
    const AxisLine line = fitted(pts);
    if (!(glm::length(line.direction) > 0) || (run && largestOffset(pts, line) > s.straightMm)) break;
    run = line;
  }
  return run;
}

std::optional<glm::dvec3> nearestToLines(std::span<const AxisLine> lines) {
  glm::dmat3 a(0.0);
  glm::dvec3 b(0.0);
  for (const AxisLine& l : lines) {
    const glm::dmat3 across = glm::dmat3(1.0) - glm::outerProduct(l.direction, l.direction);
    a += across;
    b += across * l.point;
  }
  const double size = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
  if (!(std::abs(glm::determinant(a)) > 1e-6 * size * size * size)) return std::nullopt;
  return glm::inverse(a) * b;
}

}  // namespace tc
