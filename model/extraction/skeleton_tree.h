#pragma once
// A one-voxel skeleton made into a vessel tree: its voxels joined by 26-adjacency, a spanning
// tree grown from the voxel nearest the root point (cycles broken), spurs shorter than the
// radius where they leave pruned, then vessels: from the root the longest path continues a
// vessel and every other branch starts a child vessel at its branch point. The radius at each
// point comes from the distance map.
#include <array>
#include <cstdint>
#include <vector>

#include "../vessel_tree.h"
#include "../volume.h"

namespace tc {

struct SkeletonTreeSettings {
  double spurFactor = 1.0;     // prune end branches shorter than this x the radius where they leave
  int smoothingPasses = 2;     // moving averages of three points over each vessel (ends kept)
};

// `grid` gives the geometry (its voxels are not read). `distanceMm` is insideDistanceMm of the
// mask the skeleton came from. Throws InputError("no vessels found") for an empty skeleton.
VesselTree skeletonToTree(const Volume& grid, const std::vector<std::uint8_t>& skeleton, const std::vector<float>& distanceMm,
                          const glm::dvec3& rootMm, const SkeletonTreeSettings& settings = {});

}  // namespace tc
