#pragma once
// The ITK filters on masks that the MRA mask and bone removal use, behind plain types (ITK stays
// in mask_filters.cpp). Masks are one byte per voxel on a volume's grid (x fastest), 1 inside.
#include <cstdint>
#include <vector>

#include "../volume.h"
#include "image_filters.h"

namespace tc {

// Connected components of a mask (26-connected), relabelled by size: 1 is the largest, 0 the
// background; components of fewer than `minVoxels` voxels are dropped (labelled 0).
struct Components {
  std::vector<std::uint32_t> labels;  // per voxel
  std::uint32_t count = 0;            // labels 1..count
};
Components labelComponents(const Volume& grid, const VoxelMask& mask, std::uint64_t minVoxels);

// The mask with its holes filled: background not connected to the volume's border (face
// connectivity), such as a bone's marrow inside its cortex.
VoxelMask fillHoles(const Volume& grid, const VoxelMask& mask);

// A 3x3x3 (box) dilation of a mask.
VoxelMask dilateBox(const Volume& grid, const VoxelMask& mask);

}  // namespace tc
