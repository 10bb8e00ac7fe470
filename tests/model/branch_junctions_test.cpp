// Branch points moved to where the straight parts of the branch's and its parent's axes cross.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "model/extraction/branch_junctions.h"
#include "model/extraction/extract.h"
#include "render_fixtures.h"

namespace tc {
namespace {

constexpr double kParentRadius = 2.0, kBranchRadius = 0.8, kStep = 0.25;
constexpr double kVoxelOfTheTrees = 0.5;  // for the trees drawn below

std::vector<TubePoint> straight(glm::dvec3 from, glm::dvec3 to, double radius) {
  std::vector<TubePoint> pts;
  const int n = static_cast<int>(std::lround(glm::distance(from, to) / kStep));
  for (int k = 0; k <= n; ++k) pts.push_back({glm::mix(from, to, static_cast<double>(k) / n), radius});
  return pts;
}

// A parent along x with a shallow branch from (10, 5, 5), as an angiogram: soft walls, 0.25 mm
// voxels. The skeleton's junction lies where the branch's lumen leaves the parent's, downstream.
constexpr double kVoxel = 0.25;
const glm::dvec3 kBranchPoint{10, 5, 5};

double softInside(double distanceToAxis, double radius) { return 1.0 / (1.0 + std::exp((distanceToAxis - radius) / 0.2)); }

Volume shallowBranchAngiogram(double angleDeg) {
  const double a = angleDeg * M_PI / 180.0;
  const glm::dvec3 end = kBranchPoint + 11.0 * glm::dvec3(std::cos(a), std::sin(a), 0);
  return test::volumeOf({160, 80, 40}, glm::dvec3(kVoxel), glm::dvec3(0), glm::dmat3(1.0), [&](glm::dvec3 p) {
    const double parent = softInside(test::distanceToSegment(p, {1, 5, 5}, {39, 5, 5}), kParentRadius), branch = softInside(test::distanceToSegment(p, kBranchPoint, end), kBranchRadius);
    return 100.0 + 900.0 * std::max(parent, branch);
  });
}

// The vessel that starts nearest the true branch point: the branch that leaves the parent.
int branchOf(const VesselTree& t) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(t.vesselCount()); ++i)
    if (t.parentIndex(i) >= 0 &&
        (best < 0 || glm::distance(t.pointsOf(i)[0].positionMm, kBranchPoint) < glm::distance(t.pointsOf(best)[0].positionMm, kBranchPoint)))
      best = i;
  return best;
}

TEST(BranchJunctions, ShallowBranchMovesBackToWhereTheAxesCross) {
  for (double angle : {20.0, 35.0, 60.0}) {
    const Volume v = shallowBranchAngiogram(angle);
    ExtractSettings settings;
    settings.seedsMm = {{3, 5, 5}};
    const ExtractResult moved = extractTree(v, settings);
    settings.junctions = false;
    const ExtractResult skeleton = extractTree(v, settings);
    const int b = branchOf(moved.tree);
    ASSERT_GE(b, 0) << angle;
    const auto branch = moved.tree.pointsOf(b);
    const double before = glm::distance(skeleton.tree.pointsOf(branchOf(skeleton.tree))[0].positionMm, kBranchPoint);
    const double after = glm::distance(branch[0].positionMm, kBranchPoint);
    EXPECT_EQ(moved.junctions.moved, 1u) << angle;
    EXPECT_LE(after, kParentRadius) << angle << " deg: within the parent's radius of the true branch point (the evaluation's reach)";
    EXPECT_LT(after, 0.5 * before) << angle << " deg: the skeleton's junction was " << before << " mm off";
    const auto parent = moved.tree.pointsOf(moved.tree.parentIndex(b));
    EXPECT_EQ(glm::distance(parent[static_cast<std::size_t>(moved.tree.vessels()[static_cast<std::size_t>(b)].parentPoint)].positionMm, branch[0].positionMm), 0.0)
        << "a branch starts on its parent's point";
    for (std::size_t k = 1; k < branch.size(); ++k) EXPECT_LE(glm::distance(branch[k - 1].positionMm, branch[k].positionMm), 2.0 * kVoxel) << angle;
  }
}

TEST(BranchJunctions, KeepsABranchThatBends) {
  JunctionReport report;
  // A branch that leaves across the parent and then turns parallel to it: followed back from
  // where it left, its line never enters the parent's lumen.
  VesselTreeBuilder b;
  const auto parent = straight({0, 0, 0}, {40, 0, 0}, kParentRadius);
  auto branch = straight({10, 0, 0}, {10, 6, 0}, kBranchRadius);
  const auto along = straight({10, 6, 0}, {30, 6, 0}, kBranchRadius);
  branch.insert(branch.end(), along.begin() + 1, along.end());
  b.addVessel(1, Vessel::kNoParent, -1, parent);
  branch[0] = parent[40];
  b.addVessel(2, 1, 40, branch);
  const VesselTree bent = std::move(b).build();
  const VesselTree kept = relocateJunctions(bent, kVoxelOfTheTrees, {}, &report);
  EXPECT_LE(glm::distance(kept.pointsOf(1)[0].positionMm, glm::dvec3(10, 0, 0)), 0.5);
  EXPECT_EQ(kept.pointsOf(1).size(), bent.pointsOf(1).size());
}

// A parent along x, a straight branch at 30 degrees from (10, 0, 0) and a grandchild across it.
TEST(BranchJunctions, AGrandchildStaysOnItsParentsPoint) {
  const glm::dvec3 dir(std::cos(M_PI / 6), std::sin(M_PI / 6), 0);
  VesselTreeBuilder b;
  const auto parent = straight({0, 0, 0}, {40, 0, 0}, kParentRadius);
  auto branch = straight({10, 0, 0}, glm::dvec3(10, 0, 0) + 20.0 * dir, kBranchRadius);
  const std::size_t at = branch.size() - 20;
  auto grandchild = straight(branch[at].positionMm, branch[at].positionMm + glm::dvec3(0, 0, 8), 0.5);
  b.addVessel(1, Vessel::kNoParent, -1, parent);
  branch[0] = parent[40];
  b.addVessel(2, 1, 40, branch);
  grandchild[0] = branch[at];
  b.addVessel(3, 2, static_cast<int>(at), grandchild);
  const VesselTree before = std::move(b).build(), t = relocateJunctions(before, kVoxelOfTheTrees);
  const Vessel& g = t.vessels()[2];
  ASSERT_LT(static_cast<std::size_t>(g.parentPoint), t.pointsOf(1).size());
  EXPECT_EQ(glm::distance(t.pointsOf(1)[static_cast<std::size_t>(g.parentPoint)].positionMm, t.pointsOf(2)[0].positionMm), 0.0) << "on its parent's point";
  EXPECT_LE(glm::distance(t.pointsOf(2)[0].positionMm, before.pointsOf(2)[0].positionMm), 1e-9) << "where the straight axes cross: unchanged";
}

}  // namespace
}  // namespace tc
