#include "stenosis_phantom.h"

#include <algorithm>
#include <cmath>

#include "tree_rasterizer.h"

namespace tc {

double stenosisRadiusAt(const StenosisPhantomOptions& o, double s) {
  double r = o.radiusMm;
  for (const StenosisSite& site : o.stenoses) {
    const double u = (s - site.arcMm) / (0.5 * site.lengthMm);
    if (std::abs(u) < 1) r = std::min(r, o.radiusMm * (1 - site.degree * 0.5 * (1 + std::cos(M_PI * u))));
  }
  return r;
}

namespace {

// The box about the tree, 4 mm padded, on the requested grid: index axes along the direction's
// columns, so a flipped axis puts the origin at the box's far corner.
Volume gridAround(const VesselTree& tree, const StenosisPhantomOptions& o) {
  const Bounds b = tree.bounds(true);
  glm::dvec3 lo(1e300), hi(-1e300);
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner(k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z);
    const glm::dvec3 u = glm::transpose(o.gridDirection) * corner;
    lo = glm::min(lo, u - 4.0), hi = glm::max(hi, u + 4.0);
  }
  Volume v;
  v.spacingMm = o.spacingMm, v.direction = o.gridDirection, v.originMm = o.gridDirection * lo;
  for (int a = 0; a < 3; ++a) v.dims[static_cast<std::size_t>(a)] = static_cast<std::int64_t>(std::ceil((hi[a] - lo[a]) / o.spacingMm[a])) + 1;
  return v;
}

}  // namespace

Scene makeStenosisPhantom(const StenosisPhantomOptions& o) {
  const glm::dvec3 d = glm::normalize(o.axis);
  const double step = 0.25 * std::min({o.spacingMm.x, o.spacingMm.y, o.spacingMm.z});
  std::vector<TubePoint> points;
  const int n = static_cast<int>(std::ceil(o.lengthMm / step));
  for (int i = 0; i <= n; ++i) {
    const double s = std::min(o.lengthMm, i * step);
    points.push_back({s * d, stenosisRadiusAt(o, s)});
  }
  VesselTreeBuilder builder;
  builder.addVessel(1, Vessel::kNoParent, -1, points);
  Scene scene;
  scene.tree = std::move(builder).build();
  scene.volume = gridAround(scene.tree, o);
  AngiogramStyle style;
  style.noiseSigma *= o.noiseScale;
  style.biasAmplitude = 0;  // a uniform contrast: the measurement's error is the method's alone
  rasterizeAngiogram(scene.volume, scene.tree, style);
  return scene;
}

}  // namespace tc
