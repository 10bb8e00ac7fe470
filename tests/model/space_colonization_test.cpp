// Space colonisation: growth toward the points to supply, branching where they lie apart, no
// trifurcation, branch points apart, every node after its parent.
#include <gtest/gtest.h>

#include <map>

#include "model/space_colonization.h"

namespace tc {
namespace {

TEST(SpaceColonization, GrowsTowardItsPointsAndSuppliesThem) {
  const std::vector<GrowthNode> roots{{{0, 0, 0}, -1}};
  const std::vector<glm::dvec3> space{{0, 0, 5}, {0, 0, 10}};
  ColonizationOptions o;
  const auto nodes = colonize(roots, space, o);
  ASSERT_GT(nodes.size(), 8u);
  EXPECT_NEAR(nodes.back().p.z, 10 - o.supplyMm, o.stepMm) << "it stops where the last point is supplied";
  for (const GrowthNode& n : nodes) EXPECT_NEAR(glm::length(glm::dvec2(n.p.x, n.p.y)), 0, 1e-9) << "straight toward them";
}

TEST(SpaceColonization, BranchesWherePointsLieApartButNotTooClose) {
  const std::vector<GrowthNode> roots{{{0, 0, 0}, -1}};
  std::vector<glm::dvec3> space;
  for (int k = 0; k < 8; ++k) space.push_back({k % 2 ? 8.0 : -8.0, (k / 2) * 3.0 - 4.5, 6.0 + k});
  ColonizationOptions o;
  const auto nodes = colonize(roots, space, o);
  std::map<int, int> children;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].parent < 0) continue;
    EXPECT_LT(nodes[n].parent, static_cast<int>(n)) << "after its parent";
    ++children[nodes[n].parent];
  }
  int branches = 0;
  for (const auto& [node, count] : children) {
    EXPECT_LE(count, o.maxChildren);
    branches += count > 1;
  }
  EXPECT_GE(branches, 1);
  // Branch points keep their gap along the tree.
  for (const auto& [a, ca] : children)
    for (int up = nodes[static_cast<std::size_t>(a)].parent, k = 1; ca > 1 && up >= 0 && k * o.stepMm < o.branchGapMm; up = nodes[static_cast<std::size_t>(up)].parent, ++k)
      EXPECT_LE(children[up], 1) << "branch points " << a << " and " << up;
}

TEST(SpaceColonization, NothingInReachGrowsNothing) {
  const std::vector<GrowthNode> roots{{{0, 0, 0}, -1}};
  ColonizationOptions o;
  EXPECT_EQ(colonize(roots, {{100, 0, 0}}, o).size(), 1u);
  EXPECT_EQ(colonize(roots, {}, o).size(), 1u);
}

}  // namespace
}  // namespace tc
