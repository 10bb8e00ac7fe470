// Simplification of a vessel for the projection: ends always kept, collinear points dropped,
// and every dropped sphere within the tolerance of the simplified tube.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/projection/tube_simplify.h"

namespace tc {
namespace {

std::vector<double> radiiOf(const std::vector<TubePoint>& pts) {
  std::vector<double> r;
  for (const TubePoint& p : pts) r.push_back(p.radiusMm);
  return r;
}

TEST(TubeSimplify, ZeroToleranceKeepsEveryPoint) {
  std::vector<TubePoint> pts;
  for (int i = 0; i < 20; ++i) pts.push_back({glm::dvec3(i, 0, 0), 1.0});
  const auto kept = simplifiedPoints(pts, radiiOf(pts), 0.0);
  ASSERT_EQ(kept.size(), pts.size());
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i], i);
}

TEST(TubeSimplify, StraightUniformTubeKeepsOnlyItsEnds) {
  std::vector<TubePoint> pts;
  for (int i = 0; i < 50; ++i) pts.push_back({glm::dvec3(0.3 * i, 0, 0), 2.0});
  const auto kept = simplifiedPoints(pts, radiiOf(pts), 0.001);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), 49u);
}

// A dropped point's sphere lies within tolerance x radius of the sphere interpolated at the same
// arc-length fraction of its kept segment (centre distance plus radius difference).
TEST(TubeSimplify, DroppedSpheresStayWithinTheTolerance) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double tol : {0.001, 0.01, 0.1}) {
    std::vector<TubePoint> pts;
    glm::dvec3 p(0);
    double r = 2.0;
    for (int i = 0; i < 200; ++i) {
      pts.push_back({p, r});
      p += glm::dvec3(0.4, 0.05 * u(rng), 0.05 * u(rng));
      r = std::max(0.2, r + 0.01 * u(rng));
    }
    const auto radii = radiiOf(pts);
    const auto kept = simplifiedPoints(pts, radii, tol);
    ASSERT_GE(kept.size(), 2u);
    EXPECT_EQ(kept.front(), 0u);
    EXPECT_EQ(kept.back(), pts.size() - 1);
    for (std::size_t k = 0; k + 1 < kept.size(); ++k) {
      const std::size_t a = kept[k], b = kept[k + 1];
      double total = 0;
      for (std::size_t i = a; i < b; ++i) total += glm::length(pts[i + 1].positionMm - pts[i].positionMm);
      double along = 0;
      for (std::size_t i = a + 1; i < b; ++i) {
        along += glm::length(pts[i].positionMm - pts[i - 1].positionMm);
        const double f = total > 0 ? along / total : 0;
        const glm::dvec3 c = pts[a].positionMm + f * (pts[b].positionMm - pts[a].positionMm);
        const double rc = radii[a] + f * (radii[b] - radii[a]);
        const double off = glm::length(pts[i].positionMm - c) + std::abs(radii[i] - rc);
        EXPECT_LE(off, tol * radii[i] * (1 + 1e-9) + 1e-12) << "tolerance " << tol << ", point " << i;
      }
    }
  }
}

}  // namespace
}  // namespace tc
