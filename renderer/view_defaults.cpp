#include "renderer/view_defaults.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/input_error.h"
#include "model/volume.h"
#include "model/wall_profile.h"

namespace tc {

Bounds volumeBounds(const Volume& v) {
  Bounds b;
  for (int c = 0; c < 8; ++c)
    b.add(v.worldFromIndex(glm::dvec3(c & 1 ? v.dims[0] - 0.5 : -0.5, c & 2 ? v.dims[1] - 0.5 : -0.5, c & 4 ? v.dims[2] - 0.5 : -0.5)));
  return b;
}

Bounds fitBounds(const Scene& s) {
  const Bounds t = s.tree.empty() ? Bounds{} : s.tree.bounds(true);
  return t.empty ? volumeBounds(s.volume) : t;
}

Bounds sceneBounds(const Scene& s) {
  Bounds b = volumeBounds(s.volume);
  if (!s.tree.empty()) {
    const Bounds t = s.tree.bounds(true);
    if (!t.empty) {
      b.add(t.lo);
      b.add(t.hi);
    }
  }
  return b;
}

Camera defaultCamera(const Scene& s, double azimuthDeg, double elevationDeg, double zoom, double viewAngleDeg, int width, int height,
                     bool parallel) {
  Camera c = Camera::fitted(fitBounds(s), azimuthDeg, elevationDeg, zoom, viewAngleDeg, width, height, parallel);
  c.clipTo(sceneBounds(s));
  return c;
}

double openingMargin(const Scene& s) {
  if (s.tree.empty() || s.volume.voxelCount() == 0) return 1.0;
  return marginFromProfile(wallProfile(s.volume, s.tree, kProfileMultiples));
}

StandardView widestStandardView(const Scene& s) {
  const StandardView views[3] = {{0, 0, "anterior"}, {90, 0, "left lateral"}, {0, 90, "superior"}};
  if (s.tree.empty()) return views[0];
  // The points' variance along x, y and z; a view's spread is the total less its view axis's.
  glm::dvec3 sum(0), sq(0);
  double n = 0;
  for (const TubePoint& p : s.tree.points()) {
    sum += p.positionMm;
    sq += p.positionMm * p.positionMm;
    n += 1;
  }
  const glm::dvec3 var = sq / n - (sum / n) * (sum / n);
  const double total = var.x + var.y + var.z;
  const double spread[3] = {total - var.y, total - var.x, total - var.z};  // anterior looks along y, lateral along x, superior along z
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (spread[k] > 1.25 * spread[0] && spread[k] > spread[best]) best = k;
  return views[best];
}

DisplayOptions defaultDisplay(const Scene& s, const Camera& camera, double windowValue, double levelValue) {
  DisplayOptions d;
  const double p50 = s.volume.toStored(volumePercentile(s.volume, 0.5)), p999 = s.volume.toStored(volumePercentile(s.volume, 0.999));
  d.window = std::isnan(windowValue) ? std::max(1.0, p999 - p50) : windowValue / s.volume.valueScale;
  d.level = std::isnan(levelValue) ? 0.5 * (p50 + p999) : s.volume.toStored(levelValue);
  const Bounds fit = fitBounds(s);
  const double along = glm::dot(fit.centre() - camera.position, camera.forward()), radius = 0.5 * glm::length(fit.size());
  d.depthNearMm = std::max(0.0, along - radius);
  d.depthFarMm = along + radius;
  return d;
}

bool autoWindowFromFrame(const Frame& frame, double low, double high, DisplayOptions& o) {
  std::vector<float> v;
  v.reserve(frame.value.size());
  for (float x : frame.value)
    if (!std::isnan(x)) v.push_back(x);
  if (v.empty()) return false;
  const auto at = [&](double q) {
    const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return static_cast<double>(v[k]);
  };
  const double lo = at(low), hi = at(high);
  o.window = std::max(1.0, hi - lo);
  o.level = 0.5 * (lo + hi);
  return true;
}

DisplayOptions displayForFrame(const Scene& s, const Camera& camera, const Frame& frame, bool selective, double windowValue,
                               double levelValue) {
  DisplayOptions d = defaultDisplay(s, camera, windowValue, levelValue);
  if (std::isnan(windowValue) && std::isnan(levelValue)) autoWindowFromFrame(frame, selective ? 0.01 : 0.5, 0.998, d);
  return d;
}

int vesselIndexOrThrow(const VesselTree& tree, int id, const std::string& what) {
  const int i = tree.indexOfId(id);
  if (i < 0) {
    int lo = 0, hi = 0;
    for (std::size_t k = 0; k < tree.vesselCount(); ++k) {
      lo = k == 0 ? tree.vessels()[k].id : std::min(lo, tree.vessels()[k].id);
      hi = k == 0 ? tree.vessels()[k].id : std::max(hi, tree.vessels()[k].id);
    }
    throw InputError(what + ": no vessel with id " + std::to_string(id) + " (the tree has " + std::to_string(tree.vesselCount()) +
                     " vessels, ids " + std::to_string(lo) + ".." + std::to_string(hi) + ")");
  }
  return i;
}

}  // namespace tc
