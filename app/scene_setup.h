#pragma once
// Loading the scene a subcommand names: volume and tree paths, the tree's frame (lps, ras,
// vtk, index or auto), progress on a terminal, warnings printed to stderr.
#include <string>

#include "model/scene_loader.h"
#include "renderer/view_defaults.h"

namespace tc {

LoadedScene loadSceneForCommand(const std::string& volumePath, const std::string& treePath, const std::string& frame);

}  // namespace tc
