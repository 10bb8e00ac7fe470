#pragma once
// A 2D vessel view made into an 8-bit RGB picture: window/level, then the overlays a reader
// needs: the path, the cursor (a tick across a CPR, a crosshair in a plane), the lumen outline
// in a cross-section, the orientation letters (L/R, A/P, S/I) at the edges and a scale bar.
#include <cstdint>
#include <optional>
#include <vector>

#include "model/transfer_function.h"
#include "reformat_render.h"

namespace tc {

struct WindowLevel {
  double lo = 0, hi = 1;  // the values shown black and white
};

struct ReformatOverlays {
  const TransferFunction* colours = nullptr;  // e.g. TF_2D: the windowed grey blended with its colour by its opacity
  bool path = true, cursor = true, labels = true, scaleBar = true;
  std::vector<std::optional<glm::dvec3>> lumenHits;  // cross-section: the wall's hitpoints
};

struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

// The background (the volume's median) black, 1.25 x the blood on the path white.
WindowLevel defaultWindow(const Volume& volume, const VesselPath& path);
// The same from values already known (a lumen profile holds both).
WindowLevel defaultWindow(double backgroundValue, double bloodValue);

void drawReformat(const ReformatImage& image, const ReformatLayout& layout, const WindowLevel& window, const ReformatOverlays& overlays,
                  Picture& out);

// The letter of the patient direction nearest a world direction (LPS): L R P A S I.
char orientationLetter(const glm::dvec3& direction);

}  // namespace tc
