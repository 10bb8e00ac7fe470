#include "cerebral_tree.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "deterministic_random.h"
#include "space_colonization.h"

namespace tc {

namespace {

// The grown nodes as a tree: children, the terminals each feeds, and the radius of the segment
// from its parent into it. A cut node and everything below it are no longer part of the tree.
struct NodeTree {
  std::vector<GrowthNode> nodes;
  std::vector<std::vector<int>> children;
  std::vector<char> cut;
  std::vector<int> terminals;
  std::vector<double> radius, arc;  // arc: path length from the root
  std::vector<int> root, depth;

  explicit NodeTree(std::vector<GrowthNode> grown) : nodes(std::move(grown)), children(nodes.size()), cut(nodes.size(), 0) {
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (nodes[n].parent >= 0) children[static_cast<std::size_t>(nodes[n].parent)].push_back(static_cast<int>(n));
  }
  bool alive(int n) const { return !cut[static_cast<std::size_t>(n)]; }
  std::vector<int> liveChildren(int n) const {
    std::vector<int> c;
    for (int k : children[static_cast<std::size_t>(n)])
      if (alive(k)) c.push_back(k);
    return c;
  }
};

// Cuts node n and everything below it.
void cutBelow(NodeTree& t, int n) {
  t.cut[static_cast<std::size_t>(n)] = 1;
  for (int c : t.children[static_cast<std::size_t>(n)])
    if (t.alive(c)) cutBelow(t, c);
}

// Terminals, radii (Murray's law through the terminals fed, scaled so each root has the root
// radius unless its terminals would then be thinner than the minimum), arc length and depth.
void deriveRadii(NodeTree& t, const CerebralTreeOptions& o) {
  const std::size_t n = t.nodes.size();
  t.terminals.assign(n, 0);
  t.radius.assign(n, 0);
  t.arc.assign(n, 0);
  t.root.assign(n, -1);
  t.depth.assign(n, 0);
  for (std::size_t i = n; i-- > 0;) {  // every node comes after its parent
    if (!t.alive(static_cast<int>(i))) continue;
    if (t.terminals[i] == 0) t.terminals[i] = 1;
    const int p = t.nodes[i].parent;
    if (p >= 0) t.terminals[static_cast<std::size_t>(p)] += t.terminals[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!t.alive(static_cast<int>(i))) continue;
    const int p = t.nodes[i].parent;
    if (p < 0) {
      t.root[i] = static_cast<int>(i);
      continue;
    }
    const auto pp = static_cast<std::size_t>(p);
    t.root[i] = t.root[pp];
    t.arc[i] = t.arc[pp] + glm::distance(t.nodes[i].p, t.nodes[pp].p);
    t.depth[i] = t.depth[pp] + 1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!t.alive(static_cast<int>(i))) continue;
    const double rootTerminals = t.terminals[static_cast<std::size_t>(t.root[i])];
    const double terminalRadius = std::max(o.minRadiusMm, o.rootRadiusMm / std::cbrt(rootTerminals));
    t.radius[i] = terminalRadius * std::cbrt(static_cast<double>(t.terminals[i]));
  }
}

// Cuts the terminal spurs shorter than `length` (a branch that found its territory at once):
// they read as bumps, not vessels. True when any was cut.
bool cutSpurs(NodeTree& t, double length) {
  bool any = false;
  for (std::size_t i = 0; i < t.nodes.size(); ++i) {
    if (!t.alive(static_cast<int>(i)) || !t.liveChildren(static_cast<int>(i)).empty()) continue;
    // Up from the terminal to the branch point it hangs from.
    int n = static_cast<int>(i), p = t.nodes[i].parent;
    while (p >= 0 && t.liveChildren(p).size() == 1) n = p, p = t.nodes[static_cast<std::size_t>(p)].parent;
    if (p < 0) continue;  // a root's own course
    if (t.arc[i] - t.arc[static_cast<std::size_t>(p)] < length) {
      cutBelow(t, n);
      any = true;
    }
  }
  return any;
}

// The path length between two nodes through the tree (infinite across roots).
double pathBetween(const NodeTree& t, int a, int b) {
  if (t.root[static_cast<std::size_t>(a)] != t.root[static_cast<std::size_t>(b)]) return 1e300;
  const double arcA = t.arc[static_cast<std::size_t>(a)], arcB = t.arc[static_cast<std::size_t>(b)];
  while (a != b) {
    if (t.depth[static_cast<std::size_t>(a)] >= t.depth[static_cast<std::size_t>(b)])
      a = t.nodes[static_cast<std::size_t>(a)].parent;
    else
      b = t.nodes[static_cast<std::size_t>(b)].parent;
  }
  return arcA + arcB - 2 * t.arc[static_cast<std::size_t>(a)];
}

// One pass: cuts the thinner side of every pair of nodes whose tubes meet though the tree
// does not join them there; false when there was none.
bool cutCollisions(NodeTree& t, double stepMm) {
  bool any = false;
  for (std::size_t a = 0; a < t.nodes.size(); ++a)
    for (std::size_t b = a + 1; b < t.nodes.size(); ++b) {
      if (!t.alive(static_cast<int>(a)) || !t.alive(static_cast<int>(b))) continue;
      const double touch = t.radius[a] + t.radius[b] + 0.5 * stepMm + 0.3;
      if (glm::distance(t.nodes[a].p, t.nodes[b].p) >= touch) continue;
      if (pathBetween(t, static_cast<int>(a), static_cast<int>(b)) < 3.0 * touch + 2.0 * stepMm) continue;  // near a shared branch point
      cutBelow(t, t.terminals[a] < t.terminals[b] ? static_cast<int>(a) : static_cast<int>(b));
      any = true;
    }
  return any;
}

// Smooths the nodes' course (each moves halfway to the mean of its neighbours); roots and
// terminals stay.
void smooth(NodeTree& t, int passes) {
  for (int pass = 0; pass < passes; ++pass) {
    std::vector<glm::dvec3> moved(t.nodes.size());
    for (std::size_t i = 0; i < t.nodes.size(); ++i) {
      moved[i] = t.nodes[i].p;
      const std::vector<int> kids = t.liveChildren(static_cast<int>(i));
      if (!t.alive(static_cast<int>(i)) || t.nodes[i].parent < 0 || kids.empty()) continue;
      glm::dvec3 mean = t.nodes[static_cast<std::size_t>(t.nodes[i].parent)].p;
      for (int k : kids) mean += t.nodes[static_cast<std::size_t>(k)].p;
      moved[i] = 0.5 * t.nodes[i].p + 0.5 * mean / static_cast<double>(kids.size() + 1);
    }
    for (std::size_t i = 0; i < t.nodes.size(); ++i) t.nodes[i].p = moved[i];
  }
}

glm::dvec3 catmullRom(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d, double s) {
  return 0.5 * (2.0 * b + (c - a) * s + (2.0 * a - 5.0 * b + 4.0 * c - d) * s * s + (3.0 * b - a - 3.0 * c + d) * s * s * s);
}

// The node path of the vessel that starts at `first` (after `branch`, its parent's node, or -1
// for a root): on through the child feeding the most terminals each time.
std::vector<int> vesselCourse(const NodeTree& t, int branch, int first) {
  std::vector<int> course;
  if (branch >= 0) course.push_back(branch);
  for (int n = first; n >= 0;) {
    course.push_back(n);
    int next = -1;
    for (int c : t.liveChildren(n))
      if (next < 0 || t.terminals[static_cast<std::size_t>(c)] > t.terminals[static_cast<std::size_t>(next)]) next = c;
    n = next;
  }
  return course;
}

// The vessel's points along a spline through its course at about `stepMm`; a point between two
// nodes has the radius of the segment into the later one, and the first point of a branch the
// branch's radius. nodePoint[k] is the index of course[k]'s point.
std::vector<TubePoint> vesselPoints(const NodeTree& t, const std::vector<int>& course, bool isBranch, double stepMm, std::vector<int>& nodePoint) {
  std::vector<TubePoint> pts;
  const auto at = [&](int k) { return t.nodes[static_cast<std::size_t>(course[static_cast<std::size_t>(std::clamp(k, 0, static_cast<int>(course.size()) - 1))])].p; };
  const auto radius = [&](int k) { return t.radius[static_cast<std::size_t>(course[static_cast<std::size_t>(k)])]; };
  nodePoint.assign(course.size(), 0);
  const int last = static_cast<int>(course.size()) - 1;
  for (int k = 0; k < last; ++k) {
    nodePoint[static_cast<std::size_t>(k)] = static_cast<int>(pts.size());
    pts.push_back({at(k), k == 0 && isBranch ? radius(1) : radius(k)});
    const int sub = std::max(1, static_cast<int>(std::lround(glm::distance(at(k), at(k + 1)) / stepMm)));
    for (int s = 1; s < sub; ++s) pts.push_back({catmullRom(at(k - 1), at(k), at(k + 1), at(k + 2), static_cast<double>(s) / sub), radius(k + 1)});
  }
  nodePoint[static_cast<std::size_t>(last)] = static_cast<int>(pts.size());
  pts.push_back({at(last), radius(last)});
  return pts;
}

// The node tree as vessels: each root's course first, then the branches off it, breadth first.
VesselTree toVessels(const NodeTree& t, double stepMm) {
  struct Pending {
    int parentId, parentPoint, branchNode, firstNode;
  };
  std::vector<Pending> queue;
  for (std::size_t i = 0; i < t.nodes.size(); ++i)
    if (t.nodes[i].parent < 0 && t.alive(static_cast<int>(i))) queue.push_back({Vessel::kNoParent, -1, -1, static_cast<int>(i)});
  VesselTreeBuilder builder;
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const Pending v = queue[q];
    const int id = static_cast<int>(q) + 1;
    const std::vector<int> course = vesselCourse(t, v.branchNode, v.firstNode);
    std::vector<int> nodePoint;
    builder.addVessel(id, v.parentId, v.parentPoint, vesselPoints(t, course, v.branchNode >= 0, stepMm, nodePoint));
    for (std::size_t k = v.branchNode >= 0 ? 1 : 0; k + 1 < course.size(); ++k)
      for (int c : t.liveChildren(course[k]))
        if (c != course[k + 1]) queue.push_back({id, nodePoint[k], course[k], c});
  }
  return std::move(builder).build();
}

