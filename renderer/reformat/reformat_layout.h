#pragma once
// Where each pixel of a 2D vessel view lies in the world. Every view is a stack of sampled
// lines: image row y holds the world points origin + x * pixelMm * across (x = 0 .. width-1),
// and a thick slab gathers samples along the row's slab normal. The views differ only in how
// they place their rows:
//   cross        a plane normal to the path at the cursor (viewed downstream)
//   straightened rows at even arc lengths, across the path along its rotated normal (isometric:
//                true lengths along the path, section 5.2 of the vessel-visualization paper)
//   stretched    rows across the path along one fixed direction, spaced so that the distances
//                between path points are kept (Kanitsar's stretched CPR)
//   projected    the same surface seen along a fixed direction (projected CPR; where the path
//                doubles back, the part nearer the viewer)
//   axial, coronal, sagittal   world planes through the cursor, in radiological convention
#include <limits>
#include <vector>

#include "model/volume.h"
#include "vessel_path.h"

namespace tc {

enum class ReformatView { Cross, Straightened, Stretched, Projected, Axial, Coronal, Sagittal };
enum class SlabMode { Mip, Mean, Min };
const char* reformatViewName(ReformatView view);

struct ReformatSettings {
  ReformatView view = ReformatView::Straightened;
  double angleDeg = 0;  // rotation about the path (cross, CPRs)
  double cursorArcMm = std::numeric_limits<double>::quiet_NaN();  // NaN: the path's end
  double slabMm = 0;    // 0: a thin plane
  SlabMode slabMode = SlabMode::Mip;
  int width = 512, height = 512;
  double halfWidthMm = 0;  // cross-section and CPR width either side of the path; 0: from the radii
};

struct ReformatRow {
  glm::dvec3 originMm{0.0}, across{1, 0, 0}, slabNormal{0, 0, 1};
  double arcMm = 0;  // the path's arc length this row shows (CPRs), or the cursor's
  bool valid = false;
};

struct ReformatLayout {
  ReformatView view = ReformatView::Cross;
  int width = 0, height = 0;
  double pixelMm = 1;
  std::vector<ReformatRow> rows;
  std::vector<glm::dvec2> pathPixels;  // the path's samples in the image (for the overlay)
  glm::dvec2 cursorPixel{0.0};
  double cursorArcMm = 0;
  glm::dvec3 rightWorld{1, 0, 0}, downWorld{0, 1, 0};  // the image axes in the world, at the centre
  glm::dvec3 planeNormal{0, 0, 1};                     // for cross and slices: the plane's normal
  glm::dvec3 cursorMm{0.0};
};

// Throws InputError for an empty path, a size out of 1..8192, a slab < 0 or a non-finite angle.
ReformatLayout layoutReformat(const VesselPath& path, const Volume& volume, const ReformatSettings& settings);

// A world point's pixel in a plane view (cross, axial, coronal, sagittal).
glm::dvec2 planePixel(const ReformatLayout& layout, const glm::dvec3& pointMm);

}  // namespace tc
