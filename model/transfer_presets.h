#pragma once
// Transfer functions a user can start from: the presets of assets/transfer_functions (built
// in: cta, tof-mra, bone), and the automatic one fitted to the vessel voxels (section 6.2 of
// the vessel-visualization paper): with the blood's Gaussian (mu, sigma) and the calcification
// threshold t = mu + 3 sigma, blood is faint, the wall (the partial-volume rim below the blood)
// is visible and plaque above t is opaque.
#include <string>
#include <vector>

#include "transfer_function.h"
#include "vessel_histogram.h"

namespace tc {

std::vector<std::string> transferPresetNames();
// Throws InputError naming the presets when `name` is none of them.
TransferFunction transferPreset(const std::string& name);

TransferFunction automaticTransferFunction(const GaussianFit& blood);

// Case study 6.2's coronary functions, from the blood's Gaussian and the wall's densities
// (mu_wall, sigma_wall): the wall over mu_wall +- k sigma_wall coloured blue (lowest) over pink
// (soft plaque, below the wall's mean) to green (the fibrous wall, from its mean up), blood and tissue transparent, hard plaque above
// t = mu_blood + 3 sigma_blood beige to white and opaque. TF_2D (reformatted views): k = 2,
// wall opacity 0.8; TF_3D: k = 1 and a fainter wall (0.15), so it does not hide what lies within.
TransferFunction coronaryTransferFunction(const GaussianFit& blood, double wallMu, double wallSigma, bool forSlices);

// The function a scene opens with: automatic from its vessels when it has any that cover
// voxels, else a ramp to its 99.9th percentile from its median, or from where the background's
// noise ends where that lies higher.
TransferFunction defaultTransferFunction(const Volume& volume, const VesselTree& tree);

// The presets in Hounsfield units (cta, bone) on a volume whose values are not (a CT in HU has
// air near -1000): a warning saying so, else empty. Their opaque ranges would fall on soft
// tissue or nothing.
std::string presetUnitsWarning(const std::string& spec, const Volume& volume);

// "auto" (defaultTransferFunction), a JSON file, or a preset name. Throws InputError.
TransferFunction resolveTransferFunction(const std::string& spec, const Volume& volume, const VesselTree& tree);

}  // namespace tc
