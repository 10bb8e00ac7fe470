#pragma once
// Scaling runs of the benchmark, on one scene: time against the number of centerline points
// (the tree resampled at 0.25x to 4x its median point spacing) and against the voxel count
// at a fixed tree (the volume resampled to 1x, 2x and 4x voxels per axis).
#include <string>

#include "bench_config.h"
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_scenes.h"

namespace tc {

struct ScalingRow {
  std::string kind;  // "points" or "voxels"
  BenchPath path = BenchPath::Selective;
  double factor = 1;
  std::uint64_t points = 0, voxels = 0;
  double medianMs = 0, projectMs = 0, castMs = 0, coveredPx = 0, samples = 0;
};

std::vector<ScalingRow> runScaling(const BenchScene& scene, int frames, int size, int threads);
nlohmann::ordered_json scalingJson(const std::vector<ScalingRow>& rows);

// A copy of the volume with k times the voxels per axis over the same box (trilinear).
Volume upsampled(const Volume& v, int k);

}  // namespace tc
