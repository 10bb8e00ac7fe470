#include "scene_loader.h"

#include <cstdio>

#include "io/file_access.h"
#include "io/tree_io.h"

namespace tc {

TubesFrame bestFrame(const VesselTree& tree, const Volume& volume, double* fractionInside) {
  TubesFrame best = TubesFrame::Lps;
  double bestFraction = -1.0;
  for (TubesFrame f : {TubesFrame::Lps, TubesFrame::Ras, TubesFrame::Vtk, TubesFrame::Index}) {
    const VesselTree placed = placeTree(tree, f, volume);
    std::size_t inside = 0;
    for (const TubePoint& p : placed.points()) inside += volume.containsIndex(volume.indexFromWorld(p.positionMm));
    const double fraction = placed.pointCount() ? static_cast<double>(inside) / static_cast<double>(placed.pointCount()) : 0.0;
    if (fraction > bestFraction + 1e-9) {
      bestFraction = fraction;
      best = f;
    }
  }
  if (fractionInside) *fractionInside = bestFraction;
  return best;
}

bool treeFormatDeclaresFrame(const std::string& treePath) { return lowercaseExtension(treePath) == ".tre"; }

LoadedScene loadScene(const SceneRequest& r) {
  LoadedScene out;
  if (r.volumePath.empty()) {
    out.scene = makePhantom();
    out.name = "built-in phantom";
    if (!r.treePath.empty()) out.scene.tree = readTree(r.treePath, r.limits);
    return out;
  }
  out.scene.volume = readVolume(r.volumePath, r.limits, r.progress);
  out.name = r.volumePath;
  if (r.treePath.empty()) return out;
  const VesselTree raw = readTree(r.treePath, r.limits);
  out.warnings = raw.warnings();
  out.frameUsed = r.frame.value_or(TubesFrame::Lps);
  if (r.chooseFrame || (!r.frame && !treeFormatDeclaresFrame(r.treePath))) {
    double fraction = 0.0;
    out.frameUsed = bestFrame(raw, out.scene.volume, &fraction);
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s: frame %s chosen (it puts %.0f%% of the points inside the volume; --tubes-frame to choose one)",
                  r.treePath.c_str(), tubesFrameName(out.frameUsed), 100 * fraction);
    out.frameNote = buf;
  }
  out.scene.tree = placeTree(raw, out.frameUsed, out.scene.volume);
  const Alignment a = checkAlignment(out.scene.tree, out.scene.volume);
  if (a.fractionInside < 0.5) {
    double bestFraction = 0.0;
    const TubesFrame best = bestFrame(raw, out.scene.volume, &bestFraction);
    char buf[512];
    if (best != out.frameUsed && bestFraction >= 0.9)
      std::snprintf(buf, sizeof buf, "%s: only %.0f%% of centerline points lie inside %s in frame %s; frame %s puts %.0f%% inside: pass --tubes-frame %s",
                    r.treePath.c_str(), 100 * a.fractionInside, r.volumePath.c_str(), tubesFrameName(out.frameUsed), tubesFrameName(best),
                    100 * bestFraction, tubesFrameName(best));
    else
      std::snprintf(buf, sizeof buf, "%s: only %.0f%% of centerline points lie inside %s (frame %s): is it the tree of this image?",
                    r.treePath.c_str(), 100 * a.fractionInside, r.volumePath.c_str(), tubesFrameName(out.frameUsed));
    out.warnings.emplace_back(buf);
  }
  out.name += " + " + r.treePath;
  return out;
}

}  // namespace tc
