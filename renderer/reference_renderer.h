#pragma once
// The brute-force reference for the selective path, written straight from the definitions:
// every primitive is tested for every pixel (no bounds, no bins, the thin-vessel rule always
// evaluated), and the MIP is sampled at a fine step (1/16 of the smallest voxel spacing by
// default). Tests and the benchmark compare the fast passes against it. `stride` > 1 renders
// every stride-th pixel in x and y only (the rest stay empty), for scenes too large to do all.
#include "renderer/camera.h"
#include "renderer/projection/footprint.h"
#include "renderer/frame.h"
#include "model/vessel_tree.h"
#include "model/volume.h"
#include "renderer/sampling/volume_sampler.h"
#include "renderer/tile_pool.h"

namespace tc {

struct ReferenceOptions {
  TubeSettings tubes;  // exact: no simplification
  // The definition: the maximum of the samples at the fine step, no refinement between them.
  SampleSettings sampling{1.0 / 16.0, false};
  int stride = 1;
};

// Fills both the footprint and the frame (as castSelectiveMip would).
void renderReferenceSelective(const Volume& volume, const VesselTree& tree, std::span<const std::uint8_t> visible,
                              const Camera& camera, const ReferenceOptions& options, TilePool& pool, Footprint& footprint,
                              Frame& frame);

// The footprint alone (no volume needed).
void referenceFootprint(const VesselTree& tree, std::span<const std::uint8_t> visible, const Camera& camera,
                        const TubeSettings& tubes, bool layers, int stride, TilePool& pool, Footprint& footprint);

}  // namespace tc
