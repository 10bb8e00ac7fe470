#include "mra_mask.h"

#include <algorithm>
#include <cmath>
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

std::vector<float> proximityRamp(const Volume& grid, const glm::dvec3& focusMm, double radiusMm, double c) {
  // The focus is a sphere, so its distance transform is exact in closed form; the largest
  // distance is at one of the box's corners.
  double largest = 0;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner((k & 1) ? grid.dims[0] - 1 : 0, (k & 2) ? grid.dims[1] - 1 : 0, (k & 4) ? grid.dims[2] - 1 : 0);
    largest = std::max(largest, glm::distance(grid.worldFromIndex(corner), focusMm) - radiusMm);
  }
  std::vector<float> w(grid.voxelCount(), 0.0f);
  if (!(largest > 0)) return w;
  std::size_t i = 0;
  for (std::int64_t z = 0; z < grid.dims[2]; ++z)
    for (std::int64_t y = 0; y < grid.dims[1]; ++y)
      for (std::int64_t x = 0; x < grid.dims[0]; ++x, ++i) {
        const double f = std::max(0.0, glm::distance(grid.worldFromIndex(glm::dvec3(x, y, z)), focusMm) - radiusMm) / largest;
        w[i] = static_cast<float>(std::max(0.0, 1.0 - c * f));
      }
  return w;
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
  ChosenComponents arteries = chooseComponents(volume, bright, std::max<std::uint64_t>(1, minVoxels), [&](const std::vector<ComponentBox>& boxes) {
    return clusteredAboutAxis(componentCentres(volume, boxes), glm::dvec2(middle.x, middle.y), s.clusterFactor);
  });
  out.components = arteries.components;
  if (!out.components) throw InputError("no vessels found: nothing above the MRA threshold " + std::to_string(out.threshold) + " is large enough");
  out.arteryComponents = arteries.chosen;
  out.arteries = std::move(arteries.mask);
  VoxelMask().swap(bright);
  control.checkCancel();
  control.report("MRA mask: dilation", 0.0);
  const VoxelMask dilated = dilateBox(volume, out.arteries);
  out.weight = s.focusMm ? proximityRamp(volume, *s.focusMm, s.focusRadiusMm, s.rampConstant) : std::vector<float>(stored.size(), 0.0f);
  for (std::size_t i = 0; i < stored.size(); ++i) out.weight[i] = std::max(out.weight[i], static_cast<float>(dilated[i]));
  control.report("MRA mask: dilation", 1.0);
  return out;
}

}  // namespace tc
