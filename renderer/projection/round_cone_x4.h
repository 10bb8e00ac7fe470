#pragma once
// Four rays from one eye against a round cone at once (AVX, double precision). The arithmetic is
// that of RoundCone::intersect(FromOrigin, ...), operation for operation and in the same order,
// so every lane's answer is the scalar answer to the bit; the lanes the vector form leaves out
// (a ray nearly parallel to the cone's axis or to its generators) take the scalar test. The
// projection's inner loop runs it where the CPU has AVX (checked once at run time).
#include "renderer/projection/round_cone.h"

namespace tc {

bool haveWideConeTest();

// Directions: dx[0..3], dy[0..3], dz[0..3] (unit length). Returns one bit per lane that met
// the solid, whose interval is then in tIn[lane], tOut[lane]. The cone must not be sphereOnly.
unsigned intersect4(const RoundCone& c, const RoundCone::FromOrigin& f, const double* dx, const double* dy, const double* dz,
                    double* tIn, double* tOut);

}  // namespace tc
