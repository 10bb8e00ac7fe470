#include "mode_options.h"

#include <cstdio>

#include "cli_enum.h"

#include "model/input_error.h"
#include "model/io/volume_io.h"
#include "model/transfer_presets.h"

namespace tc {

void addModeOptions(CLI::App& cmd, ModeOptions& o) {
  ModeSettings& m = o.settings;
  std::vector<std::pair<std::string, Compositing>> modes;
  for (Compositing c : {Compositing::Mip, Compositing::Cvp, Compositing::Dvr, Compositing::Mida, Compositing::Peel}) modes.emplace_back(compositingName(c), c);
  addEnumOption(cmd, "--mode", m.compositing, modes, "Compositing along the ray: mip, cvp (closest vessel), dvr, mida, peel (opacity peeling)");
  cmd.add_option("--tf", o.transferFunction, "Transfer function of dvr/mida/peel: a JSON file, a preset (cta, tof-mra, bone) or auto (fitted to the vessel voxels)")
      ->capture_default_str();
  cmd.add_option("--tf-out", o.transferFunctionOut, "Write the transfer function used as JSON");
  cmd.add_flag("--pre-integrated", m.preIntegrated, "Pre-integrated classification (1D functions)");
  cmd.add_flag("--shading", m.shading, "Gradient (headlight) shading in dvr/mida/peel");
  cmd.add_option("--early-termination", m.earlyTermination, "Stop a ray at this opacity")->check(CLI::Range(0.5, 1.0))->capture_default_str();
  cmd.add_option("--cvp-threshold", m.cvpThreshold, "CVP threshold in data units (default: --cvp-fraction of the way from the volume's minimum to its maximum)");
  cmd.add_option("--cvp-fraction", m.cvpFraction, "CVP threshold as a fraction of the value range")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd.add_option("--gamma", m.midaGamma, "MIDA control: -1 DVR, 0 MIDA, 1 MIP")->check(CLI::Range(-1.0, 1.0))->capture_default_str();
  cmd.add_option("--peel-layers", m.peelLayers, "Opacity peeling: layers to skip (0 is DVR)")->check(CLI::Range(0, 64))->capture_default_str();
  cmd.add_option("--peel-rise", m.peelRise, "Opacity peeling: a layer starts where the opacity rises to this")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd.add_option("--peel-fall", m.peelFall, "Opacity peeling: and ends where it falls back to this")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd.add_flag("--loopback", m.loopback.enabled, "Loopback front-face culling: show only the back walls of the structure");
  cmd.add_option("--loopback-distance", m.loopback.distanceMm, "Loopback distance P2-P3 in mm (default: one voxel diagonal)")->check(CLI::Range(0.0, 1e4));
  cmd.add_option("--min-thickness", m.loopback.minThicknessMm, "Loopback: structures thinner than this (mm) are culled")->check(CLI::Range(0.0, 1e4))->capture_default_str();
  cmd.add_option("--mask-threshold", m.loopback.thresholdValue, "Loopback, block path: the structure is where the value is at least this (default: the volume's median)");
  cmd.add_option("--mask", o.mask, "Loopback, block path: a mask volume (>= 0.5 inside) instead of the threshold");
}

ModeSettings modeSettingsFrom(const ModeOptions& o) {
  ModeSettings m = o.settings;
  if (!(m.peelFall <= m.peelRise)) throw InputError("--peel-fall " + std::to_string(m.peelFall) + " is above --peel-rise " + std::to_string(m.peelRise));
  if (!o.mask.empty()) m.loopback.mask = std::make_shared<Volume>(readVolume(o.mask));
  return m;
}

ModeSettings resolveModeOptions(const ModeOptions& o, const Scene& scene) {
  ModeSettings m = modeSettingsFrom(o);
  if (compositesColour(m.compositing) || !o.transferFunctionOut.empty()) {
    TransferFunction tf = resolveTransferFunction(o.transferFunction, scene.volume, scene.tree);
    if (const std::string w = presetUnitsWarning(o.transferFunction, scene.volume); !w.empty()) std::fprintf(stderr, "tubecast: warning: %s\n", w.c_str());
    if (m.preIntegrated && tf.kind == TransferFunction::Kind::TwoD)
      throw InputError("--pre-integrated: " + o.transferFunction + " is a 2D transfer function; pre-integration takes 1D ones");
    if (!o.transferFunctionOut.empty()) writeTransferFunction(o.transferFunctionOut, tf);
    m.transferFunction = std::make_shared<const TransferFunction>(std::move(tf));
  }
  return m;
}

}  // namespace tc
