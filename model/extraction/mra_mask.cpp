#include "mra_mask.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numeric>

#include "../input_error.h"
#include "mask_filters.h"

namespace tc {

double equalisedHistogramThreshold(const Volume& volume, double factor) {
  const auto stored = volume.stored();
  std::vector<std::uint64_t> count(65536, 0);
  for (std::uint16_t s : stored) ++count[s];
  std::size_t lo = 0, hi = count.size() - 1;
  while (lo < hi && !count[lo]) ++lo;
  while (hi > lo && !count[hi]) --hi;
  // Equalisation maps a value to its cumulative share above the lowest value's (so the lowest
  // value, often air, maps to 0): the mean of that is the mean position in the equalised histogram.
  const double n = static_cast<double>(stored.size()), lowest = static_cast<double>(count[lo]);
  double cumulative = 0, sum = 0;
  for (std::size_t b = lo; b <= hi; ++b) {
    cumulative += static_cast<double>(count[b]);
    const double equalised = n > lowest ? (cumulative - lowest) / (n - lowest) : 0.0;
    sum += static_cast<double>(count[b]) * equalised;
  }
  const double vlo = volume.toValue(static_cast<std::uint16_t>(lo)), vhi = volume.toValue(static_cast<std::uint16_t>(hi));
  return vlo + factor * (sum / n) * (vhi - vlo);
}

std::vector<char> clusteredAboutAxis(const std::vector<glm::dvec2>& centres, const glm::dvec2& axis, double b) {
  std::vector<char> keep(centres.size(), 0);
  if (centres.empty()) return keep;
  std::size_t origin = 0;
  for (std::size_t i = 1; i < centres.size(); ++i)
    if (glm::distance(centres[i], axis) < glm::distance(centres[origin], axis)) origin = i;
  std::vector<std::size_t> order(centres.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto d = [&](std::size_t i) { return glm::distance(centres[i], centres[origin]); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return d(a) < d(c); });
  keep[order[0]] = 1;
  if (order.size() < 2) return keep;
  const double meanGap = d(order.back()) / static_cast<double>(order.size() - 1);
  for (std::size_t i = 0; i + 1 < order.size(); ++i) {
    if (d(order[i + 1]) - d(order[i]) > b * meanGap) break;  // the skin's ring starts after the first wide gap
    keep[order[i + 1]] = 1;
  }
  return keep;
}

ProximityRamp::ProximityRamp(const Volume& grid, const glm::dvec3& focusMm, double radiusMm, double c)
    : focusMm_(focusMm), radiusMm_(radiusMm), c_(c) {
  // The focus is a sphere, so its distance transform is exact in closed form; the largest
  // distance is at one of the box's corners.
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner((k & 1) ? grid.dims[0] - 1 : 0, (k & 2) ? grid.dims[1] - 1 : 0, (k & 4) ? grid.dims[2] - 1 : 0);
    largestMm_ = std::max(largestMm_, glm::distance(grid.worldFromIndex(corner), focusMm) - radiusMm);
  }
}

double ProximityRamp::at(const glm::dvec3& worldMm) const {
  if (!(largestMm_ > 0)) return 0.0;
  const double f = std::max(0.0, glm::distance(worldMm, focusMm_) - radiusMm_) / largestMm_;
  return std::max(0.0, 1.0 - c_ * f);
}

namespace {

// The transverse-plane (LPS x, y) centre of each component's index bounding box.
std::vector<glm::dvec2> componentCentres(const Volume& grid, const std::vector<ComponentBox>& boxes) {
  std::vector<glm::dvec2> centres;
  for (const ComponentBox& b : boxes) {
    const glm::dvec3 mm = grid.worldFromIndex(0.5 * (b.lo + b.hi));
    centres.emplace_back(mm.x, mm.y);
  }
  return centres;
}

}  // namespace

MraMask cerebralMraMask(const Volume& volume, const MraMaskSettings& s, const ExtractionControl& control) {
  MraMask out;
  control.report("MRA mask: threshold", 0.0);
  out.threshold = equalisedHistogramThreshold(volume, s.thresholdFactor);
  const auto stored = volume.stored();
  VoxelMask bright(stored.size(), 0);
  for (std::size_t i = 0; i < stored.size(); ++i) bright[i] = volume.toValue(stored[i]) >= out.threshold;
  control.checkCancel();
  control.report("MRA mask: components", 0.0);
  const auto minVoxels = static_cast<std::uint64_t>(std::ceil(s.minComponentShare * static_cast<double>(volume.voxelCount())));
  const glm::dvec3 middle = volume.worldFromIndex(0.5 * (glm::dvec3(volume.dims[0], volume.dims[1], volume.dims[2]) - 1.0));
  ChosenComponents arteries = chooseComponents(volume, std::move(bright), std::max<std::uint64_t>(1, minVoxels), [&](const std::vector<ComponentBox>& boxes) {
    return clusteredAboutAxis(componentCentres(volume, boxes), glm::dvec2(middle.x, middle.y), s.clusterFactor);
  });
  out.components = arteries.components;
  if (!out.components) throw InputError("no vessels found: nothing above the MRA threshold " + std::to_string(out.threshold) + " is large enough");
  out.arteryComponents = arteries.chosen;
  out.arteries = std::move(arteries.mask);
  return out;
}

WeightMask mraWeights(const Volume& grid, const VoxelMask& arteries, const MraMaskSettings& s, const VoxelMask* excluded) {
  WeightMask w = dilateBox(grid, arteries);
  for (std::uint8_t& x : w) x = x ? static_cast<std::uint8_t>(kWeightSteps) : 0;
  if (s.focusMm) {
    const ProximityRamp ramp(grid, *s.focusMm, s.focusRadiusMm, s.rampConstant);
    std::size_t i = 0;
    for (std::int64_t z = 0; z < grid.dims[2]; ++z)
      for (std::int64_t y = 0; y < grid.dims[1]; ++y)
        for (std::int64_t x = 0; x < grid.dims[0]; ++x, ++i) {
          const auto r = static_cast<std::uint8_t>(std::lround(kWeightSteps * ramp.at(grid.worldFromIndex(glm::dvec3(x, y, z)))));
          w[i] = std::max(w[i], r);
        }
  }
  if (excluded)
    for (std::size_t i = 0; i < w.size(); ++i)
      if ((*excluded)[i]) w[i] = 0;
  return w;
}

Volume weightVolume(const Volume& grid, const WeightMask& weights) {
  Volume v = withGridOf(grid);
  v.voxels.reset(static_cast<std::uint16_t*>(std::malloc(grid.voxelCount() * sizeof(std::uint16_t))));
  if (!v.voxels && grid.voxelCount()) throw std::bad_alloc();
  std::copy(weights.begin(), weights.end(), v.stored().begin());
  v.valueOffset = 0.0;
  v.valueScale = 1.0 / kWeightSteps;
  v.sourceType = ElementType::Float32;
  v.updateStoredRange();
  return v;
}

}  // namespace tc
