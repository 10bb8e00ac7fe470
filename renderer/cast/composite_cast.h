#pragma once
// The casts of every mode but plain MIP (which keeps its own fast kernels, selective_mip.h and
// block_mip.h): CVP, DVR, MIDA, opacity peeling, and MIP or any of them with loopback culling.
//  - Selective path: through every interval of the footprint's layer lists, nearest first
//    (the footprint must have layers); an interval too short for a sample gets one at its
//    middle, weighted by its length. Loopback: the first interval at least minThickness long
//    is the structure; only its last `distance` and what follows are cast.
//  - Block path: one interval, the box (the volume or the vessels') from the near plane.
//    Loopback: per sample, the mask (a mask volume or the intensity threshold) is the structure.
// Samples are those of the MIP kernels: s_k = start + (k + 1/2) step, trilinear.
#include <cmath>

#include "renderer/camera.h"
#include "renderer/modes/classification.h"
#include "renderer/projection/footprint.h"
#include "renderer/frame.h"
#include "model/vessel_tree.h"
#include "model/volume.h"
#include "renderer/modes/render_mode.h"
#include "renderer/tile_pool.h"

namespace tc {

struct CompositeCast {
  ModeSettings mode;
  const Classifier* classifier = nullptr;  // needed by the colour modes
  double stepVoxels = 0.5;
  int tileSize = 32;
  // Resolved by resolveModeConstants (stored units, mm):
  float cvpThresholdStored = 0;
  float loopbackThresholdStored = 0;
  double loopbackDistanceMm = 1;
  // Block path only.
  bool vesselBox = false;
  int stride = 1;
};

// Fills the derived constants of `cast` from its mode and the volume (the CVP threshold, the
// loopback threshold (the volume's median unless given) and distance (a voxel diagonal)).
// `volumeMedian` (value units) saves a pass over the voxels when the caller has it; NaN: computed
// here when loopback needs it.
void resolveModeConstants(const Volume& volume, CompositeCast& cast, double volumeMedian = std::nan(""));

CastStats castSelectiveComposite(const Volume& volume, const VesselTree& tree, const Footprint& footprint, const Camera& camera,
                                 const CompositeCast& cast, TilePool& pool, Frame& frame);
CastStats castBlockComposite(const Volume& volume, const VesselTree* tree, const Camera& camera, const CompositeCast& cast,
                             TilePool& pool, Frame& frame);

}  // namespace tc
