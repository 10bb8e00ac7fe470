#include "branch_junctions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <thread>
#include <vector>

#include "axis_lines.h"

namespace tc {

namespace {

std::size_t nearestPoint(std::span<const TubePoint> axis, const glm::dvec3& x) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < axis.size(); ++k)
    if (glm::distance(axis[k].positionMm, x) < glm::distance(axis[best].positionMm, x)) best = k;
  return best;
}

// The branch's first point outside the parent's lumen (its size when there is none).
std::size_t exitFromParent(std::span<const TubePoint> parent, std::span<const TubePoint> branch) {
  std::size_t exit = 1;
  while (exit < branch.size()) {
    const AxisFoot f = footOnAxis(parent, branch[exit].positionMm);
    if (f.distanceMm > f.radiusMm) break;
    ++exit;
  }
  return exit;
}

// The positions of the points from `from` to the end (step 1) or to the start (step -1).
std::vector<glm::dvec3> positions(std::span<const TubePoint> pts, std::size_t from, std::ptrdiff_t step) {
  std::vector<glm::dvec3> out;
  for (auto k = static_cast<std::ptrdiff_t>(from); k >= 0 && k < static_cast<std::ptrdiff_t>(pts.size()); k += step)
    out.push_back(pts[static_cast<std::size_t>(k)].positionMm);
  return out;
}

// Where the straight parts of the branch, of the parent upstream and of the parent downstream of
// the junction cross; none when the branch has no straight part or the crossing is out of reach.
std::optional<glm::dvec3> crossingOfAxes(std::span<const TubePoint> parent, std::span<const TubePoint> branch, std::size_t attach,
                                         std::size_t exit, double voxelMm, const JunctionSettings& s) {
  const double r = std::max(parent[attach].radiusMm, 1e-3);
  double exitArc = 0;
  for (std::size_t k = 0; k < exit && k + 1 < branch.size(); ++k) exitArc += glm::distance(branch[k].positionMm, branch[k + 1].positionMm);
  StraightRunSettings run{std::max(s.skipRadii * r, exitArc), s.lengthRadii * r, s.straightVoxels * voxelMm};
  const std::optional<AxisLine> own = straightRun(positions(branch, 0, 1), run);
  if (!own) return std::nullopt;
  std::vector<AxisLine> lines{*own};
  run.skipMm = s.skipRadii * r;
  for (const std::ptrdiff_t step : {-1, 1}) {
    const std::vector<glm::dvec3> axis = positions(parent, attach, step);
    if (axis.size() < 3) continue;
    if (const std::optional<AxisLine> l = straightRun(axis, run)) lines.push_back(*l);
  }
  if (lines.size() < 2) return std::nullopt;
  const std::optional<glm::dvec3> at = nearestToLines(lines);
  if (!at || !(glm::distance(*at, branch[0].positionMm) <= s.reachRadii * r)) return std::nullopt;
  return at;
}

// A branch's points from its new branch point on, and where it attaches (in the parent's points
// as they were).
struct Relocated {
  std::vector<TubePoint> points;
  int parentPoint = -1;
  std::size_t exit = 0, prefix = 0;  // old points [0, exit) became the new points [0, prefix)
  bool moved = false;
};

Relocated kept(std::span<const TubePoint> branch, int parentPoint) { return {{branch.begin(), branch.end()}, parentPoint}; }

Relocated relocated(std::span<const TubePoint> parent, std::span<const TubePoint> branch, int parentPoint, const BranchPointRule& rule) {
  if (branch.size() < 2 || static_cast<std::size_t>(parentPoint) >= parent.size()) return kept(branch, parentPoint);
  // A branch that never leaves its parent's lumen runs straight to its last point.
  const std::size_t exit = std::min(exitFromParent(parent, branch), branch.size() - 1);
  const std::optional<glm::dvec3> at = rule(parent, branch, static_cast<std::size_t>(parentPoint), exit);
  if (!at) return kept(branch, parentPoint);
  // The branch point; a straight run from it to the exit.
  const std::size_t onParent = nearestPoint(parent, *at);
  const TubePoint start{*at, parent[onParent].radiusMm};
  const glm::dvec3 to = branch[exit].positionMm;
  const double spacing = glm::distance(to, branch[exit - 1].positionMm);
  const int runs = std::max(1, static_cast<int>(std::lround(glm::distance(start.positionMm, to) / std::max(1e-6, spacing))));
  Relocated r;
  r.points.push_back(start);
  for (int k = 1; k < runs; ++k) r.points.push_back({glm::mix(start.positionMm, to, static_cast<double>(k) / runs), branch[exit].radiusMm});
  r.prefix = r.points.size();
  r.points.insert(r.points.end(), branch.begin() + static_cast<std::ptrdiff_t>(exit), branch.end());
  r.parentPoint = static_cast<int>(onParent);
  r.exit = exit;
  r.moved = true;
  return r;
}

// An old point index of a vessel, in its relocated points (a point that was inside its parent
// becomes its first point outside).
int newIndex(const Relocated& r, int old) {
  if (!r.moved || old < 0) return old;
  const auto o = static_cast<std::size_t>(old);
  return static_cast<int>(o < r.exit ? r.prefix : o - r.exit + r.prefix);
}

}  // namespace

