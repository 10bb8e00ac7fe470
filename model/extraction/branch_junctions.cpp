#include "branch_junctions.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace tc {

namespace {

// The nearest point of a vessel's axis (its polyline) to x, with the radius there.
struct Foot {
  double distanceMm = std::numeric_limits<double>::infinity();
  double radiusMm = 0;
  std::size_t nearestPoint = 0;  // the polyline's point nearest the foot
};

Foot footOn(std::span<const TubePoint> axis, const glm::dvec3& x) {
  Foot best;
  if (axis.size() == 1) return {glm::distance(axis[0].positionMm, x), axis[0].radiusMm, 0};
  for (std::size_t k = 0; k + 1 < axis.size(); ++k) {
    const glm::dvec3 a = axis[k].positionMm, ab = axis[k + 1].positionMm - a;
    const double len2 = glm::dot(ab, ab), t = len2 > 0 ? std::clamp(glm::dot(x - a, ab) / len2, 0.0, 1.0) : 0.0;
    const double d = glm::distance(a + t * ab, x);
    if (d < best.distanceMm) best = {d, axis[k].radiusMm + t * (axis[k + 1].radiusMm - axis[k].radiusMm), t < 0.5 ? k : k + 1};
  }
  return best;
}

// A branch's points from its new branch point on, and where it attaches (in the parent's points
// as they were).
struct Relocated {
  std::vector<TubePoint> points;
  int parentPoint = -1;
  std::size_t exit = 0, prefix = 0;  // old points [0, exit) became the new points [0, prefix)
  bool moved = false;
};

Relocated relocated(std::span<const TubePoint> parent, std::span<const TubePoint> branch, int parentPoint, const JunctionSettings& s) {
  Relocated r{{branch.begin(), branch.end()}, parentPoint};
  // The first point outside the parent's lumen.
  std::size_t exit = 1;
  while (exit < branch.size()) {
    const Foot f = footOn(parent, branch[exit].positionMm);
    if (f.distanceMm > f.radiusMm) break;
    ++exit;
  }
  if (exit + 1 >= branch.size()) return r;
  // The branch's direction over a few of its radii from there.
  std::size_t far = exit;
  for (double run = 0; far + 1 < branch.size() && run < s.directionLengthRadii * branch[exit].radiusMm; ++far)
    run += glm::distance(branch[far].positionMm, branch[far + 1].positionMm);
  const glm::dvec3 from = branch[exit].positionMm, back = from - branch[far].positionMm;
  if (!(glm::length(back) > 0)) return r;
  const glm::dvec3 dir = glm::normalize(back);
  // Back along the line, the point nearest the parent's axis; it must lie in the parent's lumen.
  const Foot atExit = footOn(parent, from);
  const double step = std::max(1e-3, 0.1 * std::min(branch[exit].radiusMm, atExit.radiusMm)), reach = s.searchRadii * atExit.radiusMm;
  Foot best;
  for (double t = 0; t <= reach; t += step) {
    const Foot f = footOn(parent, from + t * dir);
    if (f.distanceMm < best.distanceMm) best = f;
  }
  if (!(best.distanceMm < best.radiusMm)) return r;
  // The new branch point is the parent's point there; a straight run from it to the exit.
  const TubePoint start = parent[best.nearestPoint];
  const double spacing = glm::distance(branch[exit].positionMm, branch[exit - 1].positionMm);
  const int runs = std::max(1, static_cast<int>(std::lround(glm::distance(start.positionMm, from) / std::max(1e-6, spacing))));
  std::vector<TubePoint> pts{start};
  for (int k = 1; k < runs; ++k) pts.push_back({glm::mix(start.positionMm, from, static_cast<double>(k) / runs), branch[exit].radiusMm});
  r.prefix = pts.size();
  pts.insert(pts.end(), branch.begin() + static_cast<std::ptrdiff_t>(exit), branch.end());
  r.points = std::move(pts);
  r.parentPoint = static_cast<int>(best.nearestPoint);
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

VesselTree relocateJunctions(const VesselTree& tree, const JunctionSettings& s, JunctionReport* report) {
  const std::size_t n = tree.vesselCount();
  std::vector<Relocated> out(n);
  JunctionReport rep;
  double moveSum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int parent = tree.parentIndex(static_cast<int>(i));
    const auto own = tree.pointsOf(static_cast<int>(i));
    const int attach = tree.vessels()[i].parentPoint;
    if (parent < 0 || attach < 0 || own.size() < 3) {
      out[i] = {{own.begin(), own.end()}, attach};
      continue;
    }
    out[i] = relocated(tree.pointsOf(parent), own, attach, s);
    if (out[i].moved) ++rep.moved, moveSum += glm::distance(own[0].positionMm, out[i].points[0].positionMm);
    else ++rep.kept;
  }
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

}  // namespace tc
