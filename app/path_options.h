#pragma once
// The options that name a path along the tree, shared by `reformat` and `measure`: the scene,
// the picked vessel and point, an optional second pick, and the resampling step.
#include <string>

#include <CLI/CLI.hpp>

#include "model/scene_loader.h"
#include "renderer/reformat/vessel_path.h"

namespace tc {

struct PathOptions {
  std::string volume, tubes, frame;
  int vessel = 0, point = -1, toVessel = -1, toPoint = -1;
  double stepMm = 0;  // 0: a quarter of the smallest voxel spacing
};

void addPathOptions(CLI::App& cmd, PathOptions& o);

struct LoadedPath {
  LoadedScene loaded;
  VesselPath path;
};

// Loads the scene and builds the path. Throws InputError for a bad vessel or point id, and for
// a path that lies mostly outside the volume (naming how much is inside and the frame used).
LoadedPath loadPath(const PathOptions& o);

}  // namespace tc
