#pragma once
// A cerebral-like arterial tree grown in a box: roots enter from below (as the carotids and
// the basilar artery do) and rise; every vessel bends smoothly away from the box's walls and
// from the vessels already grown, and bifurcates after 8-14 of its radii. At a bifurcation the
// vessel goes on as the larger daughter and the smaller one branches off; their radii keep
// Murray's law (r0^3 = r1^3 + r2^3) and their angles to the parent are Murray's optimum
// (cos t1 = (r0^4 + r1^4 - r2^4) / (2 r0^2 r1^2)). No vessel enters another (a vessel
// that would stops there), so the tree crosses only in projection.
#include <cstdint>

#include "vessel_tree.h"

namespace tc {

struct CerebralTreeOptions {
  glm::dvec3 lo{-25.6, -25.6, -12.8}, hi{25.6, 25.6, 12.8};  // the box, world mm
  int roots = 3;
  double rootRadiusMm = 1.8;
  double minRadiusMm = 0.3;  // no branch thinner than this
  double stepMm = 0.2;       // point spacing along a vessel
  int maxVessels = 400;
  std::uint64_t seed = 20011;
};

VesselTree growCerebralTree(const CerebralTreeOptions& options);

// Murray's law for a parent of radius r0 split with asymmetry a = r2 / r1 (0 < a <= 1):
// r1 = r0 / (1 + a^3)^(1/3), r2 = a r1; and each daughter's optimal angle to the parent's axis.
struct MurraySplit {
  double r1 = 0, r2 = 0;          // larger and smaller daughter
  double angle1 = 0, angle2 = 0;  // radians
};
MurraySplit murraySplit(double r0, double asymmetry);

}  // namespace tc
