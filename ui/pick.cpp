#include "pick.h"

#include <cmath>

namespace tc {

PickInfo pickAt(const Frame& f, const Scene& s, int x, int y) {
  PickInfo p;
  if (x < 0 || y < 0 || x >= f.width || y >= f.height) return p;
  const std::size_t i = f.index(x, y);
  const int id = f.vesselId[i];
  if (id < 0) return p;
  const int v = s.tree.indexOfId(id);
  if (v < 0) return p;
  const Vessel& vessel = s.tree.vessels()[static_cast<std::size_t>(v)];
  p.hit = true;
  p.vesselIndex = v;
  p.vesselId = id;
  p.parentId = vessel.parentId;
  p.depthInTree = s.tree.depth(v);
  p.pointCount = static_cast<int>(vessel.pointCount);
  p.pointIndex = f.pointId[i];
  if (p.pointIndex >= 0 && p.pointIndex < p.pointCount) {
    const TubePoint& tp = s.tree.pointsOf(v)[static_cast<std::size_t>(p.pointIndex)];
    p.positionMm = tp.positionMm;
    p.radiusMm = tp.radiusMm;
  }
  p.value = std::isnan(f.value[i]) ? NAN : s.volume.toValue(f.value[i]);
  p.depthMm = f.depthMm[i];
  return p;
}

PickInfo pickNear(const Frame& f, const Scene& s, int x, int y, int tolerancePx) {
  if (PickInfo p = pickAt(f, s, x, y); p.hit) return p;
  int bestX = -1, bestY = -1, bestD2 = tolerancePx * tolerancePx + 1;
  for (int dy = -tolerancePx; dy <= tolerancePx; ++dy)
    for (int dx = -tolerancePx; dx <= tolerancePx; ++dx) {
      const int px = x + dx, py = y + dy, d2 = dx * dx + dy * dy;
      if (d2 >= bestD2 || px < 0 || py < 0 || px >= f.width || py >= f.height || f.vesselId[f.index(px, py)] < 0) continue;
      bestD2 = d2, bestX = px, bestY = py;
    }
  return bestX < 0 ? PickInfo{} : pickAt(f, s, bestX, bestY);
}

std::optional<glm::dvec3> pointOfMaximum(const Frame& f, const Camera& camera, int x, int y) {
  if (x < 0 || y < 0 || x >= f.width || y >= f.height) return std::nullopt;
  const double t = f.depthMm[f.index(x, y)];
  if (!std::isfinite(t) || std::isnan(f.value[f.index(x, y)])) return std::nullopt;
  Camera c = camera;
  c.width = f.width;
  c.height = f.height;
  const Ray r = RayGenerator(c).ray(x, y);
  return r.origin + t * r.direction;
}

}  // namespace tc
