#include "vessel_histogram.h"

#include <algorithm>
#include <cmath>

namespace tc {

namespace {
Histogram emptyLike(const Volume& v, int bins) {
  Histogram h;
  h.lo = v.valueMin();
  h.hi = std::max(v.valueMax(), h.lo + 1e-9);
  h.counts.assign(static_cast<std::size_t>(std::max(1, bins)), 0.0);
  return h;
}

void add(Histogram& h, double value) {
  const double x = (value - h.lo) / (h.hi - h.lo) * static_cast<double>(h.counts.size());
  const auto k = static_cast<std::size_t>(std::clamp(x, 0.0, static_cast<double>(h.counts.size() - 1)));
  h.counts[k] += 1;
  h.total += 1;
}

// Squared distance from p to the segment a-b, and the parameter of the nearest point.
double segmentDistance2(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, double& u) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  u = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const glm::dvec3 d = p - (a + u * ab);
  return glm::dot(d, d);
}
}  // namespace

Histogram globalHistogram(const Volume& v, int bins) {
  Histogram h = emptyLike(v, bins);
  // Stored values first (65536 counters), then one pass into the bins.
  std::vector<std::uint64_t> stored(65536, 0);
  for (std::uint16_t s : v.stored()) ++stored[s];
  for (std::size_t s = 0; s < stored.size(); ++s)
    if (stored[s]) {
      const double x = (v.toValue(static_cast<double>(s)) - h.lo) / (h.hi - h.lo) * static_cast<double>(h.counts.size());
      h.counts[static_cast<std::size_t>(std::clamp(x, 0.0, static_cast<double>(h.counts.size() - 1)))] += static_cast<double>(stored[s]);
      h.total += static_cast<double>(stored[s]);
    }
  return h;
}

Histogram vesselHistogram(const Volume& v, const VesselTree& tree, std::span<const std::uint8_t> visible, int bins, double margin) {
  Histogram h = emptyLike(v, bins);
  if (v.voxelCount() == 0) return h;
  std::vector<std::uint64_t> seen((v.voxelCount() + 63) / 64, 0);
  const glm::dmat3 toIndex = glm::inverse(v.worldFromIndexLinear());
  for (int vi = 0; vi < static_cast<int>(tree.vesselCount()); ++vi) {
    if (!visible.empty() && !visible[static_cast<std::size_t>(vi)]) continue;
    const auto pts = tree.pointsOf(vi);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const TubePoint& a = pts[i];
      const TubePoint& b = pts[i + 1 < pts.size() ? i + 1 : i];
      const double ra = margin * a.radiusMm, rb = margin * b.radiusMm, r = std::max(ra, rb);
      // The segment's box in index space (all eight corners: axes may be oblique or flipped).
      glm::dvec3 lo(1e300), hi(-1e300);
      for (int c = 0; c < 8; ++c) {
        const glm::dvec3 w(c & 1 ? std::max(a.positionMm.x, b.positionMm.x) + r : std::min(a.positionMm.x, b.positionMm.x) - r,
                           c & 2 ? std::max(a.positionMm.y, b.positionMm.y) + r : std::min(a.positionMm.y, b.positionMm.y) - r,
                           c & 4 ? std::max(a.positionMm.z, b.positionMm.z) + r : std::min(a.positionMm.z, b.positionMm.z) - r);
        const glm::dvec3 q = toIndex * (w - v.originMm);
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
      }
      std::int64_t i0[3], i1[3];
      bool empty = false;
      for (int k = 0; k < 3; ++k) {
        i0[k] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil(lo[k])));
        i1[k] = std::min<std::int64_t>(v.dims[static_cast<std::size_t>(k)] - 1, static_cast<std::int64_t>(std::floor(hi[k])));
        empty |= i1[k] < i0[k];
      }
      if (empty) continue;
      for (std::int64_t z = i0[2]; z <= i1[2]; ++z)
        for (std::int64_t y = i0[1]; y <= i1[1]; ++y)
          for (std::int64_t x = i0[0]; x <= i1[0]; ++x) {
            const auto lin = static_cast<std::uint64_t>(x + v.dims[0] * (y + v.dims[1] * z));
            if (seen[lin >> 6] >> (lin & 63) & 1) continue;
            double u = 0;
            const double d2 = segmentDistance2(v.worldFromIndex(glm::dvec3(x, y, z)), a.positionMm, b.positionMm, u);
            const double ru = ra + u * (rb - ra);
            if (d2 > ru * ru) continue;
            seen[lin >> 6] |= std::uint64_t{1} << (lin & 63);
            add(h, v.toValue(v.voxels[lin]));
          }
    }
  }
  return h;
}

GaussianFit fitGaussian(const Histogram& h) {
  GaussianFit fit;
  if (h.total <= 0 || h.counts.empty()) return fit;
  const std::size_t n = h.counts.size();
  const double w = h.binWidth();
  const auto cost = [&](double mu, double sigma) {
    double c = 0;
    for (std::size_t k = 0; k < n; ++k) {
      // Expected fraction in bin k: the difference of the normal CDF at its edges.
      const double a = (h.lo + static_cast<double>(k) * w - mu) / (sigma * std::sqrt(2.0));
      const double b = (h.lo + static_cast<double>(k + 1) * w - mu) / (sigma * std::sqrt(2.0));
      const double d = 0.5 * (std::erf(b) - std::erf(a)) - h.counts[k] / h.total;
      c += d * d;
    }
    return c;
  };
  // Start: the mode, and the half-width at half maximum around it.
  const std::size_t mode = static_cast<std::size_t>(std::max_element(h.counts.begin(), h.counts.end()) - h.counts.begin());
  std::size_t l = mode, r = mode;
  while (l > 0 && h.counts[l] > 0.5 * h.counts[mode]) --l;
  while (r + 1 < n && h.counts[r] > 0.5 * h.counts[mode]) ++r;
  double mu = h.binCentre(mode), sigma = std::max(w, 0.5 * static_cast<double>(r - l) * w / 1.1774);
  double best = cost(mu, sigma);
  // Pattern search on (mu, sigma): try steps in four directions, halve when none improves.
  double dm = sigma, ds = 0.5 * sigma;
  for (int it = 0; it < 200 && (dm > 1e-3 * w || ds > 1e-3 * w); ++it) {
    bool moved = false;
    const double tries[4][2] = {{dm, 0}, {-dm, 0}, {0, ds}, {0, -ds}};
    for (const auto& t : tries) {
      const double m2 = mu + t[0], s2 = sigma + t[1];
      if (s2 <= 0.25 * w) continue;
      const double c = cost(m2, s2);
      if (c < best) {
        best = c, mu = m2, sigma = s2, moved = true;
        break;
      }
    }
    if (!moved) dm *= 0.5, ds *= 0.5;
  }
  fit.mu = mu;
  fit.sigma = sigma;
  fit.cost = best;
  fit.ok = true;
  return fit;
}

}  // namespace tc
