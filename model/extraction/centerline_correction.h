#pragma once
// Centerline correction (section 3.2.1 of the vessel-visualization paper, equation 1): at every
// point of a vessel, rays in the plane normal to the tangent find the wall (where the intensity
// falls halfway from the centre's value to the background's); the point moves to the centre of
// the hitpoints, each weighted by the distances to its two neighbours,
//   N = sum_i P_i (d_{i-1} + d_i) / (2 sum_i d_i),
// and its radius becomes that of the circle with the hitpoint polygon's area. Points where too
// few rays meet a wall keep their place and radius. The result is smoothed (moving averages).
#include <limits>

#include "../vessel_tree.h"
#include "../volume.h"

namespace tc {

struct CorrectionSettings {
  int rays = 16;
  int iterations = 2;
  double reachRadii = 3.0;   // rays run up to this x the point's radius (plus two voxels)
  double backgroundValue = std::numeric_limits<double>::quiet_NaN();  // NaN: the volume's median
};

struct CorrectionReport {
  double meanMoveMm = 0, maxMoveMm = 0;
  std::size_t corrected = 0, kept = 0;  // points moved, points left (too few hitpoints)
};

VesselTree correctCenterlines(const VesselTree& tree, const Volume& volume, const CorrectionSettings& settings = {},
                              CorrectionReport* report = nullptr);

}  // namespace tc
