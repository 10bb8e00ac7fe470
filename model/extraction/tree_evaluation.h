#pragma once
// How well an extracted tree matches a truth tree, with the measures of the Rotterdam coronary
// centreline evaluation: both centrelines resampled finely; a truth point is found when the
// extracted centreline passes within the truth radius there, an extracted point is right when it
// lies within the truth radius of the truth centreline. OV = (found + right) / (all truth + all
// extracted points). Distances and radius errors are over the right extracted points.
#include <string>

#include "../vessel_tree.h"

namespace tc {

struct TreeEvaluation {
  double overlap = 0;            // OV, 0..1
  double truthFound = 0;         // share of truth points found
  double extractedRight = 0;     // share of extracted points right
  double meanDistanceMm = 0;     // extracted points to the truth centreline
  double meanRadiusError = 0;    // |r - r_truth| / r_truth
  double meanRadiusRatio = 0;    // r / r_truth: above 1, radii too large
  int truthBranchPoints = 0, branchPointsFound = 0;
  std::string toString() const;
};

// Truth points with a radius under `minRadiusMm` are left out (and extracted points matched to
// them), as thin vessels are judged apart. `stepMm` is the resampling step. A truth branch point
// is found when an extracted branch point lies within max(its radius, 2 x stepMm).
TreeEvaluation evaluateTree(const VesselTree& extracted, const VesselTree& truth, double minRadiusMm, double stepMm);

}  // namespace tc
