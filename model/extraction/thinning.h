#pragma once
// 3D thinning of a binary mask to a one-voxel-wide skeleton that keeps its topology (26-connected
// object, 6-connected background): directional passes remove simple border voxels (Bertrand and
// Malandain's characterisation), each pass in order of the distance to the background in mm, so
// that with anisotropic voxels the skeleton stays on the medial axis in the world, not in index
// space. Line ends are kept, so branches keep their length.
#include <array>
#include <cstdint>
#include <vector>

#include "distance_map.h"
#include "extraction_control.h"

namespace tc {

// `mask` (1 inside, x fastest, dims n) is thinned in place. `distanceMm` gives the removal order
// (the same size as the mask).
void thin3d(std::vector<std::uint8_t>& mask, const std::array<std::int64_t, 3>& n, const DistanceMap& distanceMm,
            const ExtractionControl& control = {});

// Whether the voxel at the centre of a 3x3x3 neighbourhood (index x + 3 y + 9 z, centre 13, 1
// inside) can be removed without changing the topology.
bool isSimplePoint(const std::array<std::uint8_t, 27>& neighbourhood);

}  // namespace tc
