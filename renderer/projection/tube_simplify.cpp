#include "renderer/projection/tube_simplify.h"

#include <algorithm>
#include <utility>

namespace tc {

std::vector<std::size_t> simplifiedPoints(std::span<const TubePoint> pts, std::span<const double> radii, double tolerance) {
  const std::size_t n = pts.size();
  std::vector<std::size_t> kept;
  if (n <= 2 || tolerance <= 0) {
    for (std::size_t i = 0; i < n; ++i) kept.push_back(i);
    return kept;
  }
  // Cumulative arc length, to pair each dropped point with a point of the simplified segment.
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + glm::distance(pts[i].positionMm, pts[i - 1].positionMm);
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, n - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (b <= a + 1) continue;
    const double span = arc[b] - arc[a];
    double worst = 0;  // excess over the allowed deviation
    std::size_t worstAt = 0;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double s = span > 0 ? (arc[i] - arc[a]) / span : 0.5;
      const glm::dvec3 q = pts[a].positionMm + s * (pts[b].positionMm - pts[a].positionMm);
      const double r = radii[a] + s * (radii[b] - radii[a]);
      const double deviation = glm::distance(pts[i].positionMm, q) + std::abs(radii[i] - r);
      const double excess = deviation - tolerance * radii[i];
      if (excess > worst) {
        worst = excess;
        worstAt = i;
      }
    }
    if (worst > 0) {
      keep[worstAt] = 1;
      stack.push_back({a, worstAt});
      stack.push_back({worstAt, b});
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) kept.push_back(i);
  return kept;
}

}  // namespace tc
