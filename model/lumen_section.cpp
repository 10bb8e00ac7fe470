#include "lumen_section.h"

#include <algorithm>
#include <cmath>

namespace tc {

namespace {

double valueAt(const Volume& v, const glm::dvec3& mm) { return v.sampleValue(v.indexFromWorld(mm)); }

std::optional<glm::dvec3> wallHit(const Volume& v, const glm::dvec3& centre, const glm::dvec3& dir, const WallSearch& s) {
  double previous = valueAt(v, centre);
  for (double t = s.stepMm; t <= s.reachMm; t += s.stepMm) {
    const glm::dvec3 p = centre + t * dir;
    if (!v.containsIndex(v.indexFromWorld(p))) return std::nullopt;
    const double value = valueAt(v, p);
    if (value <= s.wallValue) {
      const double f = previous > value ? (previous - s.wallValue) / (previous - value) : 1.0;
      return centre + (t - s.stepMm + f * s.stepMm) * dir;
    }
    if (value >= s.ceilingValue) {
      const double f = value > previous ? (s.ceilingValue - previous) / (value - previous) : 1.0;
      return centre + (t - s.stepMm + std::clamp(f, 0.0, 1.0) * s.stepMm) * dir;
    }
    previous = value;
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::optional<glm::dvec3>> wallHits(const Volume& volume, const glm::dvec3& centreMm, const glm::dvec3& u, const glm::dvec3& w,
                                                const WallSearch& search) {
  std::vector<std::optional<glm::dvec3>> hits(static_cast<std::size_t>(std::max(0, search.rays)));
  for (int i = 0; i < search.rays; ++i) {
    const double a = 2.0 * M_PI * i / search.rays;
    hits[static_cast<std::size_t>(i)] = wallHit(volume, centreMm, std::cos(a) * u + std::sin(a) * w, search);
  }
  return hits;
}

void dropFarHits(std::vector<std::optional<glm::dvec3>>& hits, const glm::dvec3& centreMm, double factor) {
  std::vector<double> d;
  for (const auto& h : hits)
    if (h) d.push_back(glm::distance(*h, centreMm));
  if (d.empty()) return;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  const double limit = factor * d[d.size() / 2];
  for (auto& h : hits)
    if (h && glm::distance(*h, centreMm) > limit) h.reset();
}

double hitPolygonArea(const std::vector<std::optional<glm::dvec3>>& hits, const glm::dvec3& centreMm) {
  std::vector<glm::dvec3> present;
  for (const auto& h : hits)
    if (h) present.push_back(*h);
  double area = 0;
  for (std::size_t i = 0; i < present.size(); ++i)
    area += 0.5 * glm::length(glm::cross(present[i] - centreMm, present[(i + 1) % present.size()] - centreMm));
  return present.size() >= 3 ? area : 0.0;
}

}  // namespace tc
