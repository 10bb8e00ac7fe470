#pragma once
// From an angiogram alone to a vessel tree (section 3 of the vessel-visualization paper): a mask
// grown from seed points (on the intensities, or on the vesselness), thinned to a skeleton, made
// into a tree rooted at the first seed with a radius at every point.
#include <optional>
#include <utility>
#include <vector>

#include "../vessel_tree.h"
#include "../volume.h"
#include "image_filters.h"
#include "branch_junctions.h"
#include "centerline_correction.h"
#include "junction_fit.h"
#include "level_set.h"
#include "mra_mask.h"
#include "skeleton_tree.h"

namespace tc {

enum class ExtractMethod {
  Region,      // region growing on the intensities
  Vesselness,  // region growing on Frangi's vesselness
  MraMask,     // the cerebral MRA mask of case study 6.1 (the seeds, if any, root the trees)
  LevelSet,    // region growing, then a level set from that region (where region growing leaks)
};

struct ExtractSettings {
  ExtractMethod method = ExtractMethod::Region;
  std::vector<glm::dvec3> seedsMm;  // LPS world mm; empty: the voxel of largest vesselness
  std::vector<glm::dvec3> boneSeedsMm;  // a click on each bone to remove (section 3.1)
  // Region: value units; vesselness: vesselness units. Empty: from the seeds' neighbourhood.
  std::optional<std::pair<double, double>> threshold;
  VesselnessSettings vesselness{{1.0, 2.0, 4.0}, 0.5, 0.5, 5.0, true};
  MraMaskSettings mra;
  LevelSetSettings levelSet;
  SkeletonTreeSettings tree;
  bool correction = true;  // centerline correction (equation 1) of the skeleton's points and radii
  CorrectionSettings correctionSettings;
  bool junctions = true;  // branch points moved to where the branch's and its parent's axes cross
  JunctionSettings junctionSettings;
  bool junctionFit = true;  // then each branch point fitted to the image about it (junction_fit.h)
  JunctionFitSettings junctionFitSettings;
  std::string sourcePath;  // the volume's file, if any: the vesselness from its own samples (vesselnessOfFile)
  double maxMaskFraction = 0.25;  // a region larger than this share of the volume has leaked
};

struct ExtractResult {
  VesselTree tree;
  VoxelMask mask;                   // on the volume's grid: the region the tree was made from
  VoxelMask bone;                   // the removed bone (empty without bone seeds)
  std::optional<Volume> vesselness; // when it was computed
  std::pair<double, double> threshold;  // the interval used
  std::vector<std::array<std::int64_t, 3>> seeds;  // index positions used
  CorrectionReport correction;                     // how far the correction moved the points
  JunctionReport junctions;                        // how many branch points moved, how far
  JunctionReport junctionFit;                      // the same, for the fit to the image
};

// Throws InputError for a seed outside the volume ("--seed X,Y,Z: outside the volume ...") and
// for a volume with no vessel-like structure ("no vessels found"); ExtractionCancelled when
// `control.cancel` is set.
ExtractResult extractTree(const Volume& volume, const ExtractSettings& settings, const ExtractionControl& control = {});

// The interval a region grows over, from the values about the seeds: from halfway between the
// background (the volume's median) and the seeds' median value, to that median plus twice the
// span (bright vessels, partial volume at the wall: the half-maximum boundary).
std::pair<double, double> automaticInterval(const Volume& volume, const std::vector<std::array<std::int64_t, 3>>& seeds);

// Bone removal (section 3.1): the bone grown from clicks on it over the values from halfway
// between the vessels' and the bone's (halfway from the background when the bone is no brighter
// than the vessels, or no vessel seed is given) upwards, its holes filled (the marrow inside
// the cortex), then dilated by one voxel to take its partial-volume rim.
VoxelMask boneMask(const Volume& volume, const std::vector<std::array<std::int64_t, 3>>& boneSeeds,
                   const std::vector<std::array<std::int64_t, 3>>& vesselSeeds);

// The volume with the removed bone at the background (the volume's median), and, when `weight`
// is given, every value's rise above the background scaled by it (the MRA mask applied).
Volume cleanedVolume(const Volume& volume, const VoxelMask& bone, const WeightMask* weight = nullptr);

}  // namespace tc
