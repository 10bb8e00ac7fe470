#pragma once
// The flow options of `render` (and what the window opens with): the velocity field, the
// anatomy it is shown in (a volume, the TMIP of magnitude images, or the TMIP of the speed),
// the particles and their trails, and how the lines meet the volume rendering.
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "model/flow/flow_lines.h"
#include "model/flow/flow_mask.h"
#include "model/flow/particles.h"
#include "model/flow/velocity_io.h"
#include "model/scene_loader.h"
#include "ui/flow_setup.h"
#include "renderer/lines/line_image.h"
#include "renderer/lines/line_raster.h"
#include "renderer/modes/render_mode.h"

namespace tc {

// The window's flow setup, and what only a still frame needs: the phase and the lines' file.
struct FlowOptions : FlowSetup {
  int phase = 0;
  std::string linesOut;
};

// `stillFrame`: also the options of one frame (--phase, --lines-out), which `render` has and
// the window (which plays the phases) has not.
void addFlowOptions(CLI::App& cmd, FlowOptions& o, bool stillFrame);

// The field, read with progress on stderr. Throws InputError.
VelocityField readFlowField(const FlowOptions& o);

// The particles run for a trail's length up to the phase asked for, and their trails then.
struct FlowRun {
  std::unique_ptr<ParticleSystem> particles;
  FlowLines lines;
};
FlowRun runParticles(const FlowOptions& o, const VelocityField& field, FlowMask mask);

}  // namespace tc

namespace tc {

// The lines of a frame: the particles' trails drawn for `camera` (their depth ends the rays
// unless the lines are drawn in front).
struct FlowFrame {
  FlowRun run;
  LineImage image;
  LineStats stats;
  std::string maskHow;
  double particlesMs = 0;
  std::span<const float> rayEnds(bool inFront) const { return inFront ? std::span<const float>() : std::span<const float>(image.depthMm); }
};
FlowFrame drawFlow(const FlowOptions& o, const VelocityField& field, const Scene& scene, const ModeSettings& mode, const Camera& camera, TilePool& pool);
// One line for the log: particles, lines, classes, timings.
std::string flowSummary(const FlowFrame& f);

}  // namespace tc
