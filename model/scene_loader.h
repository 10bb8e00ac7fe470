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
  std::string dicomSeries;             // volumePath a DICOM folder: this series' UID (empty: the largest)
  // Empty: lps for .tre (ITK's frame); for .vtp, .swc and .vtk, which declare none, the frame
  // that puts the most points inside the volume (chooseFrame does so for any format).
  std::optional<TubesFrame> frame;
  bool chooseFrame = false;
  LoadLimits limits;
  ProgressFn progress;
};

struct LoadedScene {
  Scene scene;
  std::string name;                    // for titles and logs
  std::string title;                   // the same with file names only, for labels burned in
  TubesFrame frameUsed = TubesFrame::Lps;
  std::vector<std::string> warnings;   // e.g. the tree does not line up, with a suggestion
  std::string frameNote;               // which frame was chosen and why, when one was chosen
};

LoadedScene loadScene(const SceneRequest& request);

// The tree of `request.treePath` placed in the frame of the scene's volume (an anatomy made
// elsewhere, such as the TMIP of a flow study), with its frame chosen and its warnings as
// loadScene gives them. Throws InputError.
void addTree(LoadedScene& scene, const SceneRequest& request);

// Whether a tree file's format says its frame: a .tre is in ITK's lps; .vtp, .swc and .vtk say
// nothing, so their frame is chosen by how the tree lines up with the volume.
bool treeFormatDeclaresFrame(const std::string& treePath);

// The frame among lps/ras/vtk/index that puts the most centerline points inside the volume.
TubesFrame bestFrame(const VesselTree& tree, const Volume& volume, double* fractionInside = nullptr);

}  // namespace tc
