// `tubecast info FILE...`: what a volume or a tree holds, and, for a volume with a tree, whether
// the two share one frame.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <unistd.h>
#include <sys/resource.h>

#include "commands.h"
#include "scene_setup.h"
#include "model/input_error.h"
#include "model/io/file_access.h"
#include "model/io/tree_io.h"
#include "model/scene_loader.h"
#include "model/wall_profile.h"

namespace tc {

namespace {

bool looksLikeTree(const std::string& path) {
  const std::string ext = lowercaseExtension(path);
  if (ext == ".tre" || ext == ".vtp" || ext == ".swc") return true;
  if (ext != ".vtk") return false;
  // Legacy VTK holds either: peek at the DATASET line.
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char buf[512] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  return std::string(buf, n).find("POLYDATA") != std::string::npos;
}

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

double currentRssMb() {
  long pages = 0, resident = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6 * (1e6 / 1048576.0);
}

// Times a load and reports how far it raised the process's resident high-water mark.
template <typename F>
auto measuredLoad(const std::string& path, F&& load) {
  const double before = currentRssMb();
  const auto t0 = std::chrono::steady_clock::now();
  auto result = load();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: read in %.1f ms, peak memory while reading +%.1f MB\n", path.c_str(), ms, std::max(0.0, peakRssMb() - before));
  return result;
}

void printVolume(const std::string& path, const Volume& v) {
  std::printf("%s: volume\n", path.c_str());
  std::printf("  dims        %lld x %lld x %lld (%llu voxels)\n", static_cast<long long>(v.dims[0]), static_cast<long long>(v.dims[1]),
              static_cast<long long>(v.dims[2]), static_cast<unsigned long long>(v.voxelCount()));
  std::printf("  spacing     %.6g %.6g %.6g mm\n", v.spacingMm.x, v.spacingMm.y, v.spacingMm.z);
  std::printf("  origin      %.6g %.6g %.6g mm\n", v.originMm.x, v.originMm.y, v.originMm.z);
  std::printf("  direction   [%g %g %g] [%g %g %g] [%g %g %g] (columns: index axes in LPS)\n", v.direction[0][0], v.direction[0][1],
              v.direction[0][2], v.direction[1][0], v.direction[1][1], v.direction[1][2], v.direction[2][0], v.direction[2][1], v.direction[2][2]);
  std::printf("  element     %s, stored as uint16: value = %.9g + %.9g * stored\n", elementTypeName(v.sourceType), v.valueOffset, v.valueScale);
  std::printf("  quantization %s (max error %.3g, %.4f%% of the range)\n", v.quantizationErrorMax == 0 ? "exact" : "lossy",
              v.quantizationErrorMax, v.valueMax() > v.valueMin() ? 100 * v.quantizationErrorMax / (v.valueMax() - v.valueMin()) : 0.0);
  std::printf("  value range %.6g .. %.6g\n", v.valueMin(), v.valueMax());
  if (v.nonFiniteCount) std::printf("  non-finite  %llu voxels (NaN shown as the minimum, +-Inf as the extremes)\n", static_cast<unsigned long long>(v.nonFiniteCount));
  if (!v.vectors.empty()) std::printf("  vectors     3 components per voxel (%zu bytes)\n", v.vectors.size() * sizeof(float));
  std::printf("  memory      %.2f MB held\n", static_cast<double>(v.bytesHeld()) / 1e6);
}

void printTree(const std::string& path, const VesselTree& t) {
  std::printf("%s: vessel tree\n", path.c_str());
  std::printf("  vessels     %zu\n  points      %zu\n  roots       %zu\n  depth       %d generations\n", t.vesselCount(), t.pointCount(),
              t.roots().size(), t.treeDepth());
  std::printf("  radius      %.4g .. %.4g mm\n", t.radiusMin(), t.radiusMax());
  const Bounds b = t.bounds(false);
  std::printf("  bounds      x %.4g..%.4g  y %.4g..%.4g  z %.4g..%.4g mm (centerline)\n", b.lo.x, b.hi.x, b.lo.y, b.hi.y, b.lo.z, b.hi.z);
  for (const std::string& w : t.warnings()) std::printf("  warning     %s\n", w.c_str());
}

// The median value across the wall at multiples of the radius, and the margin it suggests.
void printWallProfile(const Volume& volume, const VesselTree& tree) {
  const WallProfile p = wallProfile(volume, tree, kProfileMultiples);
  std::printf("wall profile (median value at multiples of the radius, %zu samples)\n ", p.samples);
  for (std::size_t k = 0; k < p.multiples.size(); ++k) std::printf(" %.3gr %.5g", p.multiples[k], p.median[k]);
  std::printf("\n  the wall's foot (a quarter of the contrast left) at %.3g r; opening margin %.3g (render --margin auto)\n", multipleReachingBackground(p), marginFromProfile(p));
}

}  // namespace

Command addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Describe volumes and trees; given both, check that they share one frame");
  auto files = std::make_shared<std::vector<std::string>>();
  auto frame = std::make_shared<std::string>();
  cmd->add_option("files", *files, "Volume and tree files (.mha .mhd .nii .nii.gz .nrrd .vtk, DICOM folder; .tre .vtp .swc .vtk)")->required();
  cmd->add_option("--tubes-frame", *frame, kTubesFrameHelp);
  return [files, frame] {
    std::optional<Volume> volume;
    std::optional<VesselTree> tree;
    std::string volumePath, treePath;
    for (const std::string& f : *files) {
      if (looksLikeTree(f)) {
        tree = measuredLoad(f, [&] { return readTree(f); });
        treePath = f;
        printTree(f, *tree);
      } else {
        volume = measuredLoad(f, [&] { return readVolume(f); });
        volumePath = f;
        printVolume(f, *volume);
      }
    }
    if (volume && tree) {
      std::printf("alignment of %s with %s\n", treePath.c_str(), volumePath.c_str());
      for (TubesFrame fr : {TubesFrame::Lps, TubesFrame::Ras, TubesFrame::Vtk, TubesFrame::Index}) {
        const Alignment a = checkAlignment(placeTree(*tree, fr, *volume), *volume);
        std::printf("  frame %-5s %5.1f%% of centerline points inside, median value there %.6g\n", tubesFrameName(fr), 100 * a.fractionInside,
                    a.medianAtCenterline);
      }
      TubesFrame chosen;
      if (*frame == "auto" || (frame->empty() && !treeFormatDeclaresFrame(treePath))) {
        chosen = bestFrame(*tree, *volume);
      } else {
        const auto parsed = parseTubesFrame(frame->empty() ? "lps" : *frame);
        if (!parsed) throw InputError("--tubes-frame: '" + *frame + "', expected lps, ras, vtk, index or auto");
        chosen = *parsed;
      }
      const VesselTree placed = placeTree(*tree, chosen, *volume);
      const Alignment a = checkAlignment(placed, *volume);
      std::printf("  using %s: %.1f%% inside; median at centerline %.6g vs volume median %.6g and 99th percentile %.6g\n",
                  tubesFrameName(chosen), 100 * a.fractionInside, a.medianAtCenterline, a.volumeMedian, a.volumeP99);
      const TubesFrame best = bestFrame(*tree, *volume);
      if (best != chosen) std::printf("  hint: --tubes-frame %s lines the tree up better\n", tubesFrameName(best));
      printWallProfile(*volume, placed);
    }
    std::printf("peak memory %.1f MB (resident, whole process)\n", peakRssMb());
    return 0;
  };
}

}  // namespace tc
