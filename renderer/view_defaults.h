#pragma once
// Defaults a clinician expects on opening a scene: the camera fits the vessel tree (or the
// volume when there is none), near/far enclose the whole scene, the window/level spans the
// volume's median to its 99.9th percentile, and the depth cue spans the fitted sphere.
#include "renderer/camera.h"
#include "renderer/display.h"
#include "renderer/frame.h"
#include "model/scene.h"

namespace tc {

Bounds volumeBounds(const Volume& v);       // the volume's box in world mm
Bounds fitBounds(const Scene& s);           // the tree (with radii), else the volume
Bounds sceneBounds(const Scene& s);         // both

// The standard views of the panel's buttons, as azimuth/elevation for defaultCamera.
struct StandardView {
  double azimuthDeg = 0, elevationDeg = 0;
  const char* name = "anterior";
};
// Of the anterior, left lateral and superior views, the one across whose screen the tree's
// points spread widest (the variance of the points off the view axis). The anterior view, the
// clinical habit, stays unless another is at least 25 % wider; no tree: anterior. A vessel
// running front to back (the aorta pair) would otherwise open end-on, as a circle.
StandardView widestStandardView(const Scene& s);

// The fuzzy margin a scene opens with: where its wall profile reaches the background
// (model/wall_profile.h), so the view shows the lumen, its wall and a little around it rather
// than cutting the image at the segmentation's surface; 1 for a tree without a volume.
double openingMargin(const Scene& s);

// The default camera: fitted to fitBounds(s) from azimuth/elevation, with near/far enclosing
// the whole scene (the volume too: a block MIP must not be clipped to the tree's sphere).
Camera defaultCamera(const Scene& s, double azimuthDeg, double elevationDeg, double zoom, double viewAngleDeg, int width, int height,
                     bool parallel = false);

// window/level in value units (NaN: automatic), converted to stored units for display.
DisplayOptions defaultDisplay(const Scene& s, const Camera& camera, double windowValue, double levelValue);

// A window/level spanning the frame's values from the `low` to the `high` quantile (stored
// units), over the pixels that have a value; false if none has. Selective frames hold vessels
// only, so their own values give a window that shows the vessels, not the background.
bool autoWindowFromFrame(const Frame& frame, double low, double high, DisplayOptions& options);

// The display a render starts with: defaultDisplay, then, unless the caller gave a window or
// level, the window fitted to the frame (1st (selective) or 50th (block) to 99.8th percentile).
DisplayOptions displayForFrame(const Scene& s, const Camera& camera, const Frame& frame, bool selective, double windowValue,
                               double levelValue);

// Vessel index of a vessel id, or InputError naming `what` (e.g. "--hide").
int vesselIndexOrThrow(const VesselTree& tree, int id, const std::string& what);

}  // namespace tc
