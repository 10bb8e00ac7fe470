#include "tree_evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace tc {

namespace {

struct Sample {
  glm::dvec3 p;
  double r;
};

struct Segment {
  glm::dvec3 a, b;
  double ra, rb;
};

// Every vessel's polyline cut into pieces no longer than stepMm.
std::vector<Sample> resample(const VesselTree& t, double stepMm) {
  std::vector<Sample> out;
  for (int v = 0; v < static_cast<int>(t.vesselCount()); ++v) {
    const auto pts = t.pointsOf(v);
    if (pts.size() == 1) out.push_back({pts[0].positionMm, pts[0].radiusMm});
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const double len = glm::distance(pts[i].positionMm, pts[i + 1].positionMm);
      const int n = std::max(1, static_cast<int>(std::ceil(len / stepMm)));
      for (int k = 0; k < n; ++k) {
        const double f = static_cast<double>(k) / n;
        out.push_back({pts[i].positionMm + f * (pts[i + 1].positionMm - pts[i].positionMm), pts[i].radiusMm + f * (pts[i + 1].radiusMm - pts[i].radiusMm)});
      }
      if (i + 2 == pts.size()) out.push_back({pts[i + 1].positionMm, pts[i + 1].radiusMm});
    }
  }
  return out;
}

// A uniform grid of cells over samples, for nearest-sample queries within a reach.
class SampleGrid {
 public:
  SampleGrid(const std::vector<Sample>& s, double cell) : s_(s), cell_(cell) {
    for (std::size_t i = 0; i < s.size(); ++i) cells_[key(cellOf(s[i].p))].push_back(i);
  }
  // The nearest sample within `reach` (index, or -1) and its distance.
  long nearest(const glm::dvec3& p, double reach, double& dist) const {
    const glm::ivec3 c = cellOf(p);
    const int k = static_cast<int>(std::ceil(reach / cell_));
    long best = -1;
    dist = std::numeric_limits<double>::infinity();
    for (int dz = -k; dz <= k; ++dz)
      for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
          const auto it = cells_.find(key(c + glm::ivec3(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (std::size_t i : it->second) {
            const double d = glm::distance(p, s_[i].p);
            if (d < dist) dist = d, best = static_cast<long>(i);
          }
        }
    return dist <= reach ? best : -1;
  }

 private:
  glm::ivec3 cellOf(const glm::dvec3& p) const { return glm::ivec3(glm::floor(p / cell_)); }
  static std::int64_t key(const glm::ivec3& c) {
    return (static_cast<std::int64_t>(c.x) & 0x1FFFFF) | (static_cast<std::int64_t>(c.y) & 0x1FFFFF) << 21 | (static_cast<std::int64_t>(c.z) & 0x1FFFFF) << 42;
  }
  const std::vector<Sample>& s_;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

// Where each child vessel leaves its parent, with the parent's radius there (a junction found
// anywhere in the parent's lumen about it counts) and the child's radius near its start.
struct BranchPoint {
  Sample at;
  double childRadiusMm;
};

// A root of a single point with two children is one vessel passing through the point where the
// tree was rooted (an SWC's soma placed mid-vessel), not a branch point.
bool passesThrough(const VesselTree& t, int vessel) {
  return t.parentIndex(vessel) < 0 && t.pointsOf(vessel).size() == 1 && t.children(vessel).size() == 2;
}

std::vector<BranchPoint> branchPoints(const VesselTree& t) {
  std::vector<BranchPoint> out;
  for (std::size_t i = 0; i < t.vesselCount(); ++i) {
    const Vessel& v = t.vessels()[i];
    const int parent = t.parentIndex(static_cast<int>(i));
    if (parent < 0 || v.pointCount == 0 || passesThrough(t, parent)) continue;
    const auto pp = t.pointsOf(parent);
    const double r = v.parentPoint >= 0 && static_cast<std::size_t>(v.parentPoint) < pp.size() ? pp[static_cast<std::size_t>(v.parentPoint)].radiusMm
                                                                                                  : t.pointsOf(static_cast<int>(i))[0].radiusMm;
    const auto own = t.pointsOf(static_cast<int>(i));
    out.push_back({{own[0].positionMm, r}, own[std::min<std::size_t>(own.size() - 1, 2)].radiusMm});
  }
  return out;
}

}  // namespace

std::string TreeEvaluation::toString() const {
  std::ostringstream o;
  o << "overlap OV " << 100 * overlap << " % (truth found " << 100 * truthFound << " %, extracted right " << 100 * extractedRight
    << " %), mean centreline distance " << meanDistanceMm << " mm, mean radius error " << 100 * meanRadiusError << " % (ratio " << meanRadiusRatio << "), branch points found "
    << branchPointsFound << " of " << truthBranchPoints;
  return o.str();
}

TreeEvaluation evaluateTree(const VesselTree& extracted, const VesselTree& truth, double minRadiusMm, double stepMm) {
  std::vector<Sample> t = resample(truth, stepMm), e = resample(extracted, stepMm);
  double maxR = 0;
  for (const Sample& s : t) maxR = std::max(maxR, s.r);
  const SampleGrid tg(t, std::max(stepMm, maxR)), eg(e, std::max(stepMm, maxR));
  TreeEvaluation ev;
  std::size_t truthCount = 0, found = 0, extractedCount = 0, right = 0;
  for (const Sample& s : t) {
    if (s.r < minRadiusMm) continue;
    ++truthCount;
    double d;
    found += eg.nearest(s.p, s.r, d) >= 0;
  }
  double distSum = 0, radiusSum = 0, ratioSum = 0;
  for (const Sample& s : e) {
    double d;
    const long k = tg.nearest(s.p, maxR, d);
    if (k >= 0 && t[static_cast<std::size_t>(k)].r < minRadiusMm) continue;  // matched to a thin vessel: judged apart
    ++extractedCount;
    if (k < 0 || d > t[static_cast<std::size_t>(k)].r) continue;
    ++right;
    distSum += d;
    radiusSum += std::abs(s.r - t[static_cast<std::size_t>(k)].r) / t[static_cast<std::size_t>(k)].r;
    ratioSum += s.r / t[static_cast<std::size_t>(k)].r;
  }
  ev.truthFound = truthCount ? static_cast<double>(found) / truthCount : 0;
  ev.extractedRight = extractedCount ? static_cast<double>(right) / extractedCount : 0;
  ev.overlap = truthCount + extractedCount ? static_cast<double>(found + right) / static_cast<double>(truthCount + extractedCount) : 0;
  ev.meanDistanceMm = right ? distSum / right : 0;
  ev.meanRadiusError = right ? radiusSum / right : 0;
  ev.meanRadiusRatio = right ? ratioSum / right : 0;
  const std::vector<BranchPoint> tb = branchPoints(truth), eb = branchPoints(extracted);
  for (const BranchPoint& b : tb) {
    if (b.childRadiusMm < minRadiusMm) continue;  // a branch of the vessels judged: the child as thick as they
    ++ev.truthBranchPoints;
    const double reach = std::max(b.at.r, 2 * stepMm);
    ev.branchPointsFound += std::any_of(eb.begin(), eb.end(), [&](const BranchPoint& x) { return glm::distance(x.at.p, b.at.p) <= reach; });
  }
  return ev;
}

}  // namespace tc
