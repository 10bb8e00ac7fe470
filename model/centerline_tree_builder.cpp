#include "centerline_tree_builder.h"

#include <algorithm>
#include <limits>
#include <map>

namespace tc {

namespace {

struct Draft {
  int parent = -1;
  int parentPoint = -1;
  std::vector<TubePoint> points;
  std::vector<std::int64_t> ids;  // -1 where unknown
};

bool samePoint(const TubePoint& a, std::int64_t idA, const TubePoint& b, std::int64_t idB, double tol) {
  if (idA >= 0 && idA == idB) return true;
  return glm::distance(a.positionMm, b.positionMm) <= tol;
}

// Splits draft `v` after point `at`: v keeps [0..at], a new tail child gets [at..end] and the
// children attached past `at`.
int splitDraft(std::vector<Draft>& drafts, int v, int at) {
  Draft tail;
  tail.parent = v;
  tail.parentPoint = at;
  auto& src = drafts[static_cast<std::size_t>(v)];
  tail.points.assign(src.points.begin() + at, src.points.end());
  tail.ids.assign(src.ids.begin() + at, src.ids.end());
  src.points.resize(static_cast<std::size_t>(at) + 1);
  src.ids.resize(static_cast<std::size_t>(at) + 1);
  const int tailIndex = static_cast<int>(drafts.size());
  for (Draft& d : drafts)
    if (d.parent == v && d.parentPoint > at) {
      d.parent = tailIndex;
      d.parentPoint -= at;
    }
  drafts.push_back(std::move(tail));
  return tailIndex;
}

VesselTree finish(const std::vector<Draft>& drafts) {
  VesselTreeBuilder builder;
  for (std::size_t i = 0; i < drafts.size(); ++i)
    builder.addVessel(static_cast<int>(i), drafts[i].parent, drafts[i].parentPoint, drafts[i].points);
  return std::move(builder).build();
}

}  // namespace

VesselTree buildTreeFromPolylines(std::span<const Polyline> lines, double tol) {
  std::vector<Draft> drafts;
  for (const Polyline& line : lines) {
    if (line.points.empty()) continue;
    const auto lineId = [&](std::size_t k) { return k < line.pointIds.size() ? line.pointIds[k] : std::int64_t{-1}; };
    // Where does the line start on the existing branches? Prefer a branch start (an inlet).
    int v = -1, j = -1;
    for (std::size_t d = 0; d < drafts.size() && v < 0; ++d)
      for (std::size_t p = 0; p < drafts[d].points.size(); ++p)
        if (samePoint(drafts[d].points[p], drafts[d].ids[p], line.points[0], lineId(0), tol)) {
          v = static_cast<int>(d);
          j = static_cast<int>(p);
          break;
        }
    if (v < 0) {
      Draft root;
      root.points = line.points;
      for (std::size_t k = 0; k < line.points.size(); ++k) root.ids.push_back(lineId(k));
      drafts.push_back(std::move(root));
      continue;
    }
    // Walk along: line point k matches draft v point j.
    std::size_t k = 0;
    for (;;) {
      const Draft& d = drafts[static_cast<std::size_t>(v)];
      if (k + 1 >= line.points.size()) break;  // the line ends on existing branches
      const auto nextJ = static_cast<std::size_t>(j) + 1;
      if (nextJ < d.points.size()) {
        if (samePoint(d.points[nextJ], d.ids[nextJ], line.points[k + 1], lineId(k + 1), tol)) {
          ++k;
          ++j;
          continue;
        }
        break;
      }
      // At the end of v: continue into a child that starts here and goes the same way.
      int next = -1;
      for (std::size_t c = 0; c < drafts.size(); ++c) {
        const Draft& child = drafts[c];
        if (child.parent == v && child.parentPoint == j && child.points.size() > 1 &&
            samePoint(child.points[1], child.ids[1], line.points[k + 1], lineId(k + 1), tol)) {
          next = static_cast<int>(c);
          break;
        }
      }
      if (next < 0) break;
      v = next;
      j = 1;
      ++k;
    }
    if (k + 1 >= line.points.size()) continue;
    // The line leaves branch v after its point j: split v there (unless j is its end) and add
    // the rest of the line as a new child, starting with a copy of the shared point.
    if (static_cast<std::size_t>(j) + 1 < drafts[static_cast<std::size_t>(v)].points.size()) splitDraft(drafts, v, j);
    Draft child;
    child.parent = v;
    child.parentPoint = j;
    child.points.assign(line.points.begin() + static_cast<std::ptrdiff_t>(k), line.points.end());
    for (std::size_t q = k; q < line.points.size(); ++q) child.ids.push_back(lineId(q));
    drafts.push_back(std::move(child));
  }
  return finish(drafts);
}

VesselTree buildTreeFromGroups(std::span<const CenterlineTract> tracts, double tol) {
  std::map<int, std::size_t> firstOfGroup;  // group -> index of its first tract with points
  for (std::size_t i = 0; i < tracts.size(); ++i)
    if (!tracts[i].line.points.empty()) firstOfGroup.emplace(tracts[i].groupId, i);
  std::map<int, int> parentGroup;
  for (const CenterlineTract& t : tracts) {
    int best = -1, bestTract = std::numeric_limits<int>::min();
    for (const CenterlineTract& u : tracts)
      if (u.centerlineId == t.centerlineId && u.tractId < t.tractId && u.tractId > bestTract) {
        best = u.groupId;
        bestTract = u.tractId;
      }
    if (best >= 0 && best != t.groupId) parentGroup.emplace(t.groupId, best);
  }
  // Vessels in group order; ids are the group ids.
  std::vector<int> groups;
  for (const auto& [g, _] : firstOfGroup) groups.push_back(g);
  VesselTreeBuilder builder;
  for (int g : groups) {
    const Polyline& line = tracts[firstOfGroup.at(g)].line;
    std::vector<TubePoint> points = line.points;
    int parent = Vessel::kNoParent, parentPoint = -1;
    const auto it = parentGroup.find(g);
    const auto parentTract = it == parentGroup.end() ? firstOfGroup.end() : firstOfGroup.find(it->second);
    if (parentTract != firstOfGroup.end()) {  // a parent group without points attaches nothing
      parent = it->second;
      const auto& pp = tracts[parentTract->second].line.points;
      // Attach at the parent point nearest to this group's first point; where the two do not
      // coincide (the group's first tract belongs to another centerline than the parent's),
      // start the vessel with a copy of that parent point so that the tube stays closed.
      double bestD = std::numeric_limits<double>::infinity();
      for (std::size_t p = 0; p < pp.size(); ++p) {
        const double d = glm::distance(pp[p].positionMm, points.front().positionMm);
        if (d < bestD) {
          bestD = d;
          parentPoint = static_cast<int>(p);
        }
      }
      if (bestD > tol && parentPoint >= 0) points.insert(points.begin(), pp[static_cast<std::size_t>(parentPoint)]);
    }
    builder.addVessel(g, parent, parentPoint, points);
  }
  return std::move(builder).build();
}

}  // namespace tc