AxisFoot footOnAxis(std::span<const TubePoint> axis, const glm::dvec3& x) {
  if (axis.size() == 1) return {glm::distance(axis[0].positionMm, x), axis[0].radiusMm};
  AxisFoot best;
  for (std::size_t k = 0; k + 1 < axis.size(); ++k) {
    const glm::dvec3 a = axis[k].positionMm, ab = axis[k + 1].positionMm - a;
    const double len2 = glm::dot(ab, ab), t = len2 > 0 ? std::clamp(glm::dot(x - a, ab) / len2, 0.0, 1.0) : 0.0;
    const double d = glm::distance(a + t * ab, x);
    if (d < best.distanceMm) best = {d, axis[k].radiusMm + t * (axis[k + 1].radiusMm - axis[k].radiusMm)};
  }
  return best;
}

VesselTree relocateJunctions(const VesselTree& tree, double voxelMm, const JunctionSettings& s, JunctionReport* report) {
  const BranchPointRule crossing = [&](std::span<const TubePoint> parent, std::span<const TubePoint> branch, std::size_t attach, std::size_t exit) {
    return crossingOfAxes(parent, branch, attach, exit, voxelMm, s);
  };
  return moveBranchPoints(tree, crossing, report);
}

VesselTree moveBranchPoints(const VesselTree& tree, const BranchPointRule& rule, JunctionReport* report) {
  const std::size_t n = tree.vesselCount();
  std::vector<Relocated> out(n);
  // The rule runs for each branch on its own (the fit to the image takes milliseconds a branch).
  const unsigned threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (std::size_t i = t; i < n; i += threads) {
        const int parent = tree.parentIndex(static_cast<int>(i));
        const auto own = tree.pointsOf(static_cast<int>(i));
        const int attach = tree.vessels()[i].parentPoint;
        out[i] = parent < 0 || attach < 0 || own.size() < 2 ? kept(own, attach) : relocated(tree.pointsOf(parent), own, attach, rule);
      }
    });
  for (std::thread& th : pool) th.join();
  // Each parent point that branch points moved to goes to their mean. A parent's first point
  // stays (it is its own parent's) and so does a point it replaced on leaving its parent.
  std::map<std::pair<int, int>, std::pair<glm::dvec3, int>> moves;
  JunctionReport rep;
  double moveSum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int parent = tree.parentIndex(static_cast<int>(i));
    Relocated& r = out[i];
    if (!r.moved) {
      rep.kept += parent >= 0;
      continue;
    }
    const Relocated& p = out[static_cast<std::size_t>(parent)];
    const int at = newIndex(p, r.parentPoint);
    if ((at == 0 && tree.parentIndex(parent) >= 0) || (p.moved && static_cast<std::size_t>(r.parentPoint) < p.exit)) {
      r = kept(tree.pointsOf(static_cast<int>(i)), tree.vessels()[i].parentPoint);
      ++rep.kept;
      continue;
    }
    auto& m = moves[{parent, at}];
    m.first += r.points[0].positionMm;
    ++m.second;
    ++rep.moved;
    moveSum += glm::distance(tree.pointsOf(static_cast<int>(i))[0].positionMm, r.points[0].positionMm);
  }
  for (const auto& [where, sum] : moves)
    out[static_cast<std::size_t>(where.first)].points[static_cast<std::size_t>(where.second)].positionMm = sum.first / static_cast<double>(sum.second);
  rep.meanMoveMm = rep.moved ? moveSum / static_cast<double>(rep.moved) : 0;
  VesselTreeBuilder builder;
  for (std::size_t i = 0; i < n; ++i) {
    const Vessel& v = tree.vessels()[i];
    const int parent = tree.parentIndex(static_cast<int>(i));
    Relocated& r = out[i];
    if (parent >= 0 && r.parentPoint >= 0) {
      const Relocated& p = out[static_cast<std::size_t>(parent)];
      r.parentPoint = newIndex(p, r.parentPoint);
      r.points[0] = p.points[static_cast<std::size_t>(r.parentPoint)];  // a branch starts on its parent's point
    }
    builder.addVessel(v.id, v.parentId, r.parentPoint, r.points);
  }
  if (report) *report = rep;
  return std::move(builder).build();
}

JunctionReport branchPointMoves(const VesselTree& before, const VesselTree& after) {
  JunctionReport rep;
  double sum = 0;
  for (std::size_t i = 0; i < before.vesselCount() && i < after.vesselCount(); ++i) {
    if (before.parentIndex(static_cast<int>(i)) < 0) continue;
    const auto a = before.pointsOf(static_cast<int>(i)), b = after.pointsOf(static_cast<int>(i));
    const double d = a.empty() || b.empty() ? 0.0 : glm::distance(a[0].positionMm, b[0].positionMm);
    if (d > 0) {
      ++rep.moved;
      sum += d;
    } else {
      ++rep.kept;
    }
  }
  rep.meanMoveMm = rep.moved ? sum / static_cast<double>(rep.moved) : 0;
  return rep;
}

}  // namespace tc
