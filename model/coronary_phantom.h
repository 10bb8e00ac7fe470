#pragma once
// A coronary CTA made around a real coronary centreline tree (case study 6.2 of the
// vessel-visualization paper has no public data): in Hounsfield units, contrast-filled blood in
// the lumen, a vessel wall of fixed thickness about it, fat outside, and plaques of known kind
// and degree at known places: a soft-plaque stenosis, a calcified stenosis, and a calcified spot
// in the wall without a stenosis. Partial volume (a Gaussian point spread) and noise as a
// scanner would give them. The tree is the truth of the lumen's healthy centreline and radius.
#include <cstdint>
#include <vector>

#include "scene.h"

namespace tc {

enum class PlaqueKind { Soft, Calcified };

struct PlaqueSite {
  int vesselIndex = 0;
  double arcMm = 0;     // along the vessel from its first point
  double degree = 0;    // diameter stenosis of the lumen (0: a spot in the wall, no narrowing)
  double lengthMm = 4;  // the narrowed stretch
  PlaqueKind kind = PlaqueKind::Soft;
  glm::dvec3 centreMm{0.0};  // filled in: where it lies
};

struct CoronaryStyle {
  double fat = -80, wall = 120, softPlaque = 50, blood = 350, calcium = 900;  // HU
  double wallMm = 1.0;         // the wall's thickness outside the lumen
  double spotRadiusMm = 0.6;   // a calcified spot in the wall
  double blurMm = 0.2;         // point-spread sigma
  double noiseHu = 20;
  std::uint64_t seed = 7;
};

struct CoronaryPhantom {
  Scene scene;
  std::vector<PlaqueSite> plaques;
  CoronaryStyle style;
};

// The default sites on `tree`'s first three vessels (the plaques' places are fractions of
// their lengths): a 50 % soft stenosis at 40 % of the first, a 70 % calcified stenosis at 30 %
// of the second, a calcified spot at 50 % of the third (fewer vessels: fewer sites).
std::vector<PlaqueSite> defaultPlaqueSites(const VesselTree& tree);

// The volume box around the tree (4 mm padded) at `spacingMm`, stored as HU + 1024.
CoronaryPhantom makeCoronaryPhantom(VesselTree tree, double spacingMm = 0.4, const CoronaryStyle& style = {},
                                    std::vector<PlaqueSite> sites = {});

// The lumen radius at arc s of vessel v: the tree's radius narrowed by the stenoses there.
double coronaryLumenRadius(const CoronaryPhantom& phantom, int vesselIndex, double arcMm, double treeRadiusMm);

}  // namespace tc
