#include "junction_model.h"

#include <algorithm>

namespace tc::junction_model {

Occupancy::Occupancy() {
  for (std::size_t i = 0; i < kSize; ++i) table_[i] = 0.5 * std::erfc((-kRange + kStep * static_cast<double>(i)) / std::sqrt(2.0));
}

const Occupancy& occupancy() {
  static const Occupancy table;
  return table;
}

std::optional<TubePoint> pointAlong(std::span<const TubePoint> pts, std::size_t from, int step, double distanceMm, double minShare) {
  double arc = 0;
  auto k = static_cast<std::ptrdiff_t>(from);
  while (k + step >= 0 && k + step < static_cast<std::ptrdiff_t>(pts.size())) {
    arc += glm::distance(pts[static_cast<std::size_t>(k + step)].positionMm, pts[static_cast<std::size_t>(k)].positionMm);
    k += step;
    if (arc >= distanceMm) return pts[static_cast<std::size_t>(k)];
  }
  if (arc < minShare * distanceMm) return std::nullopt;
  return pts[static_cast<std::size_t>(k)];
}

double medianRadiusAlong(std::span<const TubePoint> pts, std::size_t from, int step, double fromMm, double toMm) {
  std::vector<double> radii;
  double arc = 0;
  for (auto k = static_cast<std::ptrdiff_t>(from); k + step >= 0 && k + step < static_cast<std::ptrdiff_t>(pts.size()) && arc <= toMm; k += step) {
    arc += glm::distance(pts[static_cast<std::size_t>(k + step)].positionMm, pts[static_cast<std::size_t>(k)].positionMm);
    if (arc >= fromMm && arc <= toMm) radii.push_back(pts[static_cast<std::size_t>(k + step)].radiusMm);
  }
  if (radii.empty()) return 0;
  std::nth_element(radii.begin(), radii.begin() + static_cast<std::ptrdiff_t>(radii.size() / 2), radii.end());
  return radii[radii.size() / 2];
}

std::optional<JunctionSite> junctionSite(const Volume& volume, std::span<const TubePoint> parent, std::span<const TubePoint> branch, std::size_t attach,
                                         const SiteRules& rules) {
  JunctionSite j;
  j.voxelMm = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
  j.start = branch[0].positionMm;
  if (!volume.containsIndex(volume.indexFromWorld(j.start))) return std::nullopt;  // also NaN
  j.radiusMm = std::max(parent[attach].radiusMm, 1e-3);
  if (j.radiusMm > rules.maxParentVoxels * j.voxelMm) return std::nullopt;
  j.armMm = std::max(rules.armRadii * j.radiusMm, rules.minArmVoxels * j.voxelMm);
  const double far = rules.farRadii * j.armMm;
  j.upstream = medianRadiusAlong(parent, attach, -1, j.armMm, far);
  j.downstream = medianRadiusAlong(parent, attach, 1, j.armMm, far);
  j.own = medianRadiusAlong(branch, 0, 1, j.armMm, far);
  if (j.own < rules.minBranchShare * std::max(j.upstream, j.downstream)) return std::nullopt;
  return j;
}

}  // namespace tc::junction_model
