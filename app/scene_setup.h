#pragma once
// Loading the scene a subcommand names: volume and tree paths, the tree's frame (lps, ras,
// vtk, index, auto, or empty for the format's own), progress on a terminal, warnings and the frame
// chosen printed to stderr.
#include <string>

#include "model/scene_loader.h"
#include "renderer/view_defaults.h"

namespace tc {

inline constexpr const char* kTubesFrameHelp =
    "Frame of the tree's points: lps, ras, vtk, index or auto (default: lps for .tre; auto for .vtp, .swc and .vtk, which declare none)";

LoadedScene loadSceneForCommand(const std::string& volumePath, const std::string& treePath, const std::string& frame);

}  // namespace tc
