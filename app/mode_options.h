#pragma once
// The command-line options of the rendering modes (render and view share them): --mode and its
// parameters, the transfer function, loopback culling.
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "model/scene.h"
#include "renderer/modes/render_mode.h"

namespace tc {

// The options bind straight into the settings; only what needs the scene (the transfer
// function) or a file (the mask) is kept as text until resolveModeOptions.
struct ModeOptions {
  ModeSettings settings;
  std::string transferFunction = "auto", transferFunctionOut, mask;
};

void addModeOptions(CLI::App& cmd, ModeOptions& o);

// The settings with the mask volume read (the transfer function stays unset). Throws InputError.
ModeSettings modeSettingsFrom(const ModeOptions& o);

// The same with the transfer function for `scene`: a file, a preset (cta, tof-mra, bone) or
// "auto" (fitted to the vessel voxels), loaded when a colour mode needs it or --tf-out asks.
ModeSettings resolveModeOptions(const ModeOptions& o, const Scene& scene);

}  // namespace tc
