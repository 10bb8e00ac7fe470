#pragma once
// The ITK filters extraction uses, behind plain types (ITK stays in the .cpp files). Masks
// are one byte per voxel on the volume's grid (x fastest), 1 inside.
#include <cstdint>
#include <string>
#include <vector>

#include "../volume.h"
#include "distance_map.h"
#include "extraction_control.h"

namespace tc {

using VoxelMask = std::vector<std::uint8_t>;

// Frangi's vesselness (section 3.3 of the vessel-visualization paper) through ITK's
// HessianToObjectnessMeasureImageFilter in MultiScaleHessianBasedMeasureImageFilter: bright
// tubes (object dimension 1), the maximum over the scales (sigma in mm, the Hessian normalised
// across scales). `scaled` is ITK's ScaleObjectnessMeasure (VMTK's ScaledVesselness).
struct VesselnessSettings {
  std::vector<double> scalesMm{1.0};
  double alpha = 0.5, beta = 0.5, gamma = 5.0;
  bool scaled = true;
  // ITK's Hessian pipeline holds some kVesselnessBytesPerVoxel bytes a voxel, so the measure is
  // computed box by box, each padded by kVesselnessPaddingSigmas scales per side: a padded box
  // holds at most this many voxels unless its padding would then outweigh its core eightfold.
  // 0: what the memory cap (--memory-limit, else physical memory) leaves, at least 2^20.
  std::int64_t boxVoxels = 0;
  // ITK's whole pipeline (equal to VMTK's output; box by box where the memory cap cannot hold
  // it), a slice at a time in a float a voxel besides the volume (streamed_vesselness.h), or
  // Auto: ITK's where the cap holds its pipeline for the whole volume (or boxVoxels is given),
  // else a slice at a time, far faster and smaller than boxes.
  enum class Engine { Auto, Itk, Streamed } engine = Engine::Auto;
};
// ITK's recursive Gaussian reaches far: with 5 or 6 scales of padding, 12 to 415 of the aorta's
// 2.1 million voxels differ from the whole volume's measure by over 1e-4 of its range (a
// near-zero eigenvalue changes sign); with 7 or more, none.
inline constexpr double kVesselnessPaddingSigmas = 10.0;
inline constexpr std::int64_t kVesselnessBytesPerVoxel = 80;
// Whether Auto computes a slice at a time for `volume`: the memory cap, less what the volume and
// its float copy hold, cannot hold ITK's pipeline for every voxel.
bool autoStreamsVesselness(const Volume& volume, const VesselnessSettings& settings);
// The vesselness on the volume's grid (stored in 16 bits with a value map; unscaled values lie in
// 0..1, scaled ones in value units per mm^2), from the volume's stored values.
Volume vesselness(const Volume& volume, const VesselnessSettings& settings, const ExtractionControl& control = {});
// The same from the file's own samples where ITK reads the format as float (MetaImage, NIfTI,
// NRRD): the 16-bit store rounds a float source, and where a Hessian eigenvalue is near zero that
// rounding can flip its sign and the measure with it. Other formats: from `volume`.
Volume vesselnessOfFile(const std::string& path, const Volume& volume, const VesselnessSettings& settings,
                        const ExtractionControl& control = {});

// Region growing from seeds (index positions) over voxels whose value lies in [lo, hi]
// (face-connected), never into `excluded` voxels (removed bone). The seeds must lie inside the
// volume.
VoxelMask growRegion(const Volume& volume, const std::vector<std::array<std::int64_t, 3>>& seeds, double lo, double hi,
                     const VoxelMask* excluded = nullptr);

// The Euclidean distance in mm from each inside voxel's centre to the mask's wall (0 outside),
// honouring anisotropic spacing: the mean of the distances to the nearest of the mask's contour
// voxels and to the nearest outside voxel. Computed a slab of at most `slabSlices` slices
// (padding included, unless a structure is thicker: a slab then keeps 8 slices of its own
// beside its padding) at a time, cropped to the mask, which bounds
// ITK's images.
DistanceMap insideDistanceMm(const Volume& grid, const VoxelMask& mask, std::int64_t slabSlices = 40);

}  // namespace tc
