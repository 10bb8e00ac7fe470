#include "extract.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "../input_error.h"
#include "mask_filters.h"
#include "thinning.h"

namespace tc {

namespace {

std::array<std::int64_t, 3> seedIndex(const Volume& v, const glm::dvec3& mm, const char* option) {
  const glm::dvec3 idx = v.indexFromWorld(mm);
  std::array<std::int64_t, 3> out{};
  for (int a = 0; a < 3; ++a) {
    const double r = std::round(idx[a]);
    if (!(r >= 0 && r < static_cast<double>(v.dims[static_cast<std::size_t>(a)]))) {
      std::ostringstream msg;
      msg << option << " " << mm.x << "," << mm.y << "," << mm.z << ": outside the volume (index " << idx.x << ", " << idx.y << ", "
          << idx.z << "; the volume is " << v.dims[0] << " x " << v.dims[1] << " x " << v.dims[2] << ")";
      throw InputError(msg.str());
    }
    out[static_cast<std::size_t>(a)] = static_cast<std::int64_t>(r);
  }
  return out;
}

std::array<std::int64_t, 3> largestVoxel(const Volume& v) {
  const auto s = v.stored();
  const auto i = static_cast<std::int64_t>(std::max_element(s.begin(), s.end()) - s.begin());
  return {i % v.dims[0], i / v.dims[0] % v.dims[1], i / (v.dims[0] * v.dims[1])};
}

// The values of the 3x3x3 neighbourhoods of the seeds.
std::vector<double> seedValues(const Volume& v, const std::vector<std::array<std::int64_t, 3>>& seeds) {
  std::vector<double> values;
  for (const auto& s : seeds)
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::int64_t x = s[0] + dx, y = s[1] + dy, z = s[2] + dz;
          if (x < 0 || y < 0 || z < 0 || x >= v.dims[0] || y >= v.dims[1] || z >= v.dims[2]) continue;
          values.push_back(v.toValue(v.at(x, y, z)));
        }
  return values;
}

double medianOf(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
  return values[values.size() / 2];
}

}  // namespace

std::pair<double, double> automaticInterval(const Volume& volume, const std::vector<std::array<std::int64_t, 3>>& seeds) {
  const double vessel = medianOf(seedValues(volume, seeds)), background = volumePercentile(volume, 0.5);
  if (!(vessel > background)) throw InputError("no vessels found: the seeds are no brighter than the volume's median");
  const double lo = 0.5 * (vessel + background);
  return {lo, vessel + 2.0 * (vessel - lo)};
}

VoxelMask boneMask(const Volume& volume, const std::vector<std::array<std::int64_t, 3>>& boneSeeds,
                   const std::vector<std::array<std::int64_t, 3>>& vesselSeeds) {
  const double bone = medianOf(seedValues(volume, boneSeeds)), background = volumePercentile(volume, 0.5);
  const double vessel = vesselSeeds.empty() ? background : medianOf(seedValues(volume, vesselSeeds));
  if (!(bone > background)) throw InputError("bone removal: the click is no brighter than the volume's median; click on the bone");
  const double lo = 0.5 * (bone + (bone > vessel ? vessel : background));
  return dilateBox(volume, fillHoles(volume, growRegion(volume, boneSeeds, lo, std::numeric_limits<double>::max())));
}

Volume cleanedVolume(const Volume& v, const VoxelMask& bone, const WeightMask* weight) {
  Volume out = volumeCopy(v);
  const double background = v.toStored(volumePercentile(v, 0.5));
  const auto to = out.stored();
  for (std::size_t i = 0; i < to.size(); ++i) {
    double s = to[i];
    if (!bone.empty() && bone[i]) s = background;
    else if (weight && s > background) s = background + (s - background) * ((*weight)[i] / kWeightSteps);
    to[i] = static_cast<std::uint16_t>(std::lround(s));
  }
  out.updateStoredRange();
  return out;
}

