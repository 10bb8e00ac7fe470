#pragma once
// The ITK filters on masks that the MRA mask and bone removal use, behind plain types (ITK stays
// in mask_filters.cpp). Masks are one byte per voxel on a volume's grid (x fastest), 1 inside.
#include <cstdint>
#include <functional>
#include <vector>

#include "../volume.h"
#include "image_filters.h"

namespace tc {

// The connected components of a mask (26-connected) of at least `minVoxels` voxels, each as its
// index bounding box; `choose` gets them all and returns a flag per component. Returns the mask
// of the chosen ones and how many there were before choosing. The mask is taken (ITK reads it in
// place and it is freed once labelled); the labels stay inside, in two bytes a voxel unless there
// are more than 65,535 components: a brain-sized mask has no room for a second copy.
struct ComponentBox {
  glm::dvec3 lo{0.0}, hi{0.0};  // voxel indices, inclusive
};
struct ChosenComponents {
  VoxelMask mask;
  std::uint32_t components = 0, chosen = 0;
};
ChosenComponents chooseComponents(const Volume& grid, VoxelMask mask, std::uint64_t minVoxels,
                                  const std::function<std::vector<char>(const std::vector<ComponentBox>&)>& choose);

// The mask with its holes filled: background not connected to the volume's border (face
// connectivity), such as a bone's marrow inside its cortex.
VoxelMask fillHoles(const Volume& grid, const VoxelMask& mask);

// A 3x3x3 (box) dilation of a mask.
VoxelMask dilateBox(const Volume& grid, const VoxelMask& mask);

}  // namespace tc
