#include "tubes_frame.h"

#include <algorithm>
#include <vector>

namespace tc {

std::optional<TubesFrame> parseTubesFrame(const std::string& name) {
  if (name == "lps") return TubesFrame::Lps;
  if (name == "ras") return TubesFrame::Ras;
  if (name == "vtk") return TubesFrame::Vtk;
  if (name == "index") return TubesFrame::Index;
  return std::nullopt;
}

const char* tubesFrameName(TubesFrame frame) {
  switch (frame) {
    case TubesFrame::Lps: return "lps";
    case TubesFrame::Ras: return "ras";
    case TubesFrame::Vtk: return "vtk";
    case TubesFrame::Index: return "index";
  }
  return "?";
}

VesselTree placeTree(const VesselTree& tree, TubesFrame frame, const Volume& v) {
  switch (frame) {
    case TubesFrame::Lps: return tree;
    case TubesFrame::Ras: return tree.transformed([](const glm::dvec3& p) { return glm::dvec3(-p.x, -p.y, p.z); });
    case TubesFrame::Vtk:
      return tree.transformed([&](const glm::dvec3& p) { return v.worldFromIndex((p - v.originMm) / v.spacingMm); });
    case TubesFrame::Index:
      // Radii in index units are taken along the smallest spacing.
      return tree.transformed([&](const glm::dvec3& p) { return v.worldFromIndex(p); },
                              std::min({v.spacingMm.x, v.spacingMm.y, v.spacingMm.z}));
  }
  return tree;
}

Alignment checkAlignment(const VesselTree& tree, const Volume& v) {
  Alignment a;
  std::vector<double> samples;
  for (const TubePoint& p : tree.points()) {
    const glm::dvec3 idx = v.indexFromWorld(p.positionMm);
    if (!v.containsIndex(idx)) continue;
    samples.push_back(v.sampleValue(idx));
  }
  a.fractionInside = tree.pointCount() ? static_cast<double>(samples.size()) / static_cast<double>(tree.pointCount()) : 0.0;
  if (!samples.empty()) {
    std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 2), samples.end());
    a.medianAtCenterline = samples[samples.size() / 2];
  }
  a.volumeMedian = volumePercentile(v, 0.5);
  a.volumeP99 = volumePercentile(v, 0.99);
  return a;
}

}  // namespace tc
