#pragma once
// Block maximum intensity projection, the traditional rendering the paper compares against:
// every pixel's ray is sampled through a box (the whole volume, or the vessels' bounding box)
// at samples t_in + (k + 1/2) * step, trilinear in index space; the pixel keeps the maximum
// and the depth (mm from the eye) where it occurred.
#include "camera.h"
#include "frame.h"
#include "model/vessel_tree.h"
#include "model/volume.h"

namespace tc {

struct BlockMipOptions {
  double stepVoxels = 0.5;   // in units of the smallest voxel spacing
  bool vesselBox = false;    // clip to the tree's bounding box (with radii) instead of the volume
  int threads = 0;           // 0: all cores
  int tileSize = 32;
};

CastStats castBlockMip(const Volume& volume, const VesselTree* tree, const Camera& camera, const BlockMipOptions& options,
                       Frame& frame);

}  // namespace tc
