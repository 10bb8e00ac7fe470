#include "flow_options.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <unistd.h>

#include "cli_enum.h"
#include "model/flow/tmip.h"
#include "model/input_error.h"
#include "model/io/volume_io.h"
#include "model/transfer_presets.h"

namespace tc {

void addFlowOptions(CLI::App& cmd, FlowOptions& o, bool stillFrame) {
  cmd.add_option("--flow", o.sources.fields, "Velocity field: a 3-component image per phase (.mha .nii .nrrd, or one 4D image of every phase) or legacy VTK VECTORS")
      ->expected(1, -1);
  cmd.add_option("--vx", o.sources.vx, "Velocity x component, an image per phase (or one 4D image)")->expected(1, -1);
  cmd.add_option("--vy", o.sources.vy, "Velocity y component")->expected(1, -1);
  cmd.add_option("--vz", o.sources.vz, "Velocity z component")->expected(1, -1);
  addEnumOption(cmd, "--velocity-unit", o.sources.unit,
                {{"m/s", VelocityUnit::MetresPerSecond}, {"cm/s", VelocityUnit::CentimetresPerSecond}, {"mm/s", VelocityUnit::MillimetresPerSecond}},
                "Unit of the velocity components (no common header says)");
  cmd.add_option("--phase-ms", o.sources.phaseMs, "Interval between phases in ms (default: a 4D image's 4th spacing)")->check(CLI::Range(1e-3, 1e5));
  cmd.add_option("--magnitude", o.magnitude, "Magnitude images (one per phase or one 4D): the anatomy is their TMIP (default: the TMIP of the speed)")
      ->expected(1, -1);
  cmd.add_option("--particles", o.particles, "Particles")->check(CLI::Range(0, 1000000))->capture_default_str();
  cmd.add_option("--particle-density", o.density, "Particles per cm^3 of the seed mask (instead of --particles)")->check(CLI::Range(0.0, 1e6));
  if (stillFrame) cmd.add_option("--phase", o.phase, "The phase shown (0-based)")->check(CLI::Range(0, 100000))->capture_default_str();
  cmd.add_option("--trail-ms", o.trailMs, "Trail length behind each particle in ms")->check(CLI::Range(0.0, 1e5))->capture_default_str();
  cmd.add_option("--vortex-turns", o.vortexTurns, "A path line that has turned this many full turns is a vortex")->check(CLI::Range(0.01, 100.0))->capture_default_str();
  cmd.add_flag("--hide-laminar", o.hideLaminar, "Draw only the vortex lines");
  addEnumOption(cmd, "--line-colour", o.style.colour, {{"speed", LineColour::Speed}, {"class", LineColour::Class}},
                "Colour lines by speed, or by class (vortex red, laminar green)");
  cmd.add_option("--line-width", o.style.widthPx, "Line width in pixels")->check(CLI::Range(0.5, 32.0))->capture_default_str();
  cmd.add_flag("--lines-in-front", o.linesInFront, "Draw the lines over the picture (as in front of a MIP) instead of inside the anatomy");
  cmd.add_option("--seed-mask", o.seedMask, "Seed particles where this mask is >= 0.5 (default: where the anatomy is not transparent)");
  cmd.add_option("--seed-threshold", o.seedThreshold, "Seed particles where the anatomy exceeds this value");
  cmd.add_option("--particle-seed", o.seed, "Random seed of the particles")->capture_default_str();
  if (stillFrame) cmd.add_option("--lines-out", o.linesOut, "Write the path lines as VTK XML polylines (.vtp) with speed, time and class");
}

VelocityField readFlowField(const FlowOptions& o) {
  const bool tty = isatty(STDERR_FILENO);
  const ProgressFn progress = [tty](double f) {
    if (tty) std::fprintf(stderr, "\rreading the velocity field: %3.0f %%", 100 * f);
  };
  VelocityField f = readVelocityField(o.sources, {}, progress);
  if (tty) std::fprintf(stderr, "\n");
  if (f.nonFiniteCount) std::fprintf(stderr, "tubecast: warning: %llu NaN or infinite velocity components read as zero\n", static_cast<unsigned long long>(f.nonFiniteCount));
  if (o.phase >= static_cast<int>(f.phases.size()))
    throw InputError("--phase " + std::to_string(o.phase) + ": the field has " + std::to_string(f.phases.size()) + " phase" + (f.phases.size() == 1 ? "" : "s"));
  return f;
}

FlowRun runParticles(const FlowOptions& o, const VelocityField& field, FlowMask mask) {
  const ParticleOptions p = particleOptionsFor(o, mask);
  // A trail's length before the phase, so that the trails are full (the class looks further
  // back along each path line by itself).
  const double end = field.steady() ? 0 : o.phase * field.phaseMs;
  const double history = o.trailMs;
  FlowRun run;
  run.particles = std::make_unique<ParticleSystem>(field, std::move(mask), p, end - history);
  run.particles->advanceTo(end);
  run.particles->trails(run.lines, o.hideLaminar);
  return run;
}

}  // namespace tc

namespace tc {

FlowFrame drawFlow(const FlowOptions& o, const VelocityField& field, const Scene& scene, const ModeSettings& mode, const Camera& camera, TilePool& pool) {
  FlowFrame f;
  const auto t0 = std::chrono::steady_clock::now();
  const TransferFunction tf = mode.transferFunction ? *mode.transferFunction : defaultTransferFunction(scene.volume, scene.tree);
  f.run = runParticles(o, field, particleMask(o, scene, tf, f.maskHow));
  f.particlesMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!o.linesOut.empty()) writeLinesVtp(o.linesOut, f.run.lines);
  f.stats = rasterizeLines(f.run.lines, camera, o.style, pool, f.image);
  return f;
}

std::string flowSummary(const FlowFrame& f) {
  const ParticleSystem& p = *f.run.particles;
  std::size_t vortex = 0;
  for (std::size_t i = 0; i < p.count(); ++i) vortex += p.classOf(i) == FlowClass::Vortex;
  char s[320];
  std::snprintf(s, sizeof s, "flow: %zu particles seeded in %s, %zu lines drawn (%zu of the particles vortex), step %.3g ms, at %.1f ms; particles %.1f ms, lines %.1f ms (%llu segments)",
                p.count(), f.maskHow.c_str(), f.run.lines.lineCount(), vortex, p.stepMs(), p.timeMs(), f.particlesMs, f.stats.rasterMs,
                static_cast<unsigned long long>(f.stats.segments));
  return s;
}

}  // namespace tc
