// Branch points moved back to where a branch's axis meets its parent's.
#include <gtest/gtest.h>

#include <cmath>

#include "model/extraction/branch_junctions.h"

namespace tc {
namespace {

constexpr double kParentRadius = 2.0, kBranchRadius = 0.8, kStep = 0.25;

std::vector<TubePoint> straight(glm::dvec3 from, glm::dvec3 to, double radius) {
  std::vector<TubePoint> pts;
  const int n = static_cast<int>(std::lround(glm::distance(from, to) / kStep));
  for (int k = 0; k <= n; ++k) pts.push_back({glm::mix(from, to, static_cast<double>(k) / n), radius});
  return pts;
}

// A parent along x; a branch leaving it at `angleDeg` from (10, 0, 0), drawn as a skeleton draws
// it: along the parent's axis to the junction, where the branch's axis leaves the parent's lumen
// (R / tan(angle) downstream), then straight to the branch's axis just past the parent's wall.
struct Scene {
  VesselTree tree;
  glm::dvec3 trueBranchPoint{10, 0, 0};
};

Scene shallowBranch(double angleDeg, bool withGrandchild = false) {
  const double a = angleDeg * M_PI / 180.0;
  const double junctionX = 10.0 + kStep * std::round(kParentRadius / std::tan(a) / kStep);
  const glm::dvec3 dir(std::cos(a), std::sin(a), 0), end = glm::dvec3(10, 0, 0) + 20.0 * dir;
  const glm::dvec3 onBranch = glm::dvec3(10, 0, 0) + (kParentRadius / std::sin(a) + 1.0) * dir;
  std::vector<TubePoint> branch = straight({junctionX, 0, 0}, onBranch, kBranchRadius);
  const auto rest = straight(onBranch, end, kBranchRadius);
  branch.insert(branch.end(), rest.begin() + 1, rest.end());
  VesselTreeBuilder b;
  const auto parent = straight({0, 0, 0}, {40, 0, 0}, kParentRadius);
  b.addVessel(1, Vessel::kNoParent, -1, parent);
  branch[0] = parent[static_cast<std::size_t>(std::lround(junctionX / kStep))];
  b.addVessel(2, 1, static_cast<int>(std::lround(junctionX / kStep)), branch);
  if (withGrandchild) {
    const std::size_t at = branch.size() - 20;
    auto g = straight(branch[at].positionMm, branch[at].positionMm + glm::dvec3(0, 0, 8), 0.5);
    g[0] = branch[at];
    b.addVessel(3, 2, static_cast<int>(at), g);
  }
  return {std::move(b).build()};
}

TEST(BranchJunctions, ShallowBranchMovesBackToTheParentsAxis) {
  for (double angle : {20.0, 35.0, 60.0}) {  // the skeleton's junction 5.5, 2.9 and 1.2 mm downstream
    const Scene s = shallowBranch(angle);
    JunctionReport report;
    const VesselTree t = relocateJunctions(s.tree, {}, &report);
    EXPECT_EQ(report.moved, 1u) << angle;
    const auto branch = t.pointsOf(1);
    const double before = glm::distance(s.tree.pointsOf(1)[0].positionMm, s.trueBranchPoint), after = glm::distance(branch[0].positionMm, s.trueBranchPoint);
    EXPECT_LE(after, kParentRadius) << angle << " deg: within the parent's radius of the true branch point (the evaluation's reach)";
    EXPECT_LT(after, 0.5 * before) << angle << " deg";
    EXPECT_NEAR(branch[0].positionMm.y, 0.0, 1e-9) << "a branch starts on its parent's point";
    const auto parent = t.pointsOf(0);
    EXPECT_EQ(glm::distance(parent[static_cast<std::size_t>(t.vessels()[1].parentPoint)].positionMm, branch[0].positionMm), 0.0);
    for (std::size_t k = 1; k < branch.size(); ++k) EXPECT_LE(glm::distance(branch[k - 1].positionMm, branch[k].positionMm), 2.0 * kStep);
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
  const VesselTree kept = relocateJunctions(bent, {}, &report);
  EXPECT_LE(glm::distance(kept.pointsOf(1)[0].positionMm, glm::dvec3(10, 0, 0)), 0.5);
  EXPECT_EQ(kept.pointsOf(1).size(), bent.pointsOf(1).size());
}

TEST(BranchJunctions, AGrandchildStaysOnItsParentsPoint) {
  const Scene s = shallowBranch(30.0, true);
  const VesselTree t = relocateJunctions(s.tree);
  const Vessel& g = t.vessels()[2];
  const auto branch = t.pointsOf(1);
  ASSERT_LT(static_cast<std::size_t>(g.parentPoint), branch.size());
  EXPECT_EQ(glm::distance(branch[static_cast<std::size_t>(g.parentPoint)].positionMm, t.pointsOf(2)[0].positionMm), 0.0);
  EXPECT_EQ(glm::distance(t.pointsOf(2)[0].positionMm, s.tree.pointsOf(2)[0].positionMm), 0.0) << "its place is unchanged";
}

}  // namespace
}  // namespace tc
