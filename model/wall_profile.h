#pragma once
// How the image falls off across a vessel's wall: the median value at multiples of the radius
// from the centerline, in the plane normal to the tangent, over the tree's points. It is the
// evidence for the fuzzy margin: the margin at which the profile has reached the background
// shows the lumen and its wall; a smaller one cuts the image at the segmentation's surface.
#include <span>
#include <vector>

#include "vessel_tree.h"
#include "volume.h"

namespace tc {

// The multiples the opening margin is judged on: inside, the wall, and 3 radii out for the
// background.
inline constexpr double kProfileMultiples[] = {0, 0.5, 0.75, 1, 1.25, 1.5, 1.75, 2, 2.5, 3};

struct WallProfile {
  std::vector<double> multiples;  // of the local radius
  std::vector<double> median;     // value (source units) at each multiple; NaN where nothing was sampled
  std::size_t samples = 0;        // points x rays that stayed inside the volume
};

// Samples every `stride`-th point of every vessel (its tangent from its neighbours), `rays`
// directions about it, at each multiple. A tree placed in the volume's frame (LPS mm).
WallProfile wallProfile(const Volume& volume, const VesselTree& tree, std::span<const double> multiples, int stride = 4, int rays = 8);

// The smallest multiple at which the profile has fallen to within `share` of the centre-to-
// outermost contrast above the outermost value (linear between multiples); NaN if the profile
// is flat or rises outwards (nothing vessel-like to frame).
double multipleReachingBackground(const WallProfile& profile, double share = 0.25);

// The fuzzy margin a scene opens with: the multiple at the wall's foot (three quarters of the
// contrast gone), plus a quarter of the radius of surroundings, within [1, 2.5] (the paper's
// range); 1.5 when the profile says nothing. Chosen on the real aorta and the BraVa angiogram
// (docs/rendering.md, "The opening margin").
double marginFromProfile(const WallProfile& profile);

}  // namespace tc
