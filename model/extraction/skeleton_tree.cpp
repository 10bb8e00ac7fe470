#include "skeleton_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>

#include "../input_error.h"

namespace tc {

namespace {

// The skeleton as a graph: node k is a skeleton voxel, with its world position and radius.
struct SkeletonGraph {
  std::vector<glm::dvec3> position;
  std::vector<double> radius;
  std::vector<std::vector<int>> neighbours;
};

SkeletonGraph graphOf(const Volume& grid, const std::vector<std::uint8_t>& skeleton, const DistanceMap& distanceMm) {
  SkeletonGraph g;
  std::unordered_map<std::int64_t, int> node;
  const auto n = grid.dims;
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(skeleton.size()); ++i) {
    if (!skeleton[static_cast<std::size_t>(i)]) continue;
    node[i] = static_cast<int>(g.position.size());
    g.position.push_back(grid.worldFromIndex(glm::dvec3(i % n[0], i / n[0] % n[1], i / (n[0] * n[1]))));
    g.radius.push_back(distanceMm[static_cast<std::size_t>(i)]);
  }
  g.neighbours.resize(g.position.size());
  for (const auto& [i, k] : node) {
    const std::int64_t x = i % n[0], y = i / n[0] % n[1], z = i / (n[0] * n[1]);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (!dx && !dy && !dz) continue;
          const std::int64_t xx = x + dx, yy = y + dy, zz = z + dz;
          if (xx < 0 || yy < 0 || zz < 0 || xx >= n[0] || yy >= n[1] || zz >= n[2]) continue;
          const auto it = node.find(xx + n[0] * (yy + n[1] * zz));
          if (it != node.end()) g.neighbours[static_cast<std::size_t>(k)].push_back(it->second);
        }
  }
  for (auto& nb : g.neighbours) std::sort(nb.begin(), nb.end());  // deterministic order
  return g;
}

// A spanning forest grown from each root in turn, widest way first (Prim's algorithm on the
// radius): where two vessels touch, the skeleton's cycle is broken at the thin neck between them,
// not wherever a breadth-first search happens to meet itself. A root already reached is skipped.
struct Spanning {
  std::vector<int> parent;                 // -1 for the roots and for nodes not reached
  std::vector<std::vector<int>> children;  // in discovery order
  std::vector<int> roots;
  std::vector<char> reached;
};

Spanning emptySpanning(std::size_t nodes) {
  Spanning s;
  s.parent.assign(nodes, -1);
  s.children.resize(nodes);
  s.reached.assign(nodes, 0);
  return s;
}

void spanFrom(const SkeletonGraph& g, Spanning& s, int root) {
  if (s.reached[static_cast<std::size_t>(root)]) return;
  s.roots.push_back(root);
  struct Edge {
    double width;  // the thinner end's radius
    int from, to;
    bool operator<(const Edge& o) const { return width < o.width || (width == o.width && to > o.to); }
  };
  std::priority_queue<Edge> q;
  const auto reach = [&](int a) {
    s.reached[static_cast<std::size_t>(a)] = 1;
    for (int b : g.neighbours[static_cast<std::size_t>(a)])
      if (!s.reached[static_cast<std::size_t>(b)]) q.push({std::min(g.radius[static_cast<std::size_t>(a)], g.radius[static_cast<std::size_t>(b)]), a, b});
  };
  reach(root);
  while (!q.empty()) {
    const Edge e = q.top();
    q.pop();
    if (s.reached[static_cast<std::size_t>(e.to)]) continue;
    s.parent[static_cast<std::size_t>(e.to)] = e.from;
    s.children[static_cast<std::size_t>(e.from)].push_back(e.to);
    reach(e.to);
  }
}

// The node nearest a point.
int nearestNode(const SkeletonGraph& g, const glm::dvec3& p) {
  int best = 0;
  for (std::size_t k = 1; k < g.position.size(); ++k)
    if (glm::distance(g.position[k], p) < glm::distance(g.position[static_cast<std::size_t>(best)], p)) best = static_cast<int>(k);
  return best;
}

// Roots at the given points first; then each part of the skeleton they do not reach is rooted
// at its thickest end (an artery's inflow), or its thickest node where it has no end (a loop).
Spanning spanForest(const SkeletonGraph& g, const std::vector<glm::dvec3>& rootsMm) {
  Spanning s = emptySpanning(g.position.size());
  for (const glm::dvec3& p : rootsMm) spanFrom(g, s, nearestNode(g, p));
  // Ends before other nodes, thicker first: the first node of a part met in this order roots it.
  std::vector<int> order(g.position.size());
  std::iota(order.begin(), order.end(), 0);
  const auto isEnd = [&](int k) { return g.neighbours[static_cast<std::size_t>(k)].size() <= 1; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (isEnd(a) != isEnd(b)) return isEnd(a);
    return g.radius[static_cast<std::size_t>(a)] > g.radius[static_cast<std::size_t>(b)];
  });
  for (int k : order) spanFrom(g, s, k);  // skips nodes already reached
  return s;
}

double stepMm(const SkeletonGraph& g, int a, int b) {
  return glm::distance(g.position[static_cast<std::size_t>(a)], g.position[static_cast<std::size_t>(b)]);
}

