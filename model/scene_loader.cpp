#include "scene_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "input_error.h"
#include "io/file_access.h"
#include "io/tree_io.h"
#include "tree_rasterizer.h"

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

namespace {

// A file's or folder's own name, without the folders above it ("a/b/" gives "b").
std::string fileNameOf(const std::string& path) {
  std::filesystem::path p(path);
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

}  // namespace

namespace {

// A tree with no image: its tubes drawn from an image made of them alone (the vessels' radii
// with a partial-volume edge, no tissue, no noise, nothing the tree does not hold), at the
// smallest radius's resolution within a budget of voxels. Only lps and ras can be placed
// without a volume (vtk and index frames are refused); .vtp, .swc and .vtk are taken as lps,
// with a note, unless a frame is given.
LoadedScene treeAlone(const SceneRequest& r) {
  LoadedScene out;
  const VesselTree raw = readTree(r.treePath, r.limits);
  out.warnings = raw.warnings();
  out.frameUsed = r.frame.value_or(TubesFrame::Lps);
  if (out.frameUsed != TubesFrame::Lps && out.frameUsed != TubesFrame::Ras)
    throw InputError(r.treePath + ": --tubes-frame " + tubesFrameName(out.frameUsed) + " places the tree by a volume's grid; give the volume, or lps or ras");
  if (!r.frame && !treeFormatDeclaresFrame(r.treePath))
    out.frameNote = r.treePath + ": no volume to choose a frame against: taken as lps (--tubes-frame ras for VMTK or Slicer centerlines)";
  out.scene.tree = placeTree(raw, out.frameUsed, Volume{});
  double thinnest = 1e300;
  for (const TubePoint& p : out.scene.tree.points())
    if (p.radiusMm > 0) thinnest = std::min(thinnest, p.radiusMm);
  const glm::dvec3 size = out.scene.tree.bounds(true).size() + glm::dvec3(8.0);
  constexpr double kMaxVoxels = 16.0e6;
  const double budget = std::cbrt(size.x * size.y * size.z / kMaxVoxels);
  const double spacing = std::max({thinnest < 1e300 ? 0.5 * thinnest : 0.5, budget, 1e-3});
  out.scene.volume = volumeAround(out.scene.tree, spacing, 4.0);
  AngiogramStyle plain;
  plain.tissue = 0;
  plain.noiseSigma = 0;
  plain.biasAmplitude = 0;
  rasterizeAngiogram(out.scene.volume, out.scene.tree, plain);
  out.name = r.treePath + " (tubes only: no image; drawn from the tree's radii)";
  out.title = fileNameOf(r.treePath) + " (tubes only)";
  return out;
}

}  // namespace

void addTree(LoadedScene& out, const SceneRequest& r) {
  const VesselTree raw = readTree(r.treePath, r.limits);
  for (const std::string& w : raw.warnings()) out.warnings.push_back(w);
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
                    r.treePath.c_str(), 100 * a.fractionInside, out.name.c_str(), tubesFrameName(out.frameUsed), tubesFrameName(best),
                    100 * bestFraction, tubesFrameName(best));
    else
      std::snprintf(buf, sizeof buf, "%s: only %.0f%% of centerline points lie inside %s (frame %s): is it the tree of this image?",
                    r.treePath.c_str(), 100 * a.fractionInside, out.name.c_str(), tubesFrameName(out.frameUsed));
    out.warnings.emplace_back(buf);
  }
  out.name += " + " + r.treePath;
  out.title += " + " + fileNameOf(r.treePath);
}

LoadedScene loadScene(const SceneRequest& r) {
  LoadedScene out;
  if (r.volumePath.empty() && !r.treePath.empty()) return treeAlone(r);
  if (r.volumePath.empty()) {
    out.scene = makePhantom();
    out.name = out.title = "built-in phantom";
    return out;
  }
  out.scene.volume = r.dicomSeries.empty() ? readVolume(r.volumePath, r.limits, r.progress) : readDicomSeries(r.volumePath, r.dicomSeries, r.limits);
  out.name = r.volumePath;
  out.title = fileNameOf(r.volumePath);
  if (!r.treePath.empty()) addTree(out, r);
  return out;
}

}  // namespace tc
