#pragma once
// The casts of every mode but plain MIP (which keeps its own fast kernels, selective_mip.h and
// block_mip.h): CVP, DVR, MIDA, opacity peeling, and MIP or any of them with loopback culling.
//  - Selective path: through every interval of the footprint's layer lists, nearest first
//    (the footprint must have layers); an interval too short for a sample gets one at its
//    middle, weighted by its length. Loopback: the first interval at least minThickness long
//    is the structure; only its last `distance` and what follows are cast.
//  - Block path: one interval, the box (the volume or the vessels') from the near plane.
//    Loopback: per sample, the mask (a mask volume or the intensity threshold) is the structure.
//    With bricks, space that cannot change a ray is jumped over, leaving every result the same.
// Samples are those of the MIP kernels: s_k = start + (k + 1/2) step, trilinear.
// `rayEndMm` (per pixel, empty for none: the depth of flow lines drawn first) ends each ray there;
// with loopback, a ray that ends inside the structure shows none of it (its back lies behind).
#include <span>
#include <cmath>

#include "renderer/camera.h"
#include "renderer/cast/box_replay.h"
#include "renderer/cast/min_max_bricks.h"
#include "renderer/modes/classification.h"
#include "renderer/projection/footprint.h"
#include "renderer/frame.h"
#include "model/vessel_tree.h"
#include "model/volume.h"
#include "renderer/modes/render_mode.h"
#include "renderer/sampling/volume_sampler.h"
#include "renderer/tile_pool.h"

namespace tc {

// What a composite cast needs besides the step: the mode, the constants derived from it for this
// volume, and the classifier (the colour modes).
struct CompositeSetup {
  const ModeSettings& mode;
  ModeConstants constants;
  const Classifier* classifier = nullptr;
  // Selective path: whose ids a pixel takes. Every: the vessel that holds the sample kept (the
  // frame's depth); Nearest: the nearest vessel. The colour is the union's either way.
  RayVessels naming = RayVessels::Every;
  // Block path: the volume's min-max bricks, to jump over what cannot change a ray (null: none).
  const MinMaxBricks* bricks = nullptr;
  // Block path with loopback and ray ends: the cast kept for replay while only the ends change
  // (box_replay.h; null: none).
  BoxReplay* replay = nullptr;
};

CastStats castSelectiveComposite(const Volume& volume, const VesselTree& tree, const Footprint& footprint, const Camera& camera,
                                 const CompositeSetup& setup, double stepVoxels, TilePool& pool, Frame& frame, std::span<const float> rayEndMm = {});
// `boxTree`: clip to this tree's box (with radii); null: the volume's box. `stride` > 1 casts only
// pixels whose x and y are multiples of it (references).
CastStats castBlockComposite(const Volume& volume, const VesselTree* boxTree, const Camera& camera, const CompositeSetup& setup,
                             double stepVoxels, TilePool& pool, Frame& frame, int stride = 1, std::span<const float> rayEndMm = {});

}  // namespace tc
