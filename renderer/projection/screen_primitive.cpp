#include "renderer/projection/screen_primitive.h"

#include <algorithm>
#include <cmath>

namespace tc {

namespace {

struct ScreenBox {
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  void add(double u, double v) {
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
};

// Camera coordinates: x right, y up, z forward from the eye (mm).
glm::dvec3 toCamera(const RayGenerator& r, const glm::dvec3& p) {
  const glm::dvec3 q = p - r.eye();
  return {glm::dot(q, r.right()), glm::dot(q, r.up()), glm::dot(q, r.forward())};
}

// Continuous pixel coordinates of a camera-space point (perspective: z > 0).
void toPixel(const RayGenerator& r, const glm::dvec3& c, double& u, double& v) {
  const double sx = r.parallel() ? c.x : c.x / c.z, sy = r.parallel() ? c.y : c.y / c.z;
  u = (sx / r.halfWidth() + 1.0) * 0.5 * r.width();
  v = (1.0 - sy / r.halfHeight()) * 0.5 * r.height();
}

// The screen box of a sphere wholly in front of the eye (z - radius > 0), perspective: the
// extreme tangents x/z satisfy (x z +- R sqrt(x^2 + z^2 - R^2)) / (z^2 - R^2).
void sphereBox(const RayGenerator& r, const glm::dvec3& c, double radius, ScreenBox& box) {
  if (r.parallel()) {
    double u0, v0, u1, v1;
    toPixel(r, c - glm::dvec3(radius, radius, 0), u0, v0);
    toPixel(r, c + glm::dvec3(radius, radius, 0), u1, v1);
    box.add(u0, v0);
    box.add(u1, v1);
    return;
  }
  const double z2r2 = c.z * c.z - radius * radius;
  const auto extremes = [&](double x, double& lo, double& hi) {
    const double s = radius * std::sqrt(std::max(0.0, x * x + z2r2));
    lo = (x * c.z - s) / z2r2;
    hi = (x * c.z + s) / z2r2;
  };
  double tx0, tx1, ty0, ty1;
  extremes(c.x, tx0, tx1);
  extremes(c.y, ty0, ty1);
  const double W = r.width(), H = r.height();
  box.add((tx0 / r.halfWidth() + 1.0) * 0.5 * W, (1.0 - ty1 / r.halfHeight()) * 0.5 * H);
  box.add((tx1 / r.halfWidth() + 1.0) * 0.5 * W, (1.0 - ty0 / r.halfHeight()) * 0.5 * H);
}

// Whether the segment (au, av)-(bu, bv) meets the square [x, x+1] x [y, y+1] (Liang-Barsky).
bool segmentMeetsSquare(double au, double av, double bu, double bv, int x, int y) {
  // Boxes apart: no meeting, and no division (most pixels a thin primitive's ray misses).
  if (std::max(au, bu) < x || std::min(au, bu) > x + 1.0 || std::max(av, bv) < y || std::min(av, bv) > y + 1.0) return false;
  double t0 = 0, t1 = 1;
  const double du = bu - au, dv = bv - av;
  const double p[4] = {-du, du, -dv, dv};
  const double q[4] = {au - x, x + 1.0 - au, av - y, y + 1.0 - av};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

// The centreline point nearest axial fraction f of the cone (a simplified cone spans several).
inline std::int32_t pointAt(const ScreenPrimitive& p, double f) {
  // (round half up by hand: std::lround is a libm call in the hottest loop)
  return p.point0 + static_cast<std::int32_t>(std::clamp(f, 0.0, 1.0) * (p.point1 - p.point0) + 0.5);
}

}  // namespace

ScreenPrimitive projectPrimitive(const RoundCone& cone, const RayGenerator& rays) {
  ScreenPrimitive p;
  p.cone = &cone;
  p.perspective = !rays.parallel();
  if (p.perspective) p.fromEye = cone.prepare(rays.eye());
  const glm::dvec3 ca = toCamera(rays, cone.a), cb = toCamera(rays, cone.b);
  const double ra = cone.sphereOnly ? std::max(cone.ra, cone.rb) : cone.ra, rb = cone.sphereOnly ? ra : cone.rb;
  const double nearMm = rays.nearMm();
  // Wholly behind the near plane: nothing to draw.
  if (std::max(ca.z + ra, cb.z + rb) < nearMm) return p;
  const double W = rays.width(), H = rays.height();
  // Conservative bound. The hull's projection is the hull of the spheres' projections, so its
  // box is the union of theirs, as long as both spheres lie in front of the eye; a primitive
  // reaching the eye's plane may cover any pixel.
  ScreenBox box;
  const double guard = 1e-6 * std::max({std::abs(ca.z), std::abs(cb.z), ra, rb, 1.0});
  if (rays.parallel() || std::min(ca.z - ra, cb.z - rb) > guard) {
    if (cone.sphereOnly) sphereBox(rays, cone.sphereIsB ? cb : ca, ra, box);
    else {
      sphereBox(rays, ca, ra, box);
      sphereBox(rays, cb, rb, box);
    }
    // Pixel x covers [x, x+1): the bound holds every pixel whose square the box touches, a
    // little widened against rounding.
    const double pad = 1e-3;
    p.x0 = static_cast<int>(std::max(0.0, std::floor(box.u0 - pad)));
    p.x1 = static_cast<int>(std::min(W - 1, std::floor(std::min(box.u1 + pad, 1e9))));
    p.y0 = static_cast<int>(std::max(0.0, std::floor(box.v0 - pad)));
    p.y1 = static_cast<int>(std::min(H - 1, std::floor(std::min(box.v1 + pad, 1e9))));
    if (box.u1 + pad < 0 || box.v1 + pad < 0 || box.u0 - pad > W || box.v0 - pad > H) p.x1 = p.x0 - 1;
  } else {
    p.x0 = 0;
    p.y0 = 0;
    p.x1 = static_cast<int>(W) - 1;
    p.y1 = static_cast<int>(H) - 1;
  }
  // The centreline's part in front of the near plane, projected.
  const glm::dvec3 cA = cone.sphereOnly ? (cone.sphereIsB ? cb : ca) : ca, cB = cone.sphereOnly ? cA : cb;
  if (rays.parallel()) {
    p.hasAxis = true;
  } else if (cA.z >= nearMm || cB.z >= nearMm) {
    p.hasAxis = true;
    if (cA.z < nearMm) p.s0 = (nearMm - cA.z) / (cB.z - cA.z);
    if (cB.z < nearMm) p.s1 = (nearMm - cA.z) / (cB.z - cA.z);
  }
  if (p.hasAxis) {
    const glm::dvec3 e0 = cA + p.s0 * (cB - cA), e1 = cA + p.s1 * (cB - cA);
    toPixel(rays, glm::dvec3(e0.x, e0.y, std::max(e0.z, nearMm)), p.au, p.av);
    toPixel(rays, glm::dvec3(e1.x, e1.y, std::max(e1.z, nearMm)), p.bu, p.bv);
  }
  // Thin when the smallest sphere along the cone projects to under ~0.75 px: a disc of
  // radius r at distance D covers at least r / D in tangent units anywhere in view.
  const double minR = std::min(ra, rb);
  double pxRadius;
  if (rays.parallel()) {
    pxRadius = minR / (2.0 * rays.halfHeight() / H);
  } else {
    const double maxDist = std::max(glm::length(ca), glm::length(cb));
    pxRadius = minR / maxDist / (2.0 * rays.halfHeight() / H);
  }
  p.mayBeThin = !(pxRadius > 0.75);
  p.pxRadius = pxRadius > 0 ? pxRadius : 0.0;  // (NaN reads as thin)
  return p;
}

std::int32_t entryPoint(const ScreenPrimitive& p, const Ray& ray, double tIn) {
  const RoundCone& c = *p.cone;
  if (c.sphereOnly) return c.sphereIsB ? p.point1 : p.point0;
  const glm::dvec3 entry = ray.origin + tIn * ray.direction;
  return pointAt(p, glm::dot(entry - c.a, c.u) / c.length);
}

bool testPixel(const ScreenPrimitive& p, const Ray& ray, double tNear, int x, int y, bool thinRule, PixelHit& hit) {
  bool solid;
  if (!testPixelInterval(p, ray, tNear, x, y, thinRule, hit, solid)) return false;
  if (solid) hit.point = entryPoint(p, ray, hit.tIn);
  return true;
}

bool testPixelInterval(const ScreenPrimitive& p, const Ray& ray, double tNear, int x, int y, bool thinRule, PixelHit& hit, bool& solid) {
  const RoundCone& c = *p.cone;
  double t0, t1;
  const bool met = p.perspective ? c.intersect(p.fromEye, ray.direction, t0, t1) : c.intersect(ray.origin, ray.direction, t0, t1);
  solid = met && t1 > tNear;
  if (solid) {
    hit.tIn = std::max(t0, tNear);
    hit.tOut = t1;
    hit.point = -1;
    return true;
  }
  return thinRule && thinRuleHit(p, ray, tNear, x, y, hit);
}

bool thinRuleHit(const ScreenPrimitive& p, const Ray& ray, double tNear, int x, int y, PixelHit& hit) {
  const RoundCone& c = *p.cone;
  if (!p.hasAxis || !segmentMeetsSquare(p.au, p.av, p.bu, p.bv, x, y)) return false;
  // The centreline point nearest the ray (segment parameter within [s0, s1]).
  const glm::dvec3 a = c.sphereOnly ? (c.sphereIsB ? c.b : c.a) : c.a;
  const glm::dvec3 ab = c.sphereOnly ? glm::dvec3(0.0) : c.b - c.a;
  const double ra = c.sphereOnly ? std::max(c.ra, c.rb) : c.ra, rb = c.sphereOnly ? ra : c.rb;
  double s = p.s0;
  const double abab = glm::dot(ab, ab);
  if (abab > 0) {
    const glm::dvec3 w = a - ray.origin;
    const double dab = glm::dot(ray.direction, ab);
    const double denom = abab - dab * dab;  // |ab|^2 sin^2 of the angle between ray and axis
    s = denom > 1e-12 * abab ? (dab * glm::dot(w, ray.direction) - glm::dot(w, ab)) / denom : p.s0;
    s = std::clamp(s, p.s0, p.s1);
  }
  const glm::dvec3 q = a + s * ab;
  const double r = ra + s * (rb - ra);
  const double t = glm::dot(q - ray.origin, ray.direction);
  if (t + r <= tNear) return false;
  hit.tIn = std::max(t - r, tNear);
  hit.tOut = t + r;
  hit.point = pointAt(p, s);
  if (c.sphereOnly) hit.point = c.sphereIsB ? p.point1 : p.point0;
  return true;
}

}  // namespace tc
