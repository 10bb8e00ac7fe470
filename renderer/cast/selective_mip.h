#pragma once
// The cast pass of the selective path: only pixels with a footprint cast a ray, and only through
// vessels: every vessel on the ray (sampling.vessels, the default; needs the footprint's
// intervals) or the nearest one's interval [tIn, tOut] (the paper). MIP value and the depth of
// the maximum, plus the vessel id and point id of the vessel that holds it (the nearest rule:
// the footprint's). `rayEndMm` (per pixel, empty for none) ends each ray there: nothing behind
// it is sampled. Samples outside the volume are skipped: a vessel
// outside the image keeps its ids (it can be picked) but has no value (NaN).
#include <span>
#include "renderer/camera.h"
#include "renderer/projection/footprint.h"
#include "renderer/frame.h"
#include "model/vessel_tree.h"
#include "model/volume.h"
#include "renderer/sampling/volume_sampler.h"
#include "renderer/tile_pool.h"

namespace tc {

CastStats castSelectiveMip(const Volume& volume, const VesselTree& tree, const Footprint& footprint, const Camera& camera,
                           const SampleSettings& sampling, TilePool& pool, Frame& frame, std::span<const float> rayEndMm = {});

}  // namespace tc
