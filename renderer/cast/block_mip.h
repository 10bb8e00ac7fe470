#pragma once
// Block maximum intensity projection, the traditional rendering the paper compares against:
// every pixel's ray is sampled through a box (the whole volume, or the vessels' bounding box)
// at samples t_in + (k + 1/2) * step, trilinear in index space; the pixel keeps the maximum
// and the depth (mm from the eye) where it occurred. Rays start at the near plane.
//
// With min-max bricks, the samples of a brick whose largest value cannot beat the running
// maximum are skipped; the image is the same, bit for bit, as without them.
#include "renderer/camera.h"
#include "renderer/frame.h"
#include "renderer/cast/min_max_bricks.h"
#include "model/vessel_tree.h"
#include "model/volume.h"
#include "renderer/tile_pool.h"

namespace tc {

struct BlockMipOptions {
  double stepVoxels = 0.5;   // in units of the smallest voxel spacing
  bool vesselBox = false;    // clip to the tree's bounding box (with radii) instead of the volume
  int tileSize = 32;
  int stride = 1;            // cast only pixels whose x and y are multiples of this (references)
  bool refinePeak = true;    // sharpen each ray's maximum between samples (refinePeak)
};

// `bricks` may be null or empty (no skipping).
CastStats castBlockMip(const Volume& volume, const MinMaxBricks* bricks, const VesselTree* tree, const Camera& camera,
                       const BlockMipOptions& options, TilePool& pool, Frame& frame);

}  // namespace tc
