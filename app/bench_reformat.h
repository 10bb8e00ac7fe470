#pragma once
// The vessel views in the benchmark: each view of a scene's longest root-to-leaf path at one
// size, timed (median of repeats, the cursor moving along the path as a drag would), its thick
// slabs against the same slab sampled at a sixteenth of a voxel (the reference).
#include <nlohmann/json.hpp>

#include "bench_scenes.h"

namespace tc {

nlohmann::ordered_json runReformatBench(const BenchScene& scene, int size, int threads, int repeats);

}  // namespace tc
