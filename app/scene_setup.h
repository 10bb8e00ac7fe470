#pragma once
// Loading the scene a subcommand names: volume and tree paths, the tree's frame (lps, ras,
// vtk, index, auto, or empty for the format's own), progress on a terminal, warnings and the frame
// chosen printed to stderr.
#include <string>

#include "model/scene_loader.h"
#include "renderer/view_defaults.h"
#include "ui/flow_setup.h"

namespace tc {

inline constexpr const char* kTubesFrameHelp =
    "Frame of the tree's points: lps, ras, vtk, index or auto (default: lps for .tre; auto for .vtp, .swc and .vtk, which declare none)";

LoadedScene loadSceneForCommand(const std::string& volumePath, const std::string& treePath, const std::string& frame);
// A tree (none if `treePath` is empty) placed in an anatomy made without a file, such as a
// flow study's TMIP, with its notes printed as loadSceneForCommand prints them.
void addTreeForCommand(LoadedScene& loaded, const std::string& treePath, const std::string& frame);
// What a command shows: with a velocity field (`field` not null) and no volume, the flow's
// anatomy (flowAnatomyScene) with the tree if one is given; else the files.
LoadedScene loadCommandScene(const std::string& volumePath, const std::string& treePath, const std::string& frame, const FlowSetup& flow,
                             const VelocityField* field);

}  // namespace tc
