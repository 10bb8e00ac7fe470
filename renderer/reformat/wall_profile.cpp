#include "wall_profile.h"

#include <algorithm>
#include <cmath>

namespace tc {

namespace {

// The ray's profile smoothed by a Gaussian of `sigma` samples and differentiated (a Sobel
// derivative along the ray: central differences of the smoothed profile).
std::vector<double> smoothed(const std::vector<double>& f, double sigma) {
  const int reach = static_cast<int>(std::ceil(3 * sigma));
  std::vector<double> out(f.size(), 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    double sum = 0, w = 0;
    for (int j = -reach; j <= reach; ++j) {
      const auto k = static_cast<std::ptrdiff_t>(i) + j;
      if (k < 0 || k >= static_cast<std::ptrdiff_t>(f.size())) continue;
      const double g = std::exp(-0.5 * j * j / (sigma * sigma));
      sum += g * f[static_cast<std::size_t>(k)], w += g;
    }
    out[i] = sum / w;
  }
  return out;
}

struct RayWall {
  double mean = 0, spread = 0, weight = 0;
  bool ok = false;
};

// The plateau between the ray's two strongest falling edges (the second outside the first).
RayWall wallOnRay(const std::vector<double>& profile, double stepMm) {
  const std::vector<double> s = smoothed(profile, 0.1 / stepMm);
  std::vector<double> g(s.size(), 0.0);
  for (std::size_t i = 1; i + 1 < s.size(); ++i) g[i] = 0.5 * (s[i + 1] - s[i - 1]);
  const auto first = std::min_element(g.begin(), g.end());
  if (first == g.end() || *first >= 0) return {};
  // The outer edge: the strongest fall beyond the first edge's own slope.
  auto from = first;
  while (from + 1 != g.end() && *(from + 1) < 0.5 * *first) ++from;
  const auto second = std::min_element(from, g.end());
  if (second == g.end() || *second >= 0.25 * *first || second - first < 3) return {};
  // Inside the plateau: away from both edges by a quarter of its width.
  const std::ptrdiff_t a = first - g.begin(), b = second - g.begin(), margin = (b - a) / 4;
  RayWall w;
  int n = 0;
  for (std::ptrdiff_t i = a + margin; i <= b - margin; ++i) w.mean += profile[static_cast<std::size_t>(i)], ++n;
  if (n < 2) return {};
  w.mean /= n;
  for (std::ptrdiff_t i = a + margin; i <= b - margin; ++i) w.spread += (profile[static_cast<std::size_t>(i)] - w.mean) * (profile[static_cast<std::size_t>(i)] - w.mean);
  w.spread = std::sqrt(w.spread / (n - 1));
  w.weight = -(*first + *second);  // the edges' strength
  w.ok = true;
  return w;
}

}  // namespace

std::vector<TubePoint> longestUnbranchedSegment(const VesselTree& tree) {
  std::vector<TubePoint> best;
  double bestLength = 0;
  for (int v = 0; v < static_cast<int>(tree.vesselCount()); ++v) {
    const auto pts = tree.pointsOf(v);
    std::vector<int> cuts{0, static_cast<int>(pts.size()) - 1};
    for (int c : tree.children(v)) cuts.push_back(std::max(0, tree.vessels()[static_cast<std::size_t>(c)].parentPoint));
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      double length = 0;
      for (int i = cuts[k]; i < cuts[k + 1]; ++i) length += glm::distance(pts[static_cast<std::size_t>(i)].positionMm, pts[static_cast<std::size_t>(i + 1)].positionMm);
      if (length <= bestLength) continue;
      bestLength = length;
      best.assign(pts.begin() + cuts[k], pts.begin() + cuts[k + 1] + 1);
    }
  }
  return best;
}

WallEstimate estimateWall(const Volume& volume, const VesselTree& tree, const WallSettings& s) {
  WallEstimate e;
  const std::vector<TubePoint> segment = longestUnbranchedSegment(tree);
  if (segment.size() < 2) return e;
  const VesselPath path = pathThrough(segment, {0.5, 0});
  e.segmentMm = path.lengthMm();
  double sumW = 0;
  std::vector<RayWall> walls;
  for (const PathSample& p : path.samples) {
    if (p.arcMm < 2 || p.arcMm > path.lengthMm() - 2) continue;  // the ends meet branches' lumens
    for (int r = 0; r < s.raysPerSample; ++r) {
      const double a = 2 * M_PI * r / s.raysPerSample;
      const glm::dvec3 dir = std::cos(a) * p.normal + std::sin(a) * p.binormal;
      std::vector<double> profile;
      for (double t = 0; t <= s.reachRadii * p.radiusMm + 2.0; t += s.stepMm) profile.push_back(volume.sampleValue(volume.indexFromWorld(p.positionMm + t * dir)));
      const RayWall w = wallOnRay(profile, s.stepMm);
      if (!w.ok) continue;
      walls.push_back(w);
      sumW += w.weight;
    }
  }
  if (walls.empty() || sumW <= 0) return e;
  // Robust to the rays whose plateau caught blood or fat (a wall thinner than the blur there):
  // the weighted median of the rays' means, and their spread from the median absolute deviation.
  std::sort(walls.begin(), walls.end(), [](const RayWall& x, const RayWall& y) { return x.mean < y.mean; });
  const auto weightedMedian = [&](const std::vector<std::pair<double, double>>& valueWeight) {
    double half = 0, acc = 0;
    for (const auto& [v, w] : valueWeight) half += 0.5 * w;
    for (const auto& [v, w] : valueWeight)
      if ((acc += w) >= half) return v;
    return valueWeight.back().first;
  };
  std::vector<std::pair<double, double>> means, deviations, spreads;
  for (const RayWall& w : walls) means.push_back({w.mean, w.weight});
  e.mu = weightedMedian(means);
  for (const RayWall& w : walls) deviations.push_back({std::abs(w.mean - e.mu), w.weight}), spreads.push_back({w.spread, w.weight});
  std::sort(deviations.begin(), deviations.end());
  std::sort(spreads.begin(), spreads.end());
  const double between = 1.4826 * weightedMedian(deviations), within = weightedMedian(spreads);
  e.sigma = std::sqrt(between * between + within * within);
  e.rays = static_cast<int>(walls.size());
  e.ok = true;
  return e;
}

}  // namespace tc
