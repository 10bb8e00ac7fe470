#pragma once
// Four hits of one primitive, on four neighbouring pixels of a row, merged into those pixels'
// open pieces at once (AVX): the common case of TubeProjector::addHit, a solid hit overlapping
// its pixel's open piece of the same vessel, with the same choices to the bit. What it leaves
// (a hit that opens a piece, a tie of entries, a ray that missed) the caller handles lane by lane.
#include <cstdint>

namespace tc {

// A tile's open pieces by pixel (footprint.h), from the row's first pixel of the four; every
// array holds at least four entries from there.
struct OpenPieces4 {
  double* in;
  double* out;
  std::int32_t* vessel;
  std::int32_t* point;
  std::uint32_t* entry;
};

struct MergeResult4 {
  unsigned solid;   // lanes whose ray meets the solid in front of the near plane
  unsigned merged;  // of those, the ones merged here
};

// t0, t1, met: intersect4's answer; tNear per lane; `lanes` the lanes in the primitive's bound.
MergeResult4 mergeSolidHits4(const double* t0, const double* t1, unsigned met, const double* tNear, unsigned lanes, std::int32_t vessel,
                             std::uint32_t primitive, const OpenPieces4& open);

}  // namespace tc
