#pragma once
// Histograms behind transfer functions (section 4.1 of the vessel-visualization paper): the
// global one of all voxels, and the local one of the voxels inside the segmented vessels, where
// vessels (2-5 % of the voxels) do not vanish. And the fit of a Gaussian to the vessel voxels'
// intensities (section 6.2, step 1): the blood's mu and sigma.
#include <cstdint>
#include <span>
#include <vector>

#include "vessel_tree.h"
#include "volume.h"

namespace tc {

struct Histogram {
  double lo = 0, hi = 1;          // value units: bin k spans lo + k * width ... + width
  std::vector<double> counts;
  double total = 0;
  double binWidth() const { return counts.empty() ? 0.0 : (hi - lo) / static_cast<double>(counts.size()); }
  double binCentre(std::size_t k) const { return lo + (static_cast<double>(k) + 0.5) * binWidth(); }
};

// All voxels, `bins` bins over the volume's value range.
Histogram globalHistogram(const Volume& volume, int bins);

// The voxels whose centres lie inside the solids of the visible vessels (radius x margin), each
// voxel once, over the same range as the global histogram. `visible` empty: all vessels.
Histogram vesselHistogram(const Volume& volume, const VesselTree& tree, std::span<const std::uint8_t> visible, int bins,
                          double margin = 1.0);

struct GaussianFit {
  double mu = 0, sigma = 1;  // value units
  double cost = 0;           // sum of squared differences of the normalised distributions
  bool ok = false;           // false if the histogram was empty
};

// The Gaussian that minimises the squared difference between its binned distribution and the
// observed one (pattern search from the histogram's mode and half-width).
GaussianFit fitGaussian(const Histogram& h);

}  // namespace tc
