#include "skeleton_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>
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

// An edge's width: its thinner end's radius (the growth's order, and what ties along a cycle).
double widthOf(const SkeletonGraph& g, int a, int b) { return std::min(g.radius[static_cast<std::size_t>(a)], g.radius[static_cast<std::size_t>(b)]); }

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
    double width;  // widthOf(from, to)
    int from, to;
    bool operator<(const Edge& o) const { return width < o.width || (width == o.width && to > o.to); }
  };
  std::priority_queue<Edge> q;
  const auto reach = [&](int a) {
    s.reached[static_cast<std::size_t>(a)] = 1;
    for (int b : g.neighbours[static_cast<std::size_t>(a)])
      if (!s.reached[static_cast<std::size_t>(b)]) q.push({widthOf(g, a, b), a, b});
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

// The nodes from `a` up to and including `stop` (up to the root when `stop` is not an
// ancestor), at most `limit` of them.
std::vector<int> pathUp(const Spanning& s, int a, int stop, std::size_t limit = std::numeric_limits<std::size_t>::max()) {
  std::vector<int> out;
  for (int x = a; x >= 0 && out.size() < limit; x = s.parent[static_cast<std::size_t>(x)]) {
    out.push_back(x);
    if (x == stop) break;
  }
  return out;
}

// The lowest common ancestor of a and b, or -1 (different trees); only within `steps` parents of
// each when `steps` is given. `mark` holds a stamp per node, `stamp` new for each call.
int commonAncestor(const Spanning& s, int a, int b, std::vector<int>& mark, int stamp, std::size_t steps = std::numeric_limits<std::size_t>::max()) {
  for (int x : pathUp(s, a, -1, steps)) mark[static_cast<std::size_t>(x)] = stamp;
  for (int x : pathUp(s, b, -1, steps))
    if (mark[static_cast<std::size_t>(x)] == stamp) return x;
  return -1;
}

void detach(Spanning& s, int child) {
  auto& siblings = s.children[static_cast<std::size_t>(s.parent[static_cast<std::size_t>(child)])];
  siblings.erase(std::find(siblings.begin(), siblings.end(), child));
  s.parent[static_cast<std::size_t>(child)] = -1;
}

void attach(Spanning& s, int child, int parent) {
  s.parent[static_cast<std::size_t>(child)] = parent;
  s.children[static_cast<std::size_t>(parent)].push_back(child);
}

// Cuts the tree edge (path[k], path[k + 1]) and joins path[0] to `other` instead: path[0..k]
// turn over, so that what hung from path[k] now hangs from `other` through path[0].
void moveCut(Spanning& s, const std::vector<int>& path, std::size_t k, int other) {
  detach(s, path[k]);
  for (std::size_t i = k; i > 0; --i) {
    detach(s, path[i - 1]);
    attach(s, path[i], path[i - 1]);
  }
  attach(s, path[0], other);
}

// The length of the run of edges of width w from path[0] up `path`, and their number.
std::pair<double, std::size_t> tiedRun(const SkeletonGraph& g, const std::vector<int>& path, double w) {
  double length = 0;
  std::size_t n = 0;
  for (; n + 1 < path.size() && widthOf(g, path[n], path[n + 1]) == w; ++n) length += stepMm(g, path[n], path[n + 1]);
  return {length, n};
}

// Where widths tie along a cycle (a thin vessel a voxel wide, whose distance map is the same
// half voxel at every node), the widest-first growth breaks the cycle wherever the voxel order
// lets one front sweep through the tie, often beside a junction, leaving it a stub too short to
// place. The tie says nothing about where the vessels part, so each such cut moves to the
// middle of its run of tied edges (by length): each side keeps half of the thin stretch.
// Each edge (a, b) outside the tree closes a cycle. Cycles of at most 2 x smallLoopSteps + 1
// edges are the 26-neighbourhood's own and stay as they are.
void centreTiedCuts(const SkeletonGraph& g, Spanning& s, std::size_t smallLoopSteps) {
  std::vector<int> mark(g.position.size(), -1);
  int stamp = 0;
  for (int a = 0; a < static_cast<int>(g.position.size()); ++a)
    for (int b : g.neighbours[static_cast<std::size_t>(a)]) {
      if (b < a || s.parent[static_cast<std::size_t>(a)] == b || s.parent[static_cast<std::size_t>(b)] == a) continue;
      if (commonAncestor(s, a, b, mark, stamp++, smallLoopSteps + 1) >= 0) continue;
      const int top = commonAncestor(s, a, b, mark, stamp++);
      if (top < 0) continue;
      const double w = widthOf(g, a, b);
      const std::vector<int> upA = pathUp(s, a, top), upB = pathUp(s, b, top);
      const auto [lengthA, edgesA] = tiedRun(g, upA, w);
      const auto [lengthB, edgesB] = tiedRun(g, upB, w);
      const double half = 0.5 * (lengthA + stepMm(g, a, b) + lengthB);
      if (lengthA <= half && lengthB <= half) continue;  // the cut holds the run's middle
      const bool onA = lengthA > half;
      const std::vector<int>& side = onA ? upA : upB;
      // From that side's far end towards the cut, the edge (side[k], side[k + 1]) holding the middle.
      std::size_t k = (onA ? edgesA : edgesB) - 1;
      for (double walked = 0; k > 0 && walked + stepMm(g, side[k], side[k + 1]) < half; --k) walked += stepMm(g, side[k], side[k + 1]);
      moveCut(s, side, k, onA ? b : a);
    }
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
  if (settings.centreTiedCuts) centreTiedCuts(g, s, settings.smallLoopSteps);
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
