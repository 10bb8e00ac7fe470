#include "path_options.h"

#include <algorithm>
#include <cstdio>

#include "model/input_error.h"
#include "model/tubes_frame.h"
#include "scene_setup.h"

namespace tc {

void addPathOptions(CLI::App& cmd, PathOptions& o) {
  cmd.add_option("volume", o.volume, "The angiogram (a volume file or DICOM folder)")->required();
  cmd.add_option("--tubes", o.tubes, "Vessel tree (.tre .vtp .swc .vtk)")->required();
  cmd.add_option("--tubes-frame", o.frame, kTubesFrameHelp);
  cmd.add_option("--vessel", o.vessel, "The picked vessel's id (the path runs from its tree's root, or from --to-vessel, to it)")->required();
  cmd.add_option("--point", o.point, "The picked point of that vessel (default: its last point)");
  cmd.add_option("--to-vessel", o.toVessel, "A second pick: the path runs between the two");
  cmd.add_option("--to-point", o.toPoint, "The second pick's point (default: its vessel's last point)");
  cmd.add_option("--step", o.stepMm, "Path resampling step in mm (default: a quarter of the smallest voxel spacing)")->check(CLI::Range(0.0, 100.0));
}

LoadedPath loadPath(const PathOptions& o) {
  LoadedPath out{loadSceneForCommand(o.volume, o.tubes, o.frame), {}};
  const Volume& volume = out.loaded.scene.volume;
  const VesselTree& tree = out.loaded.scene.tree;
  PathSettings settings;
  const double voxel = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
  settings.stepMm = o.stepMm > 0 ? o.stepMm : 0.25 * voxel;
  const TreePlace to{o.vessel, o.point}, from{o.toVessel, o.toPoint};
  // The path runs from the second pick (or the root) to the picked point.
  out.path = o.toVessel >= 0 ? pathAlongTree(tree, to, &from, settings) : pathAlongTree(tree, to, nullptr, settings);
  const auto inside = std::count_if(out.path.samples.begin(), out.path.samples.end(),
                                    [&](const PathSample& p) { return volume.containsIndex(volume.indexFromWorld(p.positionMm)); });
  const auto n = static_cast<long>(out.path.samples.size());
  if (2 * inside < n)
    throw InputError("the path to vessel " + std::to_string(o.vessel) + " lies outside the volume (" + std::to_string(inside) + " of " +
                     std::to_string(n) + " samples inside, tree frame " + tubesFrameName(out.loaded.frameUsed) + "; try --tubes-frame auto)");
  if (inside < n) std::fprintf(stderr, "warning: %ld of %ld path samples lie outside the volume\n", n - inside, n);
  return out;
}

}  // namespace tc
