#include "space_colonization.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tc {

namespace {

// For each unsupplied point, the nearest node within reach that may grow (-1 if none).
std::vector<int> nearestNodes(const std::vector<GrowthNode>& nodes, const std::vector<char>& mayGrow, const std::vector<glm::dvec3>& space, double reach) {
  std::vector<int> nearest(space.size(), -1);
  for (std::size_t s = 0; s < space.size(); ++s) {
    double best = reach * reach;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (!mayGrow[n]) continue;
      const glm::dvec3 d = space[s] - nodes[n].p;
      const double d2 = glm::dot(d, d);
      if (d2 < best) best = d2, nearest[s] = static_cast<int>(n);
    }
  }
  return nearest;
}

// Drops the points within `radius` of p.
void supply(std::vector<glm::dvec3>& space, const glm::dvec3& p, double radius) {
  std::erase_if(space, [&](const glm::dvec3& s) { return glm::distance(s, p) < radius; });
}

// Whether node n may branch: no other branch point within `hops` nodes up or down its course.
bool mayBranch(const std::vector<GrowthNode>& nodes, const std::vector<std::vector<int>>& children, int n, int hops) {
  for (int k = 0, up = nodes[static_cast<std::size_t>(n)].parent; k < hops && up >= 0; ++k, up = nodes[static_cast<std::size_t>(up)].parent)
    if (children[static_cast<std::size_t>(up)].size() > 1) return false;
  int down = n;
  for (int k = 0; k < hops && children[static_cast<std::size_t>(down)].size() == 1; ++k) {
    down = children[static_cast<std::size_t>(down)][0];
    if (children[static_cast<std::size_t>(down)].size() > 1) return false;
  }
  return true;
}

}  // namespace

std::vector<GrowthNode> colonize(std::vector<GrowthNode> nodes, std::vector<glm::dvec3> space, const ColonizationOptions& o) {
  std::vector<std::vector<int>> children(nodes.size());
  for (std::size_t n = 0; n < nodes.size(); ++n)
    if (nodes[n].parent >= 0) children[static_cast<std::size_t>(nodes[n].parent)].push_back(static_cast<int>(n));
  const int gapHops = static_cast<int>(std::ceil(o.branchGapMm / o.stepMm));
  for (const GrowthNode& n : nodes) supply(space, n.p, o.supplyMm);
  for (int it = 0; it < o.maxIterations && !space.empty(); ++it) {
    std::vector<char> mayGrow(nodes.size());
    for (std::size_t n = 0; n < nodes.size(); ++n)
      mayGrow[n] = children[n].empty() || (static_cast<int>(children[n].size()) < o.maxChildren && mayBranch(nodes, children, static_cast<int>(n), gapHops));
    const std::vector<int> nearest = nearestNodes(nodes, mayGrow, space, o.reachMm);
    std::vector<glm::dvec3> pull(nodes.size(), glm::dvec3(0));
    for (std::size_t s = 0; s < space.size(); ++s)
      if (nearest[s] >= 0) pull[static_cast<std::size_t>(nearest[s])] += glm::normalize(space[s] - nodes[static_cast<std::size_t>(nearest[s])].p);
    const std::size_t before = nodes.size();
    for (std::size_t n = 0; n < before; ++n) {
      if (glm::length(pull[n]) < 1e-9) continue;
      const glm::dvec3 p = nodes[n].p + o.stepMm * glm::normalize(pull[n]);
      // A step onto a node already there (two pulls that cancel, or the same step again) is
      // no growth.
      const bool taken = std::any_of(nodes.begin(), nodes.end(), [&](const GrowthNode& m) { return glm::distance(m.p, p) < 0.5 * o.stepMm; });
      if (taken) continue;
      children[n].push_back(static_cast<int>(nodes.size()));
      nodes.push_back({p, static_cast<int>(n)});
      children.emplace_back();
    }
    if (nodes.size() == before) break;  // every pull is spent
    for (std::size_t n = before; n < nodes.size(); ++n) supply(space, nodes[n].p, o.supplyMm);
  }
  return nodes;
}

}  // namespace tc
