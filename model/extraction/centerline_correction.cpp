#include "centerline_correction.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "../lumen_section.h"

namespace tc {

namespace {

struct Correction {
  glm::dvec3 centre;
  double radius;
  bool ok;
};

// Equation 1 for one point, with tangent `t`.
Correction correctPoint(const Volume& v, const TubePoint& p, const glm::dvec3& t, double background, const CorrectionSettings& s) {
  const double voxel = std::min({v.spacingMm.x, v.spacingMm.y, v.spacingMm.z});
  const glm::dvec3 helper = std::abs(t.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(t, helper)), w = glm::cross(t, u);
  const double centreValue = v.sampleValue(v.indexFromWorld(p.positionMm));
  if (!(centreValue > background)) return {p.positionMm, p.radiusMm, false};
  const WallSearch search{s.rays, 0.5 * (centreValue + background), s.reachRadii * p.radiusMm + 2 * voxel, 0.125 * voxel};
  std::vector<std::optional<glm::dvec3>> hits = wallHits(v, p.positionMm, u, w, search);
  const auto present = [&] { return static_cast<int>(std::count_if(hits.begin(), hits.end(), [](const auto& h) { return h.has_value(); })); };
  if (present() < (3 * s.rays) / 4) return {p.positionMm, p.radiusMm, false};
  dropFarHits(hits, p.positionMm);
  if (present() < s.rays / 2) return {p.positionMm, p.radiusMm, false};
  std::vector<glm::dvec3> kept;
  for (const auto& h : hits)
    if (h) kept.push_back(*h);
  const std::size_t n = kept.size();
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = glm::distance(kept[i], kept[(i + 1) % n]);
  glm::dvec3 sum(0.0);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += kept[i] * (d[(i + n - 1) % n] + d[i]);
    total += d[i];
  }
  if (!(total > 0)) return {p.positionMm, p.radiusMm, false};
  const glm::dvec3 centre = sum / (2.0 * total);
  // The hitpoint polygon's area about the new centre, as a circle's radius.
  return {centre, std::sqrt(hitPolygonArea(hits, centre) / M_PI), true};
}

std::vector<TubePoint> smoothed(std::vector<TubePoint> pts) {
  if (pts.size() < 3) return pts;
  std::vector<TubePoint> out = pts;
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    out[i].positionMm = 0.25 * pts[i - 1].positionMm + 0.5 * pts[i].positionMm + 0.25 * pts[i + 1].positionMm;
    out[i].radiusMm = 0.25 * pts[i - 1].radiusMm + 0.5 * pts[i].radiusMm + 0.25 * pts[i + 1].radiusMm;
  }
  return out;
}

}  // namespace

VesselTree correctCenterlines(const VesselTree& tree, const Volume& volume, const CorrectionSettings& s, CorrectionReport* report) {
  const double background = std::isnan(s.backgroundValue) ? volumePercentile(volume, 0.5) : s.backgroundValue;
  CorrectionReport r;
  double moveSum = 0;
  VesselTreeBuilder builder;
  for (int vi = 0; vi < static_cast<int>(tree.vesselCount()); ++vi) {
    const Vessel& vessel = tree.vessels()[static_cast<std::size_t>(vi)];
    const auto original = tree.pointsOf(vi);
    std::vector<TubePoint> pts(original.begin(), original.end());
    for (int it = 0; it < s.iterations; ++it)
      for (std::size_t i = 0; i < pts.size(); ++i) {
        if (i == 0 && vessel.parentId != Vessel::kNoParent) continue;  // a branch's first point is its parent's
        const glm::dvec3 a = pts[i > 0 ? i - 1 : i].positionMm, b = pts[i + 1 < pts.size() ? i + 1 : i].positionMm;
        if (glm::length(b - a) < 1e-9) continue;
        const Correction c = correctPoint(volume, pts[i], glm::normalize(b - a), background, s);
        if (c.ok) pts[i] = {c.centre, std::max(1e-3, c.radius)};
      }
    pts = smoothed(std::move(pts));
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double move = glm::distance(pts[i].positionMm, original[i].positionMm);
      moveSum += move;
      r.maxMoveMm = std::max(r.maxMoveMm, move);
      (move > 0 ? r.corrected : r.kept) += 1;
    }
    builder.addVessel(vessel.id, vessel.parentId, vessel.parentPoint, pts);
  }
  r.meanMoveMm = r.corrected + r.kept ? moveSum / static_cast<double>(r.corrected + r.kept) : 0;
  if (report) *report = r;
  return std::move(builder).build();
}

}  // namespace tc
