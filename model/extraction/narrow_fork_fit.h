#pragma once
// Branch points of narrow forks fitted to the image. Where two vessels leave a junction at a
// small angle they run merged in the mask for a few radii, and the skeleton (and the fit of three
// straight tubes after it, junction_fit.h) puts the branch point where they part, often at the
// first bend of one of them. Here the model is three arms (the parent upstream and downstream,
// the branch), each out to a point 2.5 parent radii along the tree's axis, one of them allowed a
// bend at a free point; each arm in turn. The voxels fitted are those along the arms (not a ball,
// which would take in the vessels beside them). The best bent model's branch point is taken only
// where it explains the voxels much better than the straight arms and clearly better than a
// bend on any other arm, and it stays within the vessels' lumen.
#include <cstdint>
#include <optional>
#include <span>

#include "../vessel_tree.h"
#include "../volume.h"

namespace tc {

struct NarrowForkSettings {
  double armRadii = 2.5;       // the arms end this many parent radii along the tree's axes
  double minArmVoxels = 2.0;   // and at least this many voxels
  double padVoxels = 1.0;      // the voxels fitted: within this of a tube of the anchor's radius
  double blurVoxels = 0.6;     // the model's walls: a Gaussian point-spread of this sigma
  double minGain = 1 / 0.3;    // the straight arms' residual over the best bent model's, at least
  double minMargin = 1.1;      // the next best bent model's residual over the best one's, at least
  double reachRadii = 2.0;     // the branch point moves at most this many parent radii (and a voxel)
  double offAxisRadii = 1.0;   // and ends at most this many from the parent's or the branch's axis
  double minExplained = 0.5;   // of the fitted voxels' variance
  double minBranchShare = 0.5; // as in JunctionFitSettings
  double widthRadii = 4.0;     // as in JunctionFitSettings
  double maxParentVoxels = 4.0;
  int evaluations = 1000;      // of the model, at most, in each of the fit's two rounds
  std::size_t maxVoxels = 4000;
};

// The fitted branch point of one branch (as BranchPointRule), or none as above.
std::optional<glm::dvec3> narrowForkPoint(const Volume& volume, std::span<const std::uint8_t> exclude, std::span<const TubePoint> parent,
                                          std::span<const TubePoint> branch, std::size_t attach, const NarrowForkSettings& settings = {});

}  // namespace tc
