#include "coronary_phantom.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "tree_rasterizer.h"

namespace tc {

namespace {

double occupancy(double signedDistanceMm, double sigmaMm) { return 0.5 * std::erfc(signedDistanceMm / (std::sqrt(2.0) * sigmaMm)); }

// Arc length at each point of a vessel.
std::vector<double> arcsOf(std::span<const TubePoint> pts) {
  std::vector<double> arc(pts.size(), 0.0);
  for (std::size_t i = 1; i < pts.size(); ++i) arc[i] = arc[i - 1] + glm::distance(pts[i].positionMm, pts[i - 1].positionMm);
  return arc;
}

glm::dvec3 pointAtArc(std::span<const TubePoint> pts, const std::vector<double>& arc, double s, double* radius = nullptr) {
  std::size_t i = 0;
  while (i + 2 < pts.size() && arc[i + 1] < s) ++i;
  const double len = arc[i + 1] - arc[i], f = len > 0 ? std::clamp((s - arc[i]) / len, 0.0, 1.0) : 0.0;
  if (radius) *radius = pts[i].radiusMm + f * (pts[i + 1].radiusMm - pts[i].radiusMm);
  return pts[i].positionMm + f * (pts[i + 1].positionMm - pts[i].positionMm);
}

// The nearest vessel axis of each voxel, found by stamping every segment over its box.
struct Nearest {
  std::vector<float> outer;  // signed distance to the wall's outer surface (the key)
  std::vector<float> axis, healthy, lumen;
  std::vector<std::int8_t> material;  // -1 none, else a PlaqueKind
};

void stampSegment(const CoronaryPhantom& ph, const Volume& v, int vessel, std::size_t i, const std::vector<double>& arc, Nearest& n) {
  const auto pts = ph.scene.tree.pointsOf(vessel);
  const glm::dvec3 a = pts[i].positionMm, b = pts[i + 1].positionMm, ab = b - a;
  const double reach = std::max(pts[i].radiusMm, pts[i + 1].radiusMm) + ph.style.wallMm + 4 * ph.style.blurMm + ph.style.spotRadiusMm;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const glm::dvec3& q : {a, b}) lo = glm::min(lo, v.indexFromWorld(q)), hi = glm::max(hi, v.indexFromWorld(q));
  const glm::dvec3 pad = reach / v.spacingMm;
  const auto clampAxis = [&](double x, int k) { return std::clamp<std::int64_t>(static_cast<std::int64_t>(x), 0, v.dims[static_cast<std::size_t>(k)] - 1); };
  const double len2 = std::max(glm::dot(ab, ab), 1e-12);
  for (std::int64_t z = clampAxis(std::floor(lo.z - pad.z), 2); z <= clampAxis(std::ceil(hi.z + pad.z), 2); ++z)
    for (std::int64_t y = clampAxis(std::floor(lo.y - pad.y), 1); y <= clampAxis(std::ceil(hi.y + pad.y), 1); ++y)
      for (std::int64_t x = clampAxis(std::floor(lo.x - pad.x), 0); x <= clampAxis(std::ceil(hi.x + pad.x), 0); ++x) {
        const glm::dvec3 p = v.worldFromIndex(glm::dvec3(x, y, z));
        const double t = std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0);
        const double d = glm::distance(p, a + t * ab), rh = pts[i].radiusMm + t * (pts[i + 1].radiusMm - pts[i].radiusMm);
        const auto k = static_cast<std::size_t>(x + v.dims[0] * (y + v.dims[1] * z));
        if (d - (rh + ph.style.wallMm) >= n.outer[k]) continue;
        n.outer[k] = static_cast<float>(d - (rh + ph.style.wallMm)), n.axis[k] = static_cast<float>(d), n.healthy[k] = static_cast<float>(rh);
        const double s = arc[i] + t * (arc[i + 1] - arc[i]);
        n.lumen[k] = static_cast<float>(coronaryLumenRadius(ph, vessel, s, rh));
        n.material[k] = -1;
        for (const PlaqueSite& site : ph.plaques)
          if (site.vesselIndex == vessel && site.degree > 0 && std::abs(s - site.arcMm) < 0.5 * site.lengthMm) n.material[k] = static_cast<std::int8_t>(site.kind);
      }
}

