#pragma once
// Frangi's vesselness a slice at a time, for volumes whose whole-volume ITK pipeline (some 80
// bytes a voxel) would not fit: along z a sampled Gaussian and its derivatives over the stored
// samples, in each slice ITK's recursive Gaussian along x and y, then ITK's objectness measure
// on the slice's Hessians; the largest over the scales. It holds the result (a float a voxel)
// and a few slices besides the volume. Along z it is a sampled Gaussian, not ITK's recursive
// one, so it differs slightly from vesselness() (docs/extraction.md has the figures).
#include "image_filters.h"

namespace tc {

Volume streamedVesselness(const Volume& volume, const VesselnessSettings& settings, const ExtractionControl& control = {});

}  // namespace tc
