#include "stenosis_phantom.h"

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

Scene makeStenosisPhantom(const StenosisPhantomOptions& o) {
  const glm::dvec3 d = glm::normalize(o.direction);
  const double step = 0.25 * o.spacingMm;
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
  scene.volume = volumeAround(scene.tree, o.spacingMm, 4.0);
  AngiogramStyle style;
  style.noiseSigma *= o.noiseScale;
  style.biasAmplitude = 0;  // a uniform contrast: the measurement's error is the method's alone
  rasterizeAngiogram(scene.volume, scene.tree, style);
  return scene;
}

}  // namespace tc