// Removes end branches shorter than spurFactor x the radius of the node they leave from; repeated
// until none is left, so that a frayed end goes too.
void pruneSpurs(const SkeletonGraph& g, Spanning& s, double spurFactor) {
  for (bool pruned = true; pruned;) {
    pruned = false;
    for (std::size_t leaf = 0; leaf < s.children.size(); ++leaf) {
      if (!s.children[leaf].empty() || s.parent[leaf] < 0) continue;
      // Walk up to the branch node.
      double length = 0;
      int a = static_cast<int>(leaf);
      while (s.parent[static_cast<std::size_t>(a)] >= 0 && s.children[static_cast<std::size_t>(s.parent[static_cast<std::size_t>(a)])].size() == 1 &&
             s.parent[static_cast<std::size_t>(s.parent[static_cast<std::size_t>(a)])] >= 0) {
        length += stepMm(g, a, s.parent[static_cast<std::size_t>(a)]);
        a = s.parent[static_cast<std::size_t>(a)];
      }
      const int branch = s.parent[static_cast<std::size_t>(a)];
      if (branch < 0 || s.children[static_cast<std::size_t>(branch)].size() < 2) continue;
      length += stepMm(g, a, branch);
      if (length >= spurFactor * g.radius[static_cast<std::size_t>(branch)]) continue;
      auto& siblings = s.children[static_cast<std::size_t>(branch)];
      siblings.erase(std::find(siblings.begin(), siblings.end(), a));
      for (int k = static_cast<int>(leaf); k != branch;) {  // detach the spur's nodes
        const int up = s.parent[static_cast<std::size_t>(k)];
        s.children[static_cast<std::size_t>(k)].clear();
        s.parent[static_cast<std::size_t>(k)] = -1;
        k = up;
      }
      pruned = true;
    }
  }
}

// The longest path (mm) from each node down its subtree, to choose which child continues a vessel.
std::vector<double> longestDown(const SkeletonGraph& g, const Spanning& s) {
  std::vector<int> order = s.roots;
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int c : s.children[static_cast<std::size_t>(order[k])]) order.push_back(c);
  std::vector<double> best(s.children.size(), 0.0);
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    for (int c : s.children[static_cast<std::size_t>(*it)])
      best[static_cast<std::size_t>(*it)] = std::max(best[static_cast<std::size_t>(*it)], best[static_cast<std::size_t>(c)] + stepMm(g, *it, c));
  return best;
}

std::vector<TubePoint> smoothed(std::vector<TubePoint> pts, int passes) {
  for (int p = 0; p < passes && pts.size() > 2; ++p) {
    std::vector<TubePoint> next = pts;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      next[i].positionMm = (pts[i - 1].positionMm + pts[i].positionMm + pts[i + 1].positionMm) / 3.0;
      next[i].radiusMm = (pts[i - 1].radiusMm + pts[i].radiusMm + pts[i + 1].radiusMm) / 3.0;
    }
    pts = std::move(next);
  }
  return pts;
}

struct PendingVessel {
  int start;             // first node (the branch point of its parent, or the root)
  int first;             // the node after it (-1 for the root vessel: starts at the root itself)
  int parentId, parentPoint;
};

}  // namespace

VesselTree skeletonToTree(const Volume& grid, const std::vector<std::uint8_t>& skeleton, const DistanceMap& distanceMm,
                          const std::vector<glm::dvec3>& rootsMm, const SkeletonTreeSettings& settings) {
  const SkeletonGraph g = graphOf(grid, skeleton, distanceMm);
  if (g.position.empty()) throw InputError("no vessels found");
  Spanning s = spanForest(g, rootsMm);
  pruneSpurs(g, s, settings.spurFactor);
  const std::vector<double> down = longestDown(g, s);
  VesselTreeBuilder builder;
  std::vector<PendingVessel> pending;
  for (auto it = s.roots.rbegin(); it != s.roots.rend(); ++it)  // the first root's tree first
    if (down[static_cast<std::size_t>(*it)] >= settings.minTreeLengthMm) pending.push_back({*it, -1, Vessel::kNoParent, -1});
  if (pending.empty()) throw InputError("no vessels found: every skeleton part is shorter than " + std::to_string(settings.minTreeLengthMm) + " mm");
  int nextId = 1;
  while (!pending.empty()) {
    const PendingVessel pv = pending.back();
    pending.pop_back();
    const int id = nextId++;
    std::vector<int> nodes{pv.start};
    int at = pv.first >= 0 ? pv.first : pv.start;
    if (pv.first >= 0) nodes.push_back(at);
    for (;;) {
      const auto& ch = s.children[static_cast<std::size_t>(at)];
      if (ch.empty()) break;
      // The child with the longest way down continues this vessel; the others branch off here.
      const int next = *std::max_element(ch.begin(), ch.end(), [&](int a, int b) {
        return down[static_cast<std::size_t>(a)] + stepMm(g, at, a) < down[static_cast<std::size_t>(b)] + stepMm(g, at, b);
      });
      for (int c : ch)
        if (c != next) pending.push_back({at, c, id, static_cast<int>(nodes.size()) - 1});
      nodes.push_back(next);
      at = next;
    }
    std::vector<TubePoint> pts;
    for (int k : nodes) pts.push_back({g.position[static_cast<std::size_t>(k)], std::max(1e-3, g.radius[static_cast<std::size_t>(k)])});
    builder.addVessel(id, pv.parentId, pv.parentPoint, smoothed(std::move(pts), settings.smoothingPasses));
  }
  return std::move(builder).build();
}

}  // namespace tc
