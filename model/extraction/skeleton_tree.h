#pragma once
// A one-voxel skeleton made into a vessel tree: its voxels joined by 26-adjacency, a spanning
// tree grown widest way first from the voxel nearest each root point (cycles broken at their
// thinnest edge, in the middle where many tie), and from the thickest end
// of every part no root point reaches (one root vessel each), spurs shorter than the
// radius where they leave pruned, then vessels: from the root the longest path continues a
// vessel and every other branch starts a child vessel at its branch point. The radius at each
// point comes from the distance map.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "../vessel_tree.h"
#include "../volume.h"
#include "distance_map.h"

namespace tc {

struct SkeletonTreeSettings {
  double spurFactor = 1.0;     // prune end branches shorter than this x the radius where they leave
  int smoothingPasses = 2;     // moving averages of three points over each vessel (ends kept)
  double minTreeLengthMm = 1.0;  // parts of the skeleton shorter than this are left out (specks)
  // A cycle cut where its widths tie moves to the middle of the tied run (skeleton_tree.cpp);
  // cycles of at most 2 x smallLoopSteps + 1 edges (the 26-neighbourhood's own) stay.
  bool centreTiedCuts = true;
  std::size_t smallLoopSteps = 4;
};

// `grid` gives the geometry (its voxels are not read). `distanceMm` is insideDistanceMm of the
// mask the skeleton came from. Throws InputError("no vessels found") for an empty skeleton.
VesselTree skeletonToTree(const Volume& grid, const std::vector<std::uint8_t>& skeleton, const DistanceMap& distanceMm,
                          const std::vector<glm::dvec3>& rootsMm, const SkeletonTreeSettings& settings = {});

}  // namespace tc