// Fat, wall, plaque and blood as nested blurred shells; the spots; the noise.
double voxelValue(const CoronaryPhantom& ph, const Nearest& n, std::size_t k, const glm::dvec3& p) {
  const CoronaryStyle& s = ph.style;
  double v = s.fat;
  if (n.outer[k] < 1e29f) {
    const double d = n.axis[k], rh = n.healthy[k], rl = n.lumen[k], sigma = s.blurMm;
    const double material = n.material[k] == static_cast<std::int8_t>(PlaqueKind::Calcified) ? s.calcium : s.softPlaque;
    const double oh = occupancy(d - rh, sigma), ol = occupancy(d - rl, sigma);
    v += (s.wall - s.fat) * occupancy(d - rh - s.wallMm, sigma) + (s.blood - s.wall) * oh + (material - s.blood) * (oh - ol);
  }
  for (const PlaqueSite& site : ph.plaques)
    if (site.degree == 0) v += (s.calcium - v) * occupancy(glm::distance(p, site.centreMm) - s.spotRadiusMm, s.blurMm);
  return v;
}

}  // namespace

double coronaryLumenRadius(const CoronaryPhantom& ph, int vesselIndex, double arcMm, double treeRadiusMm) {
  double r = treeRadiusMm;
  for (const PlaqueSite& site : ph.plaques) {
    if (site.vesselIndex != vesselIndex || site.degree <= 0) continue;
    const double u = (arcMm - site.arcMm) / (0.5 * site.lengthMm);
    if (std::abs(u) < 1) r = std::min(r, treeRadiusMm * (1 - site.degree * 0.5 * (1 + std::cos(M_PI * u))));
  }
  return r;
}

std::vector<PlaqueSite> defaultPlaqueSites(const VesselTree& tree) {
  std::vector<PlaqueSite> sites;
  const auto at = [&](int v, double fraction, double degree, PlaqueKind kind) {
    if (v >= static_cast<int>(tree.vesselCount())) return;
    const std::vector<double> arc = arcsOf(tree.pointsOf(v));
    sites.push_back({v, fraction * arc.back(), degree, 4.0, kind});
  };
  at(0, 0.4, 0.5, PlaqueKind::Soft);
  at(1, 0.3, 0.7, PlaqueKind::Calcified);
  at(2, 0.5, 0.0, PlaqueKind::Calcified);
  return sites;
}

CoronaryPhantom makeCoronaryPhantom(VesselTree tree, double spacingMm, const CoronaryStyle& style, std::vector<PlaqueSite> sites) {
  CoronaryPhantom ph;
  ph.style = style;
  ph.plaques = sites.empty() ? defaultPlaqueSites(tree) : std::move(sites);
  ph.scene.tree = std::move(tree);
  // Each site's place; a spot sits in the wall, on the side of the first normal-ish direction.
  for (PlaqueSite& site : ph.plaques) {
    const auto pts = ph.scene.tree.pointsOf(site.vesselIndex);
    const std::vector<double> arc = arcsOf(pts);
    double r = 0;
    site.centreMm = pointAtArc(pts, arc, site.arcMm, &r);
    if (site.degree == 0) {
      const glm::dvec3 t = glm::normalize(pointAtArc(pts, arc, site.arcMm + 0.5) - pointAtArc(pts, arc, site.arcMm - 0.5));
      const glm::dvec3 side = glm::normalize(glm::cross(t, std::abs(t.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0)));
      site.centreMm += (r + 0.5 * style.wallMm) * side;
    }
  }
  Volume& v = ph.scene.volume;
  v = volumeAround(ph.scene.tree, spacingMm, 4.0);
  const std::size_t count = v.voxelCount();
  Nearest n{std::vector<float>(count, 1e30f), std::vector<float>(count), std::vector<float>(count), std::vector<float>(count), std::vector<std::int8_t>(count, -1)};
  for (int vessel = 0; vessel < static_cast<int>(ph.scene.tree.vesselCount()); ++vessel) {
    const std::vector<double> arc = arcsOf(ph.scene.tree.pointsOf(vessel));
    for (std::size_t i = 0; i + 1 < arc.size(); ++i) stampSegment(ph, v, vessel, i, arc, n);
  }
  std::vector<float> hu(count);
  std::mt19937_64 rng(style.seed);
  std::normal_distribution<double> noise(0.0, style.noiseHu);
  for (std::size_t k = 0; k < count; ++k) {
    const auto x = static_cast<std::int64_t>(k) % v.dims[0], y = static_cast<std::int64_t>(k) / v.dims[0] % v.dims[1], z = static_cast<std::int64_t>(k) / (v.dims[0] * v.dims[1]);
    hu[k] = static_cast<float>(voxelValue(ph, n, k, v.worldFromIndex(glm::dvec3(x, y, z))) + noise(rng));
  }
  Volume out = volumeOnGrid(v, std::span<const float>(hu));
  ph.scene.volume = std::move(out);
  return ph;
}

}  // namespace tc
