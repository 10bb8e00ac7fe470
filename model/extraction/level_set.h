#pragma once
// A level set where region growing leaks (section 3.2 of the vessel-visualization paper): the
// region grown from the seeds is the initial surface, which ITK's
// ThresholdSegmentationLevelSetImageFilter then moves: outwards where the intensity lies in the
// interval, inwards where it does not, and against its own curvature. The curvature term cuts
// the hairs and bridges a voxel wide by which a region leaks into noise or a touching structure
// and fills the pinholes that noise leaves inside a vessel, which region growing cannot.
#include "extraction_control.h"
#include "image_filters.h"

namespace tc {

struct LevelSetSettings {
  double curvature = 0.05;    // the curvature term's weight against the propagation's (1); more cuts thin vessels
  int iterations = 100;       // at most
  double maxRmsChange = 0.01; // stops earlier when the surface moves less than this (voxels, RMS)
  double smoothingMm = -1.0;  // the speed's image smoothed by a Gaussian of this sigma; < 0: half the smallest spacing
  int marginVoxels = 3;       // the region's box grows by this much for the surface to move in
};

// The voxels inside the final surface, on the volume's grid. `lo`, `hi`: the interval, value
// units; `vessel`: a typical vessel value (the seeds'), which scales the speed to about 1.
VoxelMask levelSetRegion(const Volume& volume, const VoxelMask& initial, double lo, double hi, double vessel,
                         const LevelSetSettings& settings, const ExtractionControl& control = {});

}  // namespace tc
