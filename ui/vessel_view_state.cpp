#include "vessel_view_state.h"

#include <algorithm>
#include <cstdio>

namespace tc {

namespace {

std::string mm(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.2f", v);
  return s;
}

}  // namespace

void VesselViewState::clear() {
  havePath = false;
  targetIndex = targetPoint = -1;
  path = {};
  profile = {};
  cursorMm = 0;
  markMm = -1;
  changed = true;
}

std::string VesselViewState::pick(const Scene& scene, int vesselIndex, int point, const glm::dvec3& atMm) {
  if (havePath && !path.samples.empty()) {
    const PathSample& near = path.samples[path.nearestSample(atMm)];
    if (glm::distance(near.positionMm, atMm) <= std::max(near.radiusMm, 0.5)) return setCursor(near.arcMm);
  }
  const Volume& v = scene.volume;
  const double voxel = std::min({v.spacingMm.x, v.spacingMm.y, v.spacingMm.z});
  path = pathAlongTree(scene.tree, {scene.tree.vessels()[static_cast<std::size_t>(vesselIndex)].id, point}, nullptr, {0.25 * voxel, 0});
  profile = measureLumen(v, path);
  havePath = true, targetIndex = vesselIndex, targetPoint = point;
  cursorMm = path.lengthMm();
  markMm = -1;
  changed = announce = true;
  std::string line = "path to vessel " + std::to_string(scene.tree.vessels()[static_cast<std::size_t>(vesselIndex)].id) + " point " + std::to_string(point) +
                     ": " + mm(path.lengthMm()) + " mm";
  for (const Stenosis& s : profile.stenoses) line += ", stenosis " + mm(s.percent) + " % at " + mm(s.arcMm) + " mm";
  return line;
}

std::string VesselViewState::setCursor(double arcMm) {
  if (!havePath) return "";
  cursorMm = std::clamp(arcMm, 0.0, path.lengthMm());
  changed = true;
  const glm::dvec3 p = path.at(cursorMm).positionMm;
  return "cursor at " + mm(cursorMm) + " mm (" + mm(p.x) + "," + mm(p.y) + "," + mm(p.z) + ")";
}

std::string VesselViewState::markCursor() {
  if (!havePath) return "";
  markMm = cursorMm;
  return "mark at " + mm(markMm) + " mm";
}

std::string VesselViewState::followVisibility(const Visibility& visibility) {
  if (!havePath || visibility.visible(targetIndex)) return "";
  clear();
  return "path cleared: its vessel is hidden";
}

}  // namespace tc
