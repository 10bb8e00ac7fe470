#pragma once
// The cerebral MRA mask of the vessel-visualization paper's case study 6.1 (Neugebauer et al.):
// (1) a threshold from the equalised histogram, (2) connected components with the small ones
// (noise) dropped and the skin told apart by how the components' centres cluster about the
// head's vertical axis, (3) a proximity region about a user point whose weight falls off with
// the distance (equation 10), (4) the arteries dilated by a 3x3x3 box, max-combined with it.
#include <cstdint>
#include <optional>
#include <vector>

#include "../volume.h"
#include "extraction_control.h"
#include "image_filters.h"

namespace tc {

struct MraMaskSettings {
  double thresholdFactor = 0.5;       // T = factor x p, p the mean of the equalised image
  double minComponentShare = 1e-4;    // components under 0.01 % of the volume are noise
  double clusterFactor = 1.2;         // b: a gap over b x the mean gap between centres ends the arteries
  std::optional<glm::dvec3> focusMm;  // the proximity region's centre (LPS mm); none: no region
  double focusRadiusMm = 0.0;         // ... a sphere of this radius about it (the aneurysm)
  double rampConstant = 10.0;         // c of equation 10: the weight falls to 0 at 1/c of the largest distance
};

// A weight in 0..1 per voxel on a volume's grid, as a byte (255 is 1): a float a voxel would be
// twice a 16-bit volume.
using WeightMask = std::vector<std::uint8_t>;
inline constexpr double kWeightSteps = 255.0;

struct MraMask {
  VoxelMask arteries;          // the components kept as arteries (the region for a tree)
  double threshold = 0.0;      // T, in value units
  std::uint32_t components = 0, arteryComponents = 0;  // after the noise is dropped; kept as arteries
};

// T: the mean of the histogram-equalised image (in value units: the equalised values span the
// volume's range), times `factor`. For a flat equalised histogram it is about a quarter of the
// range, as the paper finds.
double equalisedHistogramThreshold(const Volume& volume, double factor);

// Which of the components (bounding-box centres in the transverse plane, LPS mm) are arteries:
// sorted by distance from the centre nearest the head's vertical axis `axis`, they are kept up to
// the first gap wider than `b` x the mean gap. Returns a flag per component.
std::vector<char> clusteredAboutAxis(const std::vector<glm::dvec2>& centres, const glm::dvec2& axis, double b);

// The weight of equation 10: F is the distance to the focus region over the largest distance in
// the volume; the weight is max(0, 1 - c F).
class ProximityRamp {
 public:
  ProximityRamp(const Volume& grid, const glm::dvec3& focusMm, double radiusMm, double c);
  double at(const glm::dvec3& worldMm) const;

 private:
  glm::dvec3 focusMm_;
  double radiusMm_, c_, largestMm_ = 0.0;
};

// Steps (1) and (2): the arteries. Throws InputError("no vessels found ...") when no component
// survives; ExtractionCancelled on cancel.
MraMask cerebralMraMask(const Volume& volume, const MraMaskSettings& settings, const ExtractionControl& control = {});

// Steps (3) and (4), the final mask: the arteries dilated by a 3x3x3 box, max-combined with the
// proximity ramp about `settings.focusMm` (none: the dilated arteries alone), 0 on `excluded`
// (removed bone). Made only when a file or the cleaned volume asks for it, so that the extraction
// does not hold it while it builds the tree.
WeightMask mraWeights(const Volume& grid, const VoxelMask& arteries, const MraMaskSettings& settings, const VoxelMask* excluded = nullptr);

// Weights as a volume of values 0..1 on the grid (for --mask-out).
Volume weightVolume(const Volume& grid, const WeightMask& weights);

}  // namespace tc
