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
#include "renderer/lines/line_image.h"
#include "renderer/lines/line_raster.h"
#include "renderer/modes/render_mode.h"

namespace tc {

struct FlowOptions {
  VelocitySources sources;
  std::vector<std::string> magnitude;
  int particles = 2000;
  double density = std::numeric_limits<double>::quiet_NaN();  // per cm^3 instead of a count
  int phase = 0;
  double trailMs = 200, vortexTurns = 1.0;
  double seedThreshold = std::numeric_limits<double>::quiet_NaN();
  bool hideLaminar = false, linesInFront = false;
  std::string seedMask, linesOut;
  LineStyle style;
  std::uint64_t seed = 1;

  bool given() const { return !sources.fields.empty() || !sources.vx.empty() || !sources.vy.empty() || !sources.vz.empty(); }
};

void addFlowOptions(CLI::App& cmd, FlowOptions& o);

// The field, read with progress on stderr. Throws InputError.
VelocityField readFlowField(const FlowOptions& o);

// The anatomy when no volume is given: the TMIP of the magnitude images, else of the speed.
LoadedScene flowAnatomyScene(const FlowOptions& o, const VelocityField& field);

// Where particles are seeded: --seed-mask, else the anatomy above --seed-threshold, else above
// the first value the transfer function does not make transparent (the automatic one for MIP and
// CVP), so that no particle starts where the anatomy is not drawn. `how` says which.
FlowMask particleMask(const FlowOptions& o, const Scene& scene, const ModeSettings& mode, std::string& how);

// The particles run for a cycle (a steady field: four trails) up to the phase asked for, and
// their trails then.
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
