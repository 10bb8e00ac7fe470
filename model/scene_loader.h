#pragma once
// One place that turns command-line inputs into a scene: a volume, optionally a tree placed in
// the volume's world frame, or the built-in phantom when no files are given.
#include <optional>
#include <string>
#include <vector>

#include "io/volume_io.h"
#include "phantom.h"
#include "tubes_frame.h"

namespace tc {

struct SceneRequest {
  std::string volumePath;              // empty: the built-in phantom
  std::string treePath;                // empty: no tree (or the phantom's)
  std::optional<TubesFrame> frame;     // empty: as the file says, else lps
  LoadLimits limits;
  ProgressFn progress;
};

struct LoadedScene {
  Scene scene;
  std::string name;                    // for titles and logs
  TubesFrame frameUsed = TubesFrame::Lps;
  std::vector<std::string> warnings;   // e.g. the tree does not line up, with a suggestion
};

LoadedScene loadScene(const SceneRequest& request);

// The frame among lps/ras/vtk/index that puts the most centerline points inside the volume.
TubesFrame bestFrame(const VesselTree& tree, const Volume& volume, double* fractionInside = nullptr);

}  // namespace tc
