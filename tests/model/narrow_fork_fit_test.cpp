// Narrow forks: a branch that leaves its parent at a small angle, runs beside it and then bends
// away. The skeleton puts its branch point where the two part, at the bend.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/extraction/junction_fit.h"
#include "model/extraction/narrow_fork_fit.h"
#include "render_fixtures.h"

namespace tc {
namespace {

constexpr double kRadius = 0.6, kVoxel = 0.5, kSigma = 0.3;
const glm::dvec3 kUpstream{2, 10, 10}, kJunction{10, 10, 10}, kDownstream{22, 10, 10};
const glm::dvec3 kBend = kJunction + glm::dvec3(1.2, -0.45, 0);  // 21 degrees off the parent
const glm::dvec3 kBranchEnd = kJunction + glm::dvec3(6, -6, 0);

// Blood 1100, tissue 100, the walls' partial volume a Gaussian of sigma 0.3 mm. `bent`: the branch
// runs via kBend; otherwise straight from the junction to its end.
double forkValue(glm::dvec3 p, bool bent) {
  double d = std::min(test::distanceToSegment(p, kUpstream, kJunction), test::distanceToSegment(p, kJunction, kDownstream));
  d = std::min(d, bent ? std::min(test::distanceToSegment(p, kJunction, kBend), test::distanceToSegment(p, kBend, kBranchEnd)) : test::distanceToSegment(p, kJunction, kBranchEnd));
  return 100.0 + 1000.0 * 0.5 * std::erfc((d - kRadius) / (std::sqrt(2.0) * kSigma));
}

Volume forkAngiogram(bool bent, glm::dvec3 spacing = glm::dvec3(kVoxel), glm::dmat3 direction = glm::dmat3(1.0)) {
  return test::boxVolumeOf({24, 20, 20}, spacing, direction, [&](glm::dvec3 p) { return forkValue(p, bent); });
}

std::vector<TubePoint> polyline(glm::dvec3 a, glm::dvec3 b) {
  std::vector<TubePoint> pts;
  const int n = static_cast<int>(std::lround(glm::distance(a, b) / 0.25));
  for (int k = 0; k <= n; ++k) pts.push_back({glm::mix(a, b, static_cast<double>(k) / n), kRadius});
  return pts;
}

// The tree the skeleton gives: the parent straight on, the branch leaving it where they part.
struct Fork {
  std::vector<TubePoint> parent, branch;
  std::size_t attach = 0;
};

Fork skeletonFork(glm::dvec3 partAt) {
  Fork f;
  f.parent = polyline(kUpstream, kDownstream);
  for (std::size_t i = 0; i < f.parent.size(); ++i)
    if (glm::distance(f.parent[i].positionMm, partAt) < glm::distance(f.parent[f.attach].positionMm, partAt)) f.attach = i;
  f.branch = polyline(partAt, kBranchEnd);
  f.branch[0] = f.parent[f.attach];
  return f;
}

VesselTree treeOf(const Fork& f) {
  VesselTreeBuilder b;
  b.addVessel(1, Vessel::kNoParent, -1, f.parent);
  b.addVessel(2, 1, static_cast<int>(f.attach), f.branch);
  return std::move(b).build();
}

// The whole fit: the three straight tubes first (junction_fit.h) bring the point a voxel or so
// upstream, still downstream of the junction; the bent branch then reaches it.
TEST(NarrowForkFit, TheBentBranchReachesTheJunctionTheStraightTubesMiss) {
  const Volume v = forkAngiogram(true);
  const VesselTree tree = treeOf(skeletonFork(kBend));
  JunctionReport report;
  const VesselTree fitted = fitJunctions(tree, v, {}, {}, &report);
  EXPECT_EQ(report.moved, 1u);
  EXPECT_LE(glm::distance(fitted.pointsOf(1)[0].positionMm, kJunction), 0.5 * kVoxel)
      << "it started " << glm::distance(tree.pointsOf(1)[0].positionMm, kJunction) << " mm off";
  JunctionFitSettings straightOnly;
  straightOnly.narrowForks = false;
  EXPECT_GT(glm::distance(fitJunctions(tree, v, {}, straightOnly).pointsOf(1)[0].positionMm, kJunction), 0.5 * kVoxel);
}

// Within half the coarsest voxel: the image resolves the junction no better than its coarsest axis.
TEST(NarrowForkFit, AnisotropicAndFlippedAxesFindTheSamePoint) {
  const glm::dmat3 flipped(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1));
  const VesselTree tree = treeOf(skeletonFork(kBend));
  for (const Volume& v : {forkAngiogram(true, {0.5, 0.5, 0.8}), forkAngiogram(true, glm::dvec3(kVoxel), flipped)}) {
    const double coarsest = std::max({v.spacingMm.x, v.spacingMm.y, v.spacingMm.z});
    EXPECT_LE(glm::distance(fitJunctions(tree, v, {}).pointsOf(1)[0].positionMm, kJunction), 0.5 * coarsest) << v.describe();
  }
}

// The skeleton can run the other way: the tree's parent comes down the bent vessel, cuts the
// corner at the bend and runs on downstream; the true parent is its branch, from the bend. Past
// the merged part both follow the vessels' axes, as centreline correction leaves them.
std::vector<TubePoint> joined(std::initializer_list<glm::dvec3> corners) {
  std::vector<TubePoint> pts;
  for (auto c = corners.begin(); c + 1 != corners.end(); ++c) {
    const auto piece = polyline(*c, *(c + 1));
    pts.insert(pts.end(), pts.empty() ? piece.begin() : piece.begin() + 1, piece.end());
  }
  return pts;
}

TEST(NarrowForkFit, ABendOnTheParentsArmIsFoundToo) {
  const Volume v = forkAngiogram(true);
  Fork f;
  f.parent = joined({kBranchEnd, kBend, kJunction + glm::dvec3(2, 0, 0), kDownstream});
  f.attach = polyline(kBranchEnd, kBend).size() - 1;
  f.branch = joined({kBend, kJunction - glm::dvec3(1, 0, 0), kUpstream});
  const VesselTree fitted = fitJunctions(treeOf(f), v, {});
  EXPECT_LE(glm::distance(fitted.pointsOf(1)[0].positionMm, kJunction), 0.5 * kVoxel)
      << "it started " << glm::distance(kBend, kJunction) << " mm off";
}

TEST(NarrowForkFit, AStraightBranchGainsNothingFromABend) {
  const Volume v = forkAngiogram(false);
  const Fork f = skeletonFork(kJunction);
  EXPECT_FALSE(narrowForkPoint(v, {}, f.parent, f.branch, f.attach).has_value());
}

TEST(NarrowForkFit, FlatImagesAndPointsOutsideMoveNothing) {
  const Volume flat = test::volumeOf({49, 41, 41}, glm::dvec3(kVoxel), glm::dvec3(0), glm::dmat3(1.0), [](glm::dvec3) { return 500.0; });
  Fork f = skeletonFork(kBend);
  EXPECT_FALSE(narrowForkPoint(flat, {}, f.parent, f.branch, f.attach).has_value());
  const Volume v = forkAngiogram(true);
  for (const glm::dvec3 at : {glm::dvec3(-40, 10, 10), glm::dvec3(std::nan(""), 10, 10), glm::dvec3(1e300, 10, 10)}) {
    Fork g = f;
    g.branch[0].positionMm = at;
    EXPECT_FALSE(narrowForkPoint(v, {}, g.parent, g.branch, g.attach).has_value());
  }
}

}  // namespace
}  // namespace tc
