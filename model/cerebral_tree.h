#pragma once
// A cerebral-like arterial tree grown in a box. Roots enter from below (as the carotids and the
// basilar artery do) and rise; the tree then grows by space colonisation toward points that
// stand for the tissue still to be supplied, so its branches divide the box among them, turn
// smoothly, and end where their territory is supplied. Radii follow Murray's law through the
// flow each vessel carries (r^3 proportional to the terminals it feeds, so r0^3 = r1^3 + r2^3
// at every branch). A branch that would enter another vessel is cut (and the radii recomputed),
// so the tree crosses only in projection.
#include <cstdint>

#include "vessel_tree.h"

namespace tc {

struct CerebralTreeOptions {
  glm::dvec3 lo{-25.6, -25.6, -12.8}, hi{25.6, 25.6, 12.8};  // the box, world mm
  int roots = 3;
  double rootRadiusMm = 1.8;
  double minRadiusMm = 0.3;  // no vessel thinner than this (the roots thicken instead)
  double stepMm = 0.2;       // point spacing along a vessel
  int territories = 150;     // points of tissue to supply: more give more, finer vessels (600 in
                             // the phantom's box end in about 100 terminals)
  std::uint64_t seed = 20011;
};

VesselTree growCerebralTree(const CerebralTreeOptions& options);

}  // namespace tc
