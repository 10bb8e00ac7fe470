#include "ui/flow_setup.h"

#include <cmath>
#include <cstdio>

#include "model/flow/tmip.h"
#include "model/input_error.h"
#include "model/io/volume_io.h"
#include "model/tree_rasterizer.h"

namespace tc {

std::string FlowSetup::firstFile() const {
  if (!sources.fields.empty()) return sources.fields.front();
  return sources.vx.empty() ? std::string() : sources.vx.front();
}

LoadedScene flowAnatomyScene(const FlowSetup& o, const VelocityField& field) {
  LoadedScene s;
  const std::string first = o.firstFile();
  if (!o.magnitude.empty()) {
    s.scene.volume = magnitudeTmip(o.magnitude, &field.grid);
    s.name = "TMIP of " + o.magnitude.front();
    s.title = "TMIP of " + o.magnitude.front().substr(o.magnitude.front().rfind('/') + 1);
  } else {
    s.scene.volume = speedTmip(field);
    s.name = "TMIP of the speed of " + first;
    s.title = "TMIP of the speed of " + first.substr(first.rfind('/') + 1);
  }
  return s;
}

namespace {

// The voxels of `grid` inside the tree's solids (occupancy over half): with a tree, the
// anatomy drawn is that inside its tubes, and the transfer function fitted to the vessels may
// leave nothing transparent.
std::vector<std::uint8_t> insideTubes(const Volume& grid, const VesselTree& tree) {
  Volume tubes = withGridOf(grid);
  AngiogramStyle plain;
  plain.tissue = 0;
  plain.blood = 1000;
  plain.noiseSigma = 0;
  plain.biasAmplitude = 0;
  plain.blurVoxels = 0.25;
  rasterizeAngiogram(tubes, tree, plain);
  std::vector<std::uint8_t> in(tubes.voxelCount());
  const auto v = tubes.stored();
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = v[i] >= 500;
  return in;
}

// The lowest value a transfer function does not make wholly transparent.
double firstVisibleValue(const TransferFunction& tf) {
  if (tf.kind == TransferFunction::Kind::TwoD) {
    double lo = INFINITY;
    for (const Widget2D& w : tf.widgets)
      if (w.opacity > 0) lo = std::min(lo, w.valueLo);
    return lo;
  }
  for (std::size_t k = 0; k < tf.points.size(); ++k)
    if (tf.points[k].opacity > 0) return k == 0 ? -INFINITY : tf.points[k - 1].value;
  return INFINITY;
}

}  // namespace

FlowMask particleMask(const FlowSetup& o, const Scene& scene, const TransferFunction& tf, std::string& how) {
  FlowMask mask;
  if (!o.seedMask.empty()) {
    mask = FlowMask::above(readVolume(o.seedMask), 0.5);
    how = o.seedMask;
  } else {
    double t = o.seedThreshold;
    if (std::isnan(t)) t = firstVisibleValue(tf);
    mask = FlowMask::above(scene.volume, t);
    char text[96];
    std::snprintf(text, sizeof text, "the anatomy above %.6g", t);
    how = text;
    if (!scene.tree.empty() && std::isnan(o.seedThreshold)) {
      mask = mask.within(insideTubes(scene.volume, scene.tree));
      how += " inside the vessel tree";
    }
  }
  if (mask.empty()) throw InputError((o.seedMask.empty() ? std::string("--seed-threshold") : o.seedMask) + ": no voxel to seed particles in (" + how + ")");
  return mask;
}

ParticleOptions particleOptionsFor(const FlowSetup& o, const FlowMask& mask) {
  ParticleOptions p;
  p.count = std::isnan(o.density) ? o.particles : particlesForDensity(mask, o.density);
  p.trailMs = o.trailMs;
  p.vortexTurns = o.vortexTurns;
  p.seed = o.seed;
  return p;
}

}  // namespace tc
