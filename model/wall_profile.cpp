#include "wall_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "perpendicular.h"

namespace tc {

namespace {

double medianOf(std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The tangent at point i of a vessel's points: the chord through its neighbours.
glm::dvec3 tangentAt(std::span<const TubePoint> pts, std::size_t i) {
  const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(pts.size() - 1, i + 1);
  const glm::dvec3 d = pts[b].positionMm - pts[a].positionMm;
  const double len = glm::length(d);
  return len > 1e-12 ? d / len : glm::dvec3(0);
}

}  // namespace

WallProfile wallProfile(const Volume& volume, const VesselTree& tree, std::span<const double> multiples, int stride, int rays) {
  WallProfile p;
  p.multiples.assign(multiples.begin(), multiples.end());
  std::vector<std::vector<double>> values(multiples.size());
  stride = std::max(1, stride);
  for (std::size_t v = 0; v < tree.vesselCount(); ++v) {
    const auto pts = tree.pointsOf(static_cast<int>(v));
    if (pts.size() < 2) continue;
    for (std::size_t i = 0; i < pts.size(); i += static_cast<std::size_t>(stride)) {
      const glm::dvec3 t = tangentAt(pts, i);
      if (t == glm::dvec3(0) || !(pts[i].radiusMm > 0)) continue;
      const glm::dvec3 u = anyPerpendicular(t), w = glm::cross(t, u);
      for (int r = 0; r < rays; ++r) {
        const double a = 2.0 * M_PI * r / rays;
        const glm::dvec3 dir = std::cos(a) * u + std::sin(a) * w;
        const glm::dvec3 outer = volume.indexFromWorld(pts[i].positionMm + multiples.back() * pts[i].radiusMm * dir);
        if (!volume.containsIndex(volume.indexFromWorld(pts[i].positionMm)) || !volume.containsIndex(outer)) continue;
        for (std::size_t k = 0; k < multiples.size(); ++k)
          values[k].push_back(volume.sampleValue(volume.indexFromWorld(pts[i].positionMm + multiples[k] * pts[i].radiusMm * dir)));
        ++p.samples;
      }
    }
  }
  for (auto& v : values) p.median.push_back(medianOf(v));
  return p;
}

double multipleReachingBackground(const WallProfile& p, double share) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (p.median.size() < 2 || std::isnan(p.median.front()) || std::isnan(p.median.back())) return nan;
  const double centre = p.median.front(), background = p.median.back();
  const double contrast = centre - background;
  if (!(contrast > 0)) return nan;
  const double target = background + share * contrast;
  for (std::size_t k = 1; k < p.median.size(); ++k) {
    if (p.median[k] > target) continue;
    const double a = p.median[k - 1], b = p.median[k];
    const double f = a > b ? (a - target) / (a - b) : 1.0;
    return p.multiples[k - 1] + std::clamp(f, 0.0, 1.0) * (p.multiples[k] - p.multiples[k - 1]);
  }
  return p.multiples.back();
}

double marginFromProfile(const WallProfile& p) {
  const double reach = multipleReachingBackground(p);
  if (std::isnan(reach)) return 1.5;
  return std::clamp(reach + 0.25, 1.0, 2.5);
}

}  // namespace tc
