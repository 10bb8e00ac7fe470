// `tubecast plaque-tf`: case study 6.2's coronary transfer functions for a CTA and its tree:
// the blood's Gaussian from the vessel voxels, the wall's densities from intensity profile
// volumes along the longest unbranched segment, then TF_2D (reformatted views) and TF_3D.
#include <cstdio>

#include "commands.h"
#include "model/input_error.h"
#include "model/transfer_presets.h"
#include "renderer/reformat/wall_profile.h"
#include "scene_setup.h"

namespace tc {

namespace {

struct PlaqueTfOptions {
  std::string volume, tubes, frame, tf2d, tf3d;
};

int runPlaqueTf(const PlaqueTfOptions& o) {
  const LoadedScene loaded = loadSceneForCommand(o.volume, o.tubes, o.frame);
  const Scene& s = loaded.scene;
  const GaussianFit blood = fitGaussian(vesselHistogram(s.volume, s.tree, {}, 256));
  if (!blood.ok) throw InputError(o.tubes + ": the tree covers no voxels of " + o.volume + " (check --tubes-frame)");
  const WallEstimate wall = estimateWall(s.volume, s.tree);
  if (!wall.ok) throw InputError(o.volume + ": no vessel wall found along the tree's longest unbranched segment");
  std::printf("blood mu %.1f sigma %.1f, hard plaque above t = %.1f; wall mu %.1f sigma %.1f (%d rays along %.1f mm)\n", blood.mu, blood.sigma,
              blood.mu + 3 * blood.sigma, wall.mu, wall.sigma, wall.rays, wall.segmentMm);
  if (!o.tf2d.empty()) writeTransferFunction(o.tf2d, coronaryTransferFunction(blood, wall.mu, wall.sigma, true)), std::printf("wrote %s\n", o.tf2d.c_str());
  if (!o.tf3d.empty()) writeTransferFunction(o.tf3d, coronaryTransferFunction(blood, wall.mu, wall.sigma, false)), std::printf("wrote %s\n", o.tf3d.c_str());
  return 0;
}

}  // namespace

Command addPlaqueTfCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("plaque-tf", "Coronary transfer functions (TF_2D, TF_3D) from the blood's and the wall's densities");
  auto o = std::make_shared<PlaqueTfOptions>();
  cmd->add_option("volume", o->volume, "The coronary CTA")->required();
  cmd->add_option("--tubes", o->tubes, "Its vessel tree")->required();
  cmd->add_option("--tubes-frame", o->frame, kTubesFrameHelp);
  cmd->add_option("--tf2d-out", o->tf2d, "Write TF_2D (for reformat --tf)");
  cmd->add_option("--tf3d-out", o->tf3d, "Write TF_3D (for render --mode dvr --tf)");
  return [o] { return runPlaqueTf(*o); };
}

}  // namespace tc