// The tissue to supply: one point per cell of a jittered grid filling the box inside a margin.
std::vector<glm::dvec3> tissue(const CerebralTreeOptions& o, DeterministicRandom& rng) {
  const glm::dvec3 lo = o.lo + 1.5 * o.rootRadiusMm, hi = o.hi - 1.5 * o.rootRadiusMm, size = hi - lo;
  const double cell = std::cbrt(size.x * size.y * size.z / std::max(1, o.territories));
  const glm::ivec3 dims = glm::max(glm::ivec3(1), glm::ivec3(glm::round(size / cell)));
  std::vector<glm::dvec3> points;
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) {
        const glm::dvec3 u(rng.uniform(0.15, 0.85), rng.uniform(0.15, 0.85), rng.uniform(0.15, 0.85));
        points.push_back(lo + (glm::dvec3(x, y, z) + u) * size / glm::dvec3(dims));
      }
  return points;
}

// The roots: trunks rising from the box's floor, two carotid-like ones side by side at the
// front and a basilar-like one behind.
std::vector<GrowthNode> trunks(const CerebralTreeOptions& o, double stepMm, DeterministicRandom& rng) {
  const glm::dvec3 size = o.hi - o.lo;
  std::vector<GrowthNode> nodes;
  for (int r = 0; r < o.roots; ++r) {
    const double u = o.roots == 1 ? 0.5 : static_cast<double>(r) / (o.roots - 1);
    glm::dvec3 p(o.lo.x + size.x * (0.3 + 0.4 * u), o.lo.y + size.y * (r % 2 ? 0.62 : 0.38), o.lo.z + 1.5 * o.rootRadiusMm);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15), 1));
    nodes.push_back({p, -1});
    for (double rise = stepMm; rise < 0.3 * size.z; rise += stepMm) nodes.push_back({p += stepMm * dir, static_cast<int>(nodes.size()) - 1});
  }
  return nodes;
}

}  // namespace

VesselTree growCerebralTree(const CerebralTreeOptions& o) {
  DeterministicRandom rng(o.seed);
  const double extent = std::min({o.hi.x - o.lo.x, o.hi.y - o.lo.y, 2.0 * (o.hi.z - o.lo.z)});
  ColonizationOptions c;
  c.stepMm = extent / 50.0;
  c.reachMm = extent / 4.0;
  c.supplyMm = 2.5 * c.stepMm;
  NodeTree t(colonize(trunks(o, c.stepMm, rng), tissue(o, rng), c));
  deriveRadii(t, o);
  if (cutSpurs(t, std::max(2.0 * c.stepMm, 4.0))) deriveRadii(t, o);
  while (cutCollisions(t, c.stepMm)) deriveRadii(t, o);
  smooth(t, 8);
  return toVessels(t, o.stepMm);
}

}  // namespace tc
