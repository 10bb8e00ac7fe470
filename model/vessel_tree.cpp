#include "vessel_tree.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "input_error.h"

namespace tc {

void Bounds::add(const glm::dvec3& p, double pad) {
  if (empty) {
    lo = p - pad;
    hi = p + pad;
    empty = false;
    return;
  }
  lo = glm::min(lo, p - pad);
  hi = glm::max(hi, p + pad);
}

int VesselTree::indexOfId(int id) const {
  // Trees hold hundreds to thousands of vessels and lookups happen per user action, not per
  // pixel, so a linear scan keeps the type flat; ids are usually dense and sorted anyway.
  for (std::size_t i = 0; i < vessels_.size(); ++i)
    if (vessels_[i].id == id) return static_cast<int>(i);
  return -1;
}

std::span<const int> VesselTree::children(int vesselIndex) const {
  const auto i = static_cast<std::size_t>(vesselIndex);
  return {childList_.data() + childOffsets_[i],
          static_cast<std::size_t>(childOffsets_[i + 1] - childOffsets_[i])};
}

std::vector<int> VesselTree::subtree(int vesselIndex) const {
  std::vector<int> out;
  std::vector<int> stack{vesselIndex};
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    out.push_back(v);
    const auto kids = children(v);
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(*it);
  }
  return out;
}

int VesselTree::depth(int vesselIndex) const {
  int d = 0;
  for (int p = parentIndex(vesselIndex); p >= 0; p = parentIndex(p)) ++d;
  return d;
}

int VesselTree::treeDepth() const {
  int best = 0;
  for (std::size_t i = 0; i < vessels_.size(); ++i)
    if (children(static_cast<int>(i)).empty())
      best = std::max(best, depth(static_cast<int>(i)) + 1);
  return best;
}

Bounds VesselTree::bounds(bool includeRadius) const {
  Bounds b;
  for (const TubePoint& p : points_) b.add(p.positionMm, includeRadius ? p.radiusMm : 0.0);
  return b;
}

double VesselTree::radiusMin() const {
  double r = std::numeric_limits<double>::infinity();
  for (const TubePoint& p : points_) r = std::min(r, p.radiusMm);
  return points_.empty() ? 0.0 : r;
}

double VesselTree::radiusMax() const {
  double r = 0.0;
  for (const TubePoint& p : points_) r = std::max(r, p.radiusMm);
  return r;
}

std::string VesselTree::describe() const {
  std::ostringstream out;
  out << vessels_.size() << " vessels, " << points_.size() << " points, " << roots_.size()
      << " roots, depth " << treeDepth();
  return out.str();
}

namespace {

std::vector<double> arcLengths(std::span<const TubePoint> pts) {
  std::vector<double> s(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i)
    s[i] = s[i - 1] + glm::distance(pts[i].positionMm, pts[i - 1].positionMm);
  return s;
}

}  // namespace

std::uint64_t VesselTree::nextRevision() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

VesselTree VesselTree::resampled(double spacingMm) const {
  if (!(spacingMm > 0.0)) throw InputError("resample: spacing " + std::to_string(spacingMm) + " mm, expected > 0");
  std::vector<std::vector<TubePoint>> newPoints(vessels_.size());
  std::vector<double> newStep(vessels_.size(), 1.0);
  for (std::size_t v = 0; v < vessels_.size(); ++v) {
    const auto pts = pointsOf(static_cast<int>(v));
    const auto s = arcLengths(pts);
    const double length = s.back();
    const auto segments = static_cast<std::size_t>(std::max(1.0, std::round(length / spacingMm)));
    if (pts.size() == 1 || length == 0.0) {
      newPoints[v].assign(pts.begin(), pts.end());
      continue;
    }
    newStep[v] = length / static_cast<double>(segments);
    std::size_t seg = 0;
    for (std::size_t k = 0; k <= segments; ++k) {
      const double target = k == segments ? length : newStep[v] * static_cast<double>(k);
      while (seg + 2 < pts.size() && s[seg + 1] < target) ++seg;
      const double span = s[seg + 1] - s[seg];
      const double t = span > 0 ? std::clamp((target - s[seg]) / span, 0.0, 1.0) : 0.0;
      newPoints[v].push_back({glm::mix(pts[seg].positionMm, pts[seg + 1].positionMm, t),
                              pts[seg].radiusMm + t * (pts[seg + 1].radiusMm - pts[seg].radiusMm)});
    }
  }
  VesselTreeBuilder builder;
  for (std::size_t v = 0; v < vessels_.size(); ++v) {
    const Vessel& vessel = vessels_[v];
    int attach = vessel.parentPoint;
    const int p = parentIndex_[v];
    if (p >= 0 && attach >= 0) {
      const auto s = arcLengths(pointsOf(p));
      const double at = s[static_cast<std::size_t>(attach)];
      const auto count = static_cast<int>(newPoints[static_cast<std::size_t>(p)].size());
      const int idx = pointsOf(p).size() == newPoints[static_cast<std::size_t>(p)].size() && s.back() == 0.0
                          ? attach
                          : static_cast<int>(std::lround(at / newStep[static_cast<std::size_t>(p)]));
      attach = std::clamp(idx, 0, count - 1);
    }
    builder.addVessel(vessel.id, p >= 0 ? vessel.parentId : Vessel::kNoParent, p >= 0 ? attach : -1,
                      newPoints[v]);
  }
  return std::move(builder).build();
}

