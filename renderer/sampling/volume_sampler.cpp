#include "renderer/sampling/volume_sampler.h"

#include <cstdlib>

namespace tc {

const char* rayVesselsName(RayVessels v) { return v == RayVessels::Every ? "every" : "nearest"; }

bool parseRayVessels(const std::string& name, RayVessels& out) {
  if (name == "every") out = RayVessels::Every;
  else if (name == "nearest") out = RayVessels::Nearest;
  else return false;
  return true;
}

bool haveWideMip() {
  static const bool have = __builtin_cpu_supports("avx2") && !std::getenv("TC_SCALAR");  // TC_SCALAR: the scalar kernels, for comparisons
  return have;
}

VolumeSampler::VolumeSampler(const Volume& v)
    : indexFromWorld_(glm::inverse(v.worldFromIndexLinear())),
      originMm_(v.originMm),
      n_{v.dims[0], v.dims[1], v.dims[2]},
      max_{static_cast<double>(v.dims[0] - 1), static_cast<double>(v.dims[1] - 1), static_cast<double>(v.dims[2] - 1)},
      sy_(v.dims[0]),
      sz_(v.dims[0] * v.dims[1]),
      voxels_(v.voxels.get()),
      minSpacing_(std::min({v.spacingMm.x, v.spacingMm.y, v.spacingMm.z})),
      wideMip_(haveWideMip() && v.dims[0] * v.dims[1] * v.dims[2] < (std::int64_t{1} << 31) - 1) {}

bool VolumeSampler::clipToBox(const IndexRay& r, const glm::dvec3& lo, const glm::dvec3& hi, double& t0, double& t1) {
  for (int a = 0; a < 3; ++a) {
    if (r.direction[a] == 0.0) {  // parallel to this slab: inside it or a miss
      if (r.origin[a] < lo[a] || r.origin[a] > hi[a]) return false;
      continue;
    }
    const double inv = 1.0 / r.direction[a];  // one division per axis
    double ta = (lo[a] - r.origin[a]) * inv, tb = (hi[a] - r.origin[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 < t1;
}

void clipToTreeBox(const Volume& volume, const VesselTree& tree, glm::dvec3& lo, glm::dvec3& hi) {
  const Bounds b = tree.bounds(true);
  glm::dvec3 ilo(1e300), ihi(-1e300);
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 w(c & 1 ? b.hi.x : b.lo.x, c & 2 ? b.hi.y : b.lo.y, c & 4 ? b.hi.z : b.lo.z);
    const glm::dvec3 i = volume.indexFromWorld(w);
    ilo = glm::min(ilo, i);
    ihi = glm::max(ihi, i);
  }
  lo = glm::max(lo, ilo);
  hi = glm::min(hi, ihi);
}

}  // namespace tc
