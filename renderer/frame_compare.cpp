#include "renderer/frame_compare.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tc {

namespace {
double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}
}  // namespace

FrameError compareFrames(const Frame& f, const Frame& r, double range, int stride) {
  FrameError e;
  std::vector<double> errors, depths;
  range = std::max(range, 1e-12);
  stride = std::max(1, stride);
  const bool colour = f.hasColour() && r.hasColour();
  for (int y = 0; y < r.height; y += stride)
    for (int x = 0; x < r.width; x += stride) {
      const std::size_t i = r.index(x, y);
      const bool hasIds = r.vesselId[i] >= 0 || f.vesselId[i] >= 0;
      const bool refCovered = hasIds ? r.vesselId[i] >= 0 : !std::isnan(r.value[i]);
      const bool covered = hasIds ? f.vesselId[i] >= 0 : !std::isnan(f.value[i]);
      e.referenceCovered += refCovered;
      if (covered != refCovered) ++e.coverageMismatch;
      else if (hasIds && f.vesselId[i] != r.vesselId[i]) ++e.nameMismatch;
      double err = 0;
      if (colour) {
        if (!(refCovered || covered || r.rgba[4 * i + 3] > 0 || f.rgba[4 * i + 3] > 0)) continue;
        for (int k = 0; k < 4; ++k) err = std::max(err, 100.0 * std::abs(static_cast<double>(f.rgba[4 * i + k]) - r.rgba[4 * i + k]));
      } else {
        if (std::isnan(f.value[i]) || std::isnan(r.value[i])) continue;
        err = 100.0 * std::abs(static_cast<double>(f.value[i]) - r.value[i]) / range;
      }
      errors.push_back(err);
      e.meanPct += err;
      e.maxPct = std::max(e.maxPct, err);
      if (std::isnan(f.depthMm[i]) || std::isnan(r.depthMm[i])) continue;
      const double dd = std::abs(static_cast<double>(f.depthMm[i]) - r.depthMm[i]);
      depths.push_back(dd);
      e.depthMeanMm += dd;
    }
  e.compared = errors.size();
  if (e.compared) e.meanPct /= static_cast<double>(e.compared);
  if (!depths.empty()) e.depthMeanMm /= static_cast<double>(depths.size());
  e.p99Pct = quantile(errors, 0.99);
  e.depthP99Mm = quantile(depths, 0.99);
  return e;
}

}  // namespace tc
