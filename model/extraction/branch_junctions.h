#pragma once
// Branch points moved back to where a branch's axis meets its parent's. The skeleton's junction
// lies where the branch's own lumen leaves the parent's, up to a few parent radii downstream of
// the true branch point when the branch leaves at a shallow angle. For each branch: its first
// point outside the parent's lumen and its direction there give a line; followed back, where it
// passes through the parent's lumen nearest the parent's axis is the branch point. The branch's
// points inside the parent are replaced by that line's; a branch whose line never enters the
// parent's lumen (it bends on leaving) keeps its junction.
#include "../vessel_tree.h"

namespace tc {

struct JunctionSettings {
  double directionLengthRadii = 4.0;  // the branch's direction over this many of its radii from its exit
  double searchRadii = 4.0;           // follow the line back at most this many parent radii
};

struct JunctionReport {
  std::size_t moved = 0, kept = 0;  // branches moved, branches whose junction stayed
  double meanMoveMm = 0;            // of the moved branch points
};

VesselTree relocateJunctions(const VesselTree& tree, const JunctionSettings& settings = {}, JunctionReport* report = nullptr);

}  // namespace tc
