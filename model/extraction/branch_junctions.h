#pragma once
// Branch points moved to where the straight parts of the vessels that meet there cross. The
// skeleton's junction lies where the branch's own lumen leaves the parent's: up to a few parent
// radii downstream of the true branch point when the branch leaves at a shallow angle, and
// wherever the thinning left it when the vessels are a voxel or two wide. Near the junction
// every axis bends towards it, so each is fitted as a line only from a parent radius away (the
// branch from where it leaves the parent's lumen, if that is farther) and only as far as it runs
// straight: the branch, the parent upstream and the parent downstream. The point nearest those
// lines is the branch point: the parent's nearest point moves there and the branch starts on it,
// straight out to where it leaves the parent's lumen. A branch whose lines do not meet near its
// junction keeps it.
#include <functional>
#include <limits>
#include <optional>
#include <span>

#include "../vessel_tree.h"

namespace tc {

struct JunctionSettings {
  double skipRadii = 1.0;     // an axis is fitted from this many parent radii away from the junction
  double lengthRadii = 6.0;   // over at most this many
  double straightVoxels = 0.1;  // while every fitted point lies this close to its line
  double reachRadii = 3.0;    // a branch point moves at most this many parent radii
};

struct JunctionReport {
  std::size_t moved = 0, kept = 0;  // branches moved, branches whose junction stayed
  double meanMoveMm = 0;            // of the moved branch points
};

// voxelMm: the smallest spacing of the volume the tree was extracted from.
VesselTree relocateJunctions(const VesselTree& tree, double voxelMm, const JunctionSettings& settings = {}, JunctionReport* report = nullptr);

// The distance from x to a vessel's axis (its polyline), with the radius there.
struct AxisFoot {
  double distanceMm = std::numeric_limits<double>::infinity();
  double radiusMm = 0;
};
AxisFoot footOnAxis(std::span<const TubePoint> axis, const glm::dvec3& x);

// Where a branch's point goes, from its parent's points, its own, the parent's point it starts
// on and its first point outside the parent's lumen; none: it stays. Called from several threads.
using BranchPointRule = std::function<std::optional<glm::dvec3>(std::span<const TubePoint> parent, std::span<const TubePoint> branch,
                                                                std::size_t attach, std::size_t exit)>;
// Every branch point moved by `rule`, as above: the parent's nearest point moves there (to the
// mean, where several branches share it) and the branch starts on it, straight out to where it
// leaves the parent's lumen.
VesselTree moveBranchPoints(const VesselTree& tree, const BranchPointRule& rule, JunctionReport* report = nullptr);
// How far the branch points of `after` lie from those of `before` (the same vessels, in order).
JunctionReport branchPointMoves(const VesselTree& before, const VesselTree& after);

}  // namespace tc
