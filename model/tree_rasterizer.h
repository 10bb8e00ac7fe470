#pragma once
// Synthetic angiograms: a vessel tree rasterized into an MRA-like volume, with the partial-volume
// profile of a blurred cylinder, tissue background, a smooth intensity inhomogeneity, Gaussian
// noise, and optional bright blobs (a clot) and saccular bulges (an aneurysm) that are in the
// image but not in the tree. Deterministic: the same bytes for the same inputs and seed, for
// any thread count.
#include <cstdint>
#include <vector>

#include "vessel_tree.h"
#include "volume.h"

namespace tc {

struct Sphere {
  glm::dvec3 centreMm{0.0};
  double radiusMm = 1.0;
};

struct AngiogramStyle {
  double tissue = 300.0;       // background, stored units
  double blood = 1500.0;       // vessel lumen
  double blobValue = 1900.0;   // clot: brighter than blood, so a block MIP shows it in front
  double noiseSigma = 35.0;
  double biasAmplitude = 0.12;  // +-12% smooth inhomogeneity
  double blurVoxels = 0.6;      // point-spread sigma, in voxels
  std::uint64_t seed = 1;
  std::vector<Sphere> blobs;      // bright, solid
  std::vector<Sphere> aneurysms;  // filled like blood
  // A head's context for the MRA mask (case study 6.1): bright skin as a vertical elliptic shell
  // inside the box's sides, cut into eight patches, and bright noise specks in the tissue.
  double skinThicknessMm = 0.0;  // 0: none
  double skinValue = 1400.0;
  std::vector<Sphere> specks;  // valued like the skin
  // Bone-like blobs: a cortical shell (the outer quarter of the radius) brighter than blood about
  // marrow as bright as blood.
  std::vector<Sphere> bones;
  double cortexValue = 2400.0;
};

// Fills `volume` (geometry set, voxels allocated here) from `tree` (world mm, same frame).
void rasterizeAngiogram(Volume& volume, const VesselTree& tree, const AngiogramStyle& style);

// A volume box around `tree` (its bounds with radii, padded by `padMm`) at `spacingMm`.
Volume volumeAround(const VesselTree& tree, double spacingMm, double padMm);

}  // namespace tc
