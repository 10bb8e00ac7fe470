#pragma once
// A straight vessel with stenoses of known degree at known places, rasterized like the built-in
// phantom: the truth for the vessel views' measurements (diameters, areas, stenosis %, lengths).
// Each stenosis narrows the radius smoothly (a raised cosine over its length) to
// (1 - degree) x the healthy radius at its centre, so the diameter stenosis there is the degree.
#include <vector>

#include "scene.h"

namespace tc {

struct StenosisSite {
  double arcMm;    // centre, along the vessel from its first point
  double degree;   // diameter stenosis, 0..1
  double lengthMm; // the narrowed stretch
};

struct StenosisPhantomOptions {
  double radiusMm = 3.0, lengthMm = 80.0;
  glm::dvec3 axis{0, 0, 1};           // the vessel's direction (normalised)
  glm::dvec3 spacingMm{0.4};          // the volume's voxels (anisotropic on request)
  glm::dmat3 gridDirection{1.0};      // the volume's axes in the world (flipped on request)
  std::vector<StenosisSite> stenoses{{20, 0.3, 8}, {40, 0.5, 8}, {60, 0.7, 8}};
  double noiseScale = 1.0;
};

// The healthy or narrowed radius at arc length s.
double stenosisRadiusAt(const StenosisPhantomOptions& options, double arcMm);

// One vessel (id 1) from (0,0,0) along the direction, a point every quarter voxel.
Scene makeStenosisPhantom(const StenosisPhantomOptions& options = {});

}  // namespace tc
