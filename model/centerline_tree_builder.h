#pragma once
// Turns centerline polylines into a tree of branches with parent links.
//
// Two inputs are common:
//  - one polyline per outlet, all starting at the same inlet and overlapping along their common
//    trunk (VMTK centerlines): shared prefixes are merged and branches split where lines separate;
//  - polylines that start at a point of an earlier line (shared point ids, as in many legacy VTK
//    files): the line becomes a child attached at that point.
// Both come out of one rule: a line is walked along the existing branches from the first point
// that it shares with them; where it leaves them, the branch is split and a child begins.
#include <cstdint>
#include <span>
#include <vector>

#include "vessel_tree.h"

namespace tc {

struct Polyline {
  std::vector<TubePoint> points;
  std::vector<std::int64_t> pointIds;  // optional: source point ids; when set, they decide sameness
};

// Points within `toleranceMm` (or with equal ids) are the same point.
VesselTree buildTreeFromPolylines(std::span<const Polyline> lines, double toleranceMm = 1e-3);

// VMTK branch-split centerlines (vmtkbranchextractor): each cell is a tract of one centerline,
// labelled with its group. One vessel per group (the first cell of a group gives its points);
// a group's parent is the group of the previous tract along the same centerline.
struct CenterlineTract {
  Polyline line;
  int centerlineId = 0;
  int tractId = 0;
  int groupId = 0;
  bool blanked = false;  // a bifurcation zone
};
VesselTree buildTreeFromGroups(std::span<const CenterlineTract> tracts, double toleranceMm = 1e-3);

}  // namespace tc
