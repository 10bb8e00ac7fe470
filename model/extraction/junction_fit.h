#pragma once
// Branch points fitted to the image. The skeleton, and the crossing of the axes after it, place
// a branch point from the mask's geometry alone, which at vessels a voxel or two wide is off by a
// voxel or more. Here the voxels about it decide: a model of three tubes (the parent upstream,
// the parent downstream, the branch) that meet at one point, their walls blurred like the
// image's, is fitted to the intensities by least squares (value = background + contrast x the
// model's occupancy). The fit moves the meeting point, the tubes' radius there and where each
// tube leaves the fitted ball (two offsets across it); each tube's radius at its far end is
// the tree's. The fitted point becomes the branch point (moveBranchPoints). A fit that leaves
// its reach or the parent's lumen, finds a dark tube, or a meeting point much wider than the
// tubes (a blob beside the junction, such as an aneurysm) keeps the branch point where it was,
// and so does a junction whose parent starts (at its own branch point) within the fitted ball.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "../vessel_tree.h"
#include "../volume.h"
#include "branch_junctions.h"
#include "narrow_fork_fit.h"

namespace tc {

struct JunctionFitSettings {
  double armRadii = 1.5;           // the tubes' far ends this many parent radii from the branch point
  double minArmVoxels = 2.0;       // and at least this many voxels
  double blurVoxels = 0.6;         // the model's walls: a Gaussian point-spread of this sigma
  double reachRadii = 2.0;         // the branch point moves at most this many parent radii (and a voxel)
  double offAxisRadii = 1.0;       // and ends at most this many from the parent's axis
  double minExplained = 0.5;       // of the voxels' variance about the branch point (none in a flat image)
  double maxMeetingRadius = 1.25;  // x the widest tube: a wider meeting point is a blob, not a junction
  double widthRadii = 4.0;         // the tubes' width: their median radius out to this many arm lengths
  // A branch thinner than this share of its parent keeps its point: it barely shapes the image
  // there, and the fit slides along the parent's axis.
  double minBranchShare = 0.5;
  // Only parents up to this radius: a thicker one's geometry already places its branch points
  // well within its radius (on the real aorta the fits moved them 2-7 mm, off VMTK's centreline),
  // and fitting it takes thousands of voxels.
  double maxParentVoxels = 4.0;
  // The parent's first point is a branch point too (or the root): where it lies within the
  // fitted ball, or this many parent radii beyond its arms, the vessels meeting there fill the
  // ball and three tubes cannot explain it (on BraVa such a fit moved a junction 1 mm off).
  double parentStartClearRadii = 1.0;
  int evaluations = 1000;          // of the model, at most, in each of the fit's two rounds
  std::size_t maxVoxels = 4000;    // fitted voxels at most (every k-th beyond that)
  // The fit again from its own answer, the arms measured afresh from the moved branch point (the
  // first pass starts where the axes cross, which is up to a voxel or two off).
  int passes = 2;
  // Then narrow forks refitted with a branch that may bend (narrow_fork_fit.h).
  bool narrowForks = true;
  NarrowForkSettings narrowFork;
};

// The fitted branch point of one branch (as BranchPointRule), or none as above. `exclude` (empty
// or one flag per voxel) marks voxels the fit leaves out, such as removed bone.
std::optional<glm::dvec3> fittedBranchPoint(const Volume& volume, std::span<const std::uint8_t> exclude, std::span<const TubePoint> parent,
                                            std::span<const TubePoint> branch, std::size_t attach, const JunctionFitSettings& settings = {});

// Every branch point of `tree` fitted to `volume` (the tree in its LPS frame). Throws
// std::invalid_argument for an `exclude` that is neither empty nor one flag per voxel.
VesselTree fitJunctions(const VesselTree& tree, const Volume& volume, std::span<const std::uint8_t> exclude,
                        const JunctionFitSettings& settings = {}, JunctionReport* report = nullptr);

}  // namespace tc
