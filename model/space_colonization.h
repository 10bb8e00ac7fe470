#pragma once
// Space colonisation (Runions et al. 2007): a tree grown toward points that stand for the
// space still to be supplied. Each step every such point pulls the nearest node within reach
// that may still grow (a tip, or a node with one child and no branch point near it);
// a pulled node grows one step toward the mean direction of its points; points a node comes
// near are supplied and drop out. Branches arise where a node's points lie apart, and the
// tree divides the space among its branches as arteries divide tissue.
#include <vector>

#include <glm/glm.hpp>

namespace tc {

struct GrowthNode {
  glm::dvec3 p;
  int parent = -1;  // index into the same list; -1 for a root
};

struct ColonizationOptions {
  double stepMm = 1.0;     // a node's growth per iteration
  double reachMm = 12.0;   // how far a point pulls
  double supplyMm = 2.0;   // a point this close to a node is supplied
  int maxChildren = 2;     // no trifurcations
  double branchGapMm = 3.0;  // no two branch points closer along a vessel
  int maxIterations = 1000;
};

// Grows `nodes` (the roots and any trunk already laid) toward `space`; returns every node, the
// given ones first, each after its parent.
std::vector<GrowthNode> colonize(std::vector<GrowthNode> nodes, std::vector<glm::dvec3> space, const ColonizationOptions& options);

}  // namespace tc
