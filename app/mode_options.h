#pragma once
// The command-line options of the rendering modes (render and view share them): --mode and its
// parameters, the transfer function, loopback culling.
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "model/phantom.h"
#include "renderer/modes/render_mode.h"

namespace tc {

struct ModeOptions {
  std::string mode = "mip", transferFunction = "auto", transferFunctionOut, mask;
  double cvpThreshold = std::nan(""), cvpFraction = 0.4, gamma = 0.0, peelRise = 0.1, peelFall = 0.05, earlyTermination = 0.99;
  double loopbackDistance = std::nan(""), minThickness = 0.0, maskThreshold = std::nan("");
  int peelLayers = 1;
  bool preIntegrated = false, shading = false, loopback = false;
};

void addModeOptions(CLI::App& cmd, ModeOptions& o);

// Everything but the transfer function (which needs the scene); the mask volume is read here.
// Throws InputError.
ModeSettings modeSettingsFrom(const ModeOptions& o);

// The same with the transfer function for `scene`: a file, a preset (cta, tof-mra, bone) or
// "auto" (fitted to the vessel voxels), loaded when a colour mode needs it or --tf-out asks.
ModeSettings resolveModeOptions(const ModeOptions& o, const Scene& scene);

}  // namespace tc