void VesselTreeBuilder::addVessel(int id, int parentId, int parentPoint,
                                  std::span<const TubePoint> points) {
  Vessel v;
  v.id = id;
  v.parentId = parentId;
  v.parentPoint = parentPoint;
  v.firstPoint = static_cast<std::uint32_t>(tree_.points_.size());
  v.pointCount = static_cast<std::uint32_t>(points.size());
  tree_.vessels_.push_back(v);
  tree_.points_.insert(tree_.points_.end(), points.begin(), points.end());
}

VesselTree VesselTreeBuilder::build() && {
  VesselTree& t = tree_;
  const std::size_t n = t.vessels_.size();
  std::unordered_map<int, int> indexOf;
  indexOf.reserve(n * 2);
  for (std::size_t i = 0; i < n; ++i) {
    const Vessel& v = t.vessels_[i];
    const std::string where = "vessel " + std::to_string(v.id);
    if (!indexOf.emplace(v.id, static_cast<int>(i)).second)
      throw InputError(where + ": duplicate id");
    if (v.pointCount == 0) throw InputError(where + ": no points");
    for (std::uint32_t k = 0; k < v.pointCount; ++k) {
      const TubePoint& p = t.points_[v.firstPoint + k];
      const std::string at = where + ": point " + std::to_string(k);
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(p.positionMm[a]))
          throw InputError(at + ": position " + "xyz"[a] + " is " + std::to_string(p.positionMm[a]) + ", expected a finite number");
      if (!std::isfinite(p.radiusMm))
        throw InputError(at + ": radius " + std::to_string(p.radiusMm) + ", expected a finite number");
      if (p.radiusMm <= 0.0)
        throw InputError(at + ": radius " + std::to_string(p.radiusMm) + ", expected > 0");
    }
  }
  t.parentIndex_.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    Vessel& v = t.vessels_[i];
    if (v.parentId == Vessel::kNoParent) continue;
    if (v.parentId == v.id) throw InputError("vessel " + std::to_string(v.id) + ": is its own parent");
    const auto it = indexOf.find(v.parentId);
    if (it == indexOf.end()) {
      t.warnings_.push_back("vessel " + std::to_string(v.id) + ": parent " + std::to_string(v.parentId) +
                            " does not exist; the vessel becomes a root");
      v.parentId = Vessel::kNoParent;
      v.parentPoint = -1;
      continue;
    }
    t.parentIndex_[i] = it->second;
    const Vessel& parent = t.vessels_[static_cast<std::size_t>(it->second)];
    if (v.parentPoint >= static_cast<int>(parent.pointCount))
      throw InputError("vessel " + std::to_string(v.id) + ": parent point " + std::to_string(v.parentPoint) +
                       ", expected < " + std::to_string(parent.pointCount) + " (points of vessel " +
                       std::to_string(parent.id) + ")");
  }
  // Every chain of parents must end at a root: 0 = unseen, 1 = on the current walk, 2 = done.
  std::vector<unsigned char> state(n, 0);
  std::vector<int> walk;
  for (std::size_t start = 0; start < n; ++start) {
    walk.clear();
    int i = static_cast<int>(start);
    while (i >= 0 && state[static_cast<std::size_t>(i)] == 0) {
      state[static_cast<std::size_t>(i)] = 1;
      walk.push_back(i);
      i = t.parentIndex_[static_cast<std::size_t>(i)];
    }
    if (i >= 0 && state[static_cast<std::size_t>(i)] == 1)
      throw InputError("vessel " + std::to_string(t.vessels_[static_cast<std::size_t>(i)].id) +
                       ": its parents form a cycle");
    for (int w : walk) state[static_cast<std::size_t>(w)] = 2;
  }
  t.childOffsets_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (t.parentIndex_[i] >= 0) ++t.childOffsets_[static_cast<std::size_t>(t.parentIndex_[i]) + 1];
  for (std::size_t i = 0; i < n; ++i) t.childOffsets_[i + 1] += t.childOffsets_[i];
  t.childList_.assign(static_cast<std::size_t>(t.childOffsets_[n]), 0);
  std::vector<int> fill(t.childOffsets_.begin(), t.childOffsets_.end() - 1);
  t.roots_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const int p = t.parentIndex_[i];
    if (p < 0)
      t.roots_.push_back(static_cast<int>(i));
    else
      t.childList_[static_cast<std::size_t>(fill[static_cast<std::size_t>(p)]++)] = static_cast<int>(i);
  }
  t.revision_ = VesselTree::nextRevision();
  return std::move(tree_);
}

}  // namespace tc
