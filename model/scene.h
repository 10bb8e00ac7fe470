#pragma once
// What one view shows: one volume and the flat vessel tree placed in its world frame (LPS mm).
#include "vessel_tree.h"
#include "volume.h"

namespace tc {

struct Scene {
  Volume volume;
  VesselTree tree;
};

}  // namespace tc
