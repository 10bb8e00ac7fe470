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

}  // namespace tc
