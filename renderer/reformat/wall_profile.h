#pragma once
// The vessel wall's densities from intensity profile volumes (case study 6.2 of the
// vessel-visualization paper, step 2): (a) the longest non-branching segment of the tree,
// (b) its centreline as the skeleton, (c) at each centreline sample n rays perpendicular to it,
// (d) the intensities along them, one slice of the IPV per sample. Each slice is smoothed
// (Gaussian) and differentiated (Sobel) along the rays; on every ray the wall is the plateau
// between the two falling edges (blood to wall, wall to fat): its samples' mean d_i and spread
// sigma_i, weighted w_i by the edges' strength. The paper's weighted mean (equation 12) is taken
// as a weighted median, and sigma_wall as the rays' spread about it (from the weighted median
// absolute deviation) with the samples' own: where the wall is thinner than the blur, a ray's
// plateau holds blood or fat, and the plain weighted moments were 112 +- 102 HU on the coronary
// phantom (wall 120 HU) against 118 +- 34 robustly. (Equation 13 as printed gives the error of
// the mean, too narrow for an interval of densities.)
#include "model/vessel_histogram.h"
#include "model/volume.h"
#include "vessel_path.h"

namespace tc {

struct WallEstimate {
  double mu = 0, sigma = 0;
  int rays = 0;        // rays whose wall was found
  double segmentMm = 0;  // the length of the segment used
  bool ok = false;
};

struct WallSettings {
  int raysPerSample = 8;
  double reachRadii = 3.0;  // rays run to this x the radius, plus 2 mm
  double stepMm = 0.05;
};

// The longest stretch of a vessel between branch points (its ends or where children leave).
std::vector<TubePoint> longestUnbranchedSegment(const VesselTree& tree);

WallEstimate estimateWall(const Volume& volume, const VesselTree& tree, const WallSettings& settings = {});

}  // namespace tc
