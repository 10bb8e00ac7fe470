#pragma once
// Block maximum intensity projection, the traditional rendering the paper compares against:
// every pixel's ray is sampled through a box (the whole volume, or the vessels' bounding box)
// at samples t_in + (k + 1/2) * step, trilinear in index space; the pixel keeps the maximum
// and the depth (mm from the eye) where it occurred. Rays start at the near plane.
//
// With min-max bricks, the samples of a brick whose largest value cannot beat the running
// maximum are skipped; the image is the same, bit for bit, as without them.
#include <span>
#include "renderer/camera.h"
#include "renderer/frame.h"
#include "renderer/cast/min_max_bricks.h"
#include "model/vessel_tree.h"
#include "model/volume.h"
#include "renderer/sampling/volume_sampler.h"
#include "renderer/tile_pool.h"

namespace tc {

// `bricks` may be null or empty (no skipping). `boxTree`: clip to this tree's box (with radii);
// null: the volume's box. `stride` > 1 casts only pixels whose x and y are multiples of it
// (references). `rayEndMm` (per pixel, empty for none) ends each ray there.
CastStats castBlockMip(const Volume& volume, const MinMaxBricks* bricks, const VesselTree* boxTree, const Camera& camera,
                       const SampleSettings& sampling, TilePool& pool, Frame& frame, int stride = 1, std::span<const float> rayEndMm = {});

}  // namespace tc
