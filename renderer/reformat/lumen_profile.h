#pragma once
// The lumen measured along a path: at every path sample, rays in the plane normal to the path
// find the wall (model/lumen_section, the search of centerline correction) at half the height
// from the background to the blood (both taken from the volume and the path once, so a narrow
// lumen is not measured against its own dimmer centre); a value half the contrast above the
// blood (calcified plaque) bounds the lumen too. From the hitpoints: the minimum and
// maximum diameter (opposite rays) and the area (the hit polygon).
//
// Stenosis % = 1 - d_min / d_reference, where a lesion is a run of samples narrower than the
// local trend with healthy vessel on both sides, and the reference is the median mean diameter
// of the segments on both sides.
#include <vector>

#include "model/volume.h"
#include "vessel_path.h"

namespace tc {

struct LumenSample {
  double dMinMm = 0, dMaxMm = 0, areaMm2 = 0;  // NaN where too few rays met a wall
  int hits = 0;
};

struct Stenosis {
  double percent = 0, arcMm = 0, dMinMm = 0, referenceMm = 0;
  double startMm = 0, endMm = 0;  // the lesion's extent along the path
};

struct LumenSettings {
  int rays = 32;
  double reachRadii = 3.0;        // rays run up to this x the path's radius (plus two voxels)
  double lesionNarrowing = 0.05;  // a lesion: narrower than the trend by more than this share
  double reportPercent = 20;      // lesions reported from this degree on
};

struct LumenProfile {
  std::vector<LumenSample> samples;  // one per path sample
  double bloodValue = 0, backgroundValue = 0, wallValue = 0, calciumValue = 0;
  bool inLumen = true;  // false when the path's median value is not above the volume's 90th percentile (nothing measured)
  std::vector<Stenosis> stenoses;    // most severe first
};

LumenProfile measureLumen(const Volume& volume, const VesselPath& path, const LumenSettings& settings = {});

}  // namespace tc
