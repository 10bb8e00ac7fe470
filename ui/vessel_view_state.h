#pragma once
// The vessel views' shared state, without GL: the path to the picked point, the one cursor all
// views follow, the view settings, the lumen profile. A click in 3D sets the path (or, on the
// path, moves the cursor); dragging in a CPR moves the cursor; hiding the picked vessel's
// subtree clears the path. Every change returns a line for --log-events.
#include <string>

#include "model/scene.h"
#include "model/visibility.h"
#include "renderer/reformat/lumen_profile.h"
#include "renderer/reformat/reformat_layout.h"

namespace tc {

struct VesselViewState {
  bool open = false;
  bool havePath = false;
  int targetIndex = -1, targetPoint = -1;  // the picked vessel (index) and point
  VesselPath path;
  LumenProfile profile;
  double cursorMm = 0;
  double markMm = -1;  // a second cursor for lengths along the path; < 0: none
  ReformatView cpr = ReformatView::Straightened, slice = ReformatView::Axial;
  double angleDeg = 0, slabMm = 0;
  SlabMode slabMode = SlabMode::Mip;
  float overlayOpacity = 0.6f;  // the centrelines over the 3D view
  bool changed = true;          // the pictures must be redrawn
  bool announce = false;        // log the first redraw of a new path (a point to wait for)

  void clear();
  // A pick in 3D: moves the cursor when it lies on the current path (within the path's radius
  // there), else makes the path from the root to the picked point, cursor at its end.
  std::string pick(const Scene& scene, int vesselIndex, int point, const glm::dvec3& atMm);
  std::string setCursor(double arcMm);
  // The mark at the cursor; the length from it to the cursor, along the path.
  std::string markCursor();
  double markedLengthMm() const { return markMm < 0 ? 0.0 : std::abs(cursorMm - markMm); }
  // After a visibility change: a path whose picked vessel is hidden goes.
  std::string followVisibility(const Visibility& visibility);
};

}  // namespace tc
