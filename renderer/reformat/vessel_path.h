#pragma once
// A path along the vessel tree, the spine of every 2D vessel view: from the root (or a second
// pick) to a picked vessel point, resampled evenly in arc length, with a rotation-minimising
// frame at every sample (parallel transport by double reflection, Wang et al. 2008), so the
// normal does not spin at inflection points as the Frenet frame does.
#include <vector>

#include "model/vessel_tree.h"

namespace tc {

// A place on the tree: a vessel (by id, as files and picks name it) and one of its points.
struct TreePlace {
  int vesselId = 0;
  int point = -1;  // -1: the vessel's last point
};

struct PathSample {
  glm::dvec3 positionMm{0.0};
  glm::dvec3 tangent{0, 0, 1}, normal{1, 0, 0}, binormal{0, 1, 0};  // orthonormal, right-handed
  double arcMm = 0, radiusMm = 0;
  int vesselIndex = 0, point = 0;  // the tree point nearest this sample (for the 3D marker)
};

struct VesselPath {
  std::vector<PathSample> samples;
  double stepMm = 0;
  double lengthMm() const { return samples.empty() ? 0.0 : samples.back().arcMm; }
  // The sample at arc length `arcMm` (clamped), its frame and radius blended between the two
  // samples about it (the frame re-orthonormalised).
  PathSample at(double arcMm) const;
  // The sample nearest a world point (its index).
  std::size_t nearestSample(const glm::dvec3& pointMm) const;
};

struct PathSettings {
  double stepMm = 0.25;          // resampling step
  // Tangents are the path's directions averaged with a Gaussian of this width (sigma), so a
  // kink (a branch leaving at an angle, a jagged centreline) turns the frame over a few
  // millimetres, not in one step. 0: the radius, at least 4 mm (measured: at most 1.8 degrees between
  // samples 0.25 mm apart on the jagged clinical coronary tree). On an arc of constant
  // curvature the symmetric average is the exact tangent. The points stay where they are.
  double tangentSigmaMm = 0;
};

// The path from `from` (or, without it, the root of `to`'s tree) to `to` through their common
// ancestor. Throws InputError naming the id or point when a place is not in the tree, or when
// the two places lie in different trees.
VesselPath pathAlongTree(const VesselTree& tree, const TreePlace& to, const TreePlace* from = nullptr, const PathSettings& settings = {});

// The longest of the tree's root-to-leaf paths (a scene's showcase path: benchmark, goldens).
VesselPath longestLeafPath(const VesselTree& tree, const PathSettings& settings = {});

// The path along given points (already ordered), resampled and framed the same way.
VesselPath pathThrough(const std::vector<TubePoint>& points, const PathSettings& settings = {});

}  // namespace tc
