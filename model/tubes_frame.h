#pragma once
// Placing a tree in the world frame of the volume it was extracted from, and checking that the
// two line up.
//
// Frames a tree file may be in:
//   lps    ITK's physical frame (what .tre files written by ITK/TubeTK hold)
//   ras    x and y negated (VMTK and 3D Slicer write centerlines so)
//   vtk    VTK's image frame, which ignores direction cosines: origin + spacing (.) index
//   index  voxel indices of the volume
#include <optional>
#include <string>

#include "vessel_tree.h"
#include "volume.h"

namespace tc {

enum class TubesFrame { Lps, Ras, Vtk, Index };

std::optional<TubesFrame> parseTubesFrame(const std::string& name);  // "lps", "ras", "vtk", "index"
const char* tubesFrameName(TubesFrame frame);

// The tree with its points mapped from `frame` into the volume's world (LPS) frame.
VesselTree placeTree(const VesselTree& tree, TubesFrame frame, const Volume& volume);

struct Alignment {
  double fractionInside = 0.0;           // centerline points inside the volume box
  double medianAtCenterline = 0.0;       // value units, over points inside
  double volumeMedian = 0.0, volumeP99 = 0.0;
};
Alignment checkAlignment(const VesselTree& worldTree, const Volume& volume);

}  // namespace tc