namespace {

// The region for the tree, by the method chosen; fills the threshold (and the vesselness or the
// MRA weights) in `r`.
VoxelMask regionFor(const Volume& volume, const ExtractSettings& s, ExtractResult& r, const ExtractionControl& control) {
  const VoxelMask* bone = r.bone.empty() ? nullptr : &r.bone;
  if (s.method == ExtractMethod::MraMask) {
    MraMask m = cerebralMraMask(volume, s.mra, control);
    r.threshold = {m.threshold, volume.valueMax()};
    if (bone)
      for (std::size_t i = 0; i < bone->size(); ++i)
        if ((*bone)[i]) m.arteries[i] = 0;
    return std::move(m.arteries);
  }
  const bool needVesselness = s.method == ExtractMethod::Vesselness || r.seeds.empty();
  if (needVesselness)
    r.vesselness = s.sourcePath.empty() ? vesselness(volume, s.vesselness, control) : vesselnessOfFile(s.sourcePath, volume, s.vesselness, control);
  if (r.seeds.empty()) r.seeds.push_back(largestVoxel(*r.vesselness));
  const Volume& grown = s.method == ExtractMethod::Vesselness ? *r.vesselness : volume;
  r.threshold = s.threshold ? *s.threshold : automaticInterval(grown, r.seeds);
  control.checkCancel();
  control.report("region growing", 0.0);
  VoxelMask region = growRegion(grown, r.seeds, r.threshold.first, r.threshold.second, bone);
  if (s.method != ExtractMethod::LevelSet) return region;
  region = levelSetRegion(volume, region, r.threshold.first, r.threshold.second, medianOf(seedValues(volume, r.seeds)), s.levelSet, control);
  if (bone)
    for (std::size_t i = 0; i < bone->size(); ++i) region[i] = region[i] && !(*bone)[i];
  // What the surface cut off (a hair's bright tip) is no longer the seeds' region.
  return growRegion(volumeOnGrid(volume, std::span<const std::uint8_t>(region)), r.seeds, 1.0, 1.0);
}

void checkRegionSize(const Volume& volume, const ExtractSettings& s, const ExtractResult& r) {
  const auto inside = static_cast<double>(std::count(r.mask.begin(), r.mask.end(), std::uint8_t{1}));
  if (inside < 8) throw InputError("no vessels found: the region about the seeds holds " + std::to_string(static_cast<int>(inside)) + " voxels");
  if (inside > s.maxMaskFraction * static_cast<double>(volume.voxelCount())) {
    std::ostringstream msg;
    msg << "the region leaked into " << 100.0 * inside / static_cast<double>(volume.voxelCount()) << " % of the volume (interval "
        << r.threshold.first << " .. " << r.threshold.second << "); give --threshold LO,HI, --bone on what it leaked into, or --method level-set";
    throw InputError(msg.str());
  }
}

}  // namespace

ExtractResult extractTree(const Volume& volume, const ExtractSettings& s, const ExtractionControl& control) {
  ExtractResult r;
  for (const glm::dvec3& mm : s.seedsMm) r.seeds.push_back(seedIndex(volume, mm, "--seed"));
  std::vector<std::array<std::int64_t, 3>> boneSeeds;
  for (const glm::dvec3& mm : s.boneSeedsMm) boneSeeds.push_back(seedIndex(volume, mm, "--bone"));
  if (!boneSeeds.empty()) {
    control.report("bone removal", 0.0);
    r.bone = boneMask(volume, boneSeeds, r.seeds);
  }
  r.mask = regionFor(volume, s, r, control);
  checkRegionSize(volume, s, r);
  control.report("distance map", 0.0);
  const DistanceMap distance = insideDistanceMm(volume, r.mask);
  std::vector<std::uint8_t> skeleton = r.mask;
  thin3d(skeleton, volume.dims, distance, control);
  control.report("tree", 0.0);
  std::vector<glm::dvec3> roots;
  for (const auto& i : r.seeds) roots.push_back(volume.worldFromIndex(glm::dvec3(i[0], i[1], i[2])));
  r.tree = skeletonToTree(volume, skeleton, distance, roots, s.tree);
  if (s.correction) {
    control.report("centerline correction", 0.0);
    r.tree = correctCenterlines(r.tree, volume, s.correctionSettings, &r.correction);
  }
  if (s.junctions) {
    const double voxel = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
    r.tree = relocateJunctions(r.tree, voxel, s.junctionSettings, &r.junctions);
    if (s.junctionFit) {
      control.report("branch points", 0.0);
      r.tree = fitJunctions(r.tree, volume, r.bone, s.junctionFitSettings, &r.junctionFit);
    }
  }
  control.report("tree", 1.0);
  return r;
}

}  // namespace tc
