#pragma once
// What a 3D view needs so that a reader knows where they are: the patient directions toward the
// four image edges (from LPS world axes), an orientation marker (the screen directions of the
// L, P and S axes), a scale bar valid at the focal plane, and the depth legend's colours. The
// window draws them with its own font; burnAnnotations draws them into an RGB picture (render
// --annotate, screenshots) with the 5x7 font of glyphs.h.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "renderer/camera.h"
#include "renderer/display.h"

namespace tc {

// The patient direction of a world (LPS) direction: its dominant axis's letter (+x L, -x R,
// +y P, -y A, +z S, -z I), followed by the second axis's if that is more than 22.5 degrees
// off the first ("LA"). Empty for a zero vector.
std::string directionLetters(const glm::dvec3& worldDirection);

struct EdgeLabels {
  std::string left, right, top, bottom;
};
EdgeLabels edgeLabels(const Camera& camera);

// The screen directions (x right, y down; unit length times the axis's share of the screen plane)
// of the patient's left, posterior and superior axes: the orientation marker's three arms.
struct AxisMarker {
  glm::dvec2 left, posterior, superior;
};
AxisMarker axisMarker(const Camera& camera);

// A bar of a round length (1, 2 or 5 times a power of ten mm) about `targetPx` pixels long at
// the focal plane (in parallel projection, everywhere).
struct ScaleBar {
  double lengthMm = 0;
  int lengthPx = 0;
  std::string label;  // "20 mm"
};
ScaleBar scaleBar(const Camera& camera, int targetPx);

// The depth cue's colour at `fraction` from near (0) to far (1), for a white sample (0..1 rgb).
void depthLegendColour(const DisplayOptions& display, double fraction, float rgb[3]);

// What the selective view leaves out, in words: "image inside the vessels x 1.83 only" (and the
// extra mm when there is one).
std::string selectionNoteText(double margin, double extraMarginMm);

// Burns the edge labels, the marker, the scale bar, the depth legend (when the depth cue is
// on) and `lines` (top-left, e.g. the file and window/level) into an RGB picture of the
// camera's size. The font has digits, letters (shown upper case), 'm', space and . - / _ : , ( ) + = % x.
void burnAnnotations(std::vector<std::uint8_t>& rgb, const Camera& camera, const DisplayOptions& display,
                     const std::vector<std::string>& lines);

}  // namespace tc
