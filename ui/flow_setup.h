#pragma once
// What flow is shown with, for the window and `render` alike: the velocity field's files, the
// anatomy it is shown in (a volume, the TMIP of magnitude images, or the TMIP of the speed),
// where particles are seeded, and the particles' and lines' settings.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "model/flow/flow_mask.h"
#include "model/flow/particles.h"
#include "model/flow/velocity_io.h"
#include "model/scene_loader.h"
#include "model/transfer_function.h"
#include "renderer/lines/line_raster.h"

namespace tc {

struct FlowSetup {
  VelocitySources sources;
  std::vector<std::string> magnitude;
  std::string seedMask;
  double seedThreshold = std::numeric_limits<double>::quiet_NaN();
  int particles = 2000;
  double density = std::numeric_limits<double>::quiet_NaN();  // per cm^3 instead of a count
  double trailMs = 100, vortexTurns = 1.0;
  bool hideLaminar = false, linesInFront = false;
  LineStyle style;
  std::uint64_t seed = 1;

  bool given() const { return !sources.fields.empty() || !sources.vx.empty() || !sources.vy.empty() || !sources.vz.empty(); }
  std::string firstFile() const;
};

// The anatomy when no volume is given: the TMIP of the magnitude images, else of the speed.
LoadedScene flowAnatomyScene(const FlowSetup& o, const VelocityField& field);

// Where particles are seeded: the seed mask, else the anatomy above the seed threshold, else
// above the first value `tf` does not make wholly transparent (section 2.1 of the loopback
// paper: no particle starts where the anatomy is not drawn). `how` says which. Throws InputError.
FlowMask particleMask(const FlowSetup& o, const Scene& scene, const TransferFunction& tf, std::string& how);

ParticleOptions particleOptionsFor(const FlowSetup& o, const FlowMask& mask);

}  // namespace tc
