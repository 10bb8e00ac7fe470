#include "renderer/projection/round_cone.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ray (d unit) against sphere (c, r); widens [lo, hi] by the hit.
inline void sphereInterval(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& c, double r, double& lo, double& hi) {
  const glm::dvec3 w = o - c;
  const double b = glm::dot(w, d);
  // |w|^2 - b^2 is the squared distance from c to the line, computed without cancellation.
  const glm::dvec3 perp = w - b * d;
  const double disc = r * r - glm::dot(perp, perp);
  if (disc < 0) return;
  const double s = std::sqrt(disc);
  lo = std::min(lo, -b - s);
  hi = std::max(hi, -b + s);
}

// The part of the line inside the cone (f(t) = A t^2 + 2 B t + C <= 0) and the slab [s0, s1];
// widens [lo, hi] by it. Returns true when the piece enters and leaves through the cone's
// side, strictly between the slab's planes: that side is the hull's own boundary, so the piece
// is then the whole interval through the (convex) hull and the spheres need no test.
bool frustumPiece(double A, double B, double C, double s0, double s1, double& lo, double& hi) {
  double p0 = kInf, p1 = -kInf;
  const auto addPiece = [&](double x0, double x1) {
    x0 = std::max(x0, s0);
    x1 = std::min(x1, s1);
    if (x0 <= x1) {
      p0 = std::min(p0, x0);
      p1 = std::max(p1, x1);
    }
  };
  if (std::abs(A) < 1e-12) {  // the ray runs parallel to a generator: f is linear
    if (std::abs(B) < 1e-300) {
      if (C <= 0) addPiece(-kInf, kInf);
    } else {
      const double root = -C / (2 * B);
      if (B > 0) addPiece(-kInf, root);
      else addPiece(root, kInf);
    }
  } else {
    const double disc = B * B - A * C;
    if (A > 0) {
      if (disc >= 0) {
        const double s = std::sqrt(disc), inv = 1.0 / A;
        addPiece((-B - s) * inv, (-B + s) * inv);
      }
    } else if (disc < 0) {
      addPiece(-kInf, kInf);
    } else {
      // Steeper than the cone: the line crosses both nappes; only one lies in the slab.
      const double s = std::sqrt(disc);
      const double r0 = std::min((-B - s) / A, (-B + s) / A), r1 = std::max((-B - s) / A, (-B + s) / A);
      addPiece(-kInf, r0);
      addPiece(r1, kInf);
    }
  }
  if (p0 <= p1 && std::isfinite(p0) && std::isfinite(p1)) {
    lo = std::min(lo, p0);
    hi = std::max(hi, p1);
    return p0 > s0 && p1 < s1;
  }
  return false;
}

// Sphere test from precomputed origin terms: w = origin - centre, w2 = |w|^2.
inline void sphereIntervalFrom(const glm::dvec3& w, double w2, const glm::dvec3& d, double r, double& lo, double& hi) {
  const double b = glm::dot(w, d);
  const double disc = r * r - (w2 - b * b);
  if (disc < 0) return;
  const double s = std::sqrt(disc);
  lo = std::min(lo, -b - s);
  hi = std::max(hi, -b + s);
}

}  // namespace

RoundCone::FromOrigin RoundCone::prepare(const glm::dvec3& o) const {
  FromOrigin f;
  f.wa = o - a;
  f.wb = o - b;
  f.wc = o - boundCentre;
  f.wa2 = glm::dot(f.wa, f.wa);
  f.wb2 = glm::dot(f.wb, f.wb);
  f.wc2 = glm::dot(f.wc, f.wc);
  f.hw = glm::dot(f.wa, u);
  f.wp = f.wa - f.hw * u;
  f.q0 = R0 + k * (f.hw - h0);
  f.C = glm::dot(f.wp, f.wp) - f.q0 * f.q0;
  return f;
}

bool RoundCone::intersect(const FromOrigin& f, const glm::dvec3& d, double& tIn, double& tOut) const {
  double lo = kInf, hi = -kInf;
  if (sphereOnly) {
    if (sphereIsB) sphereIntervalFrom(f.wb, f.wb2, d, rb, lo, hi);
    else sphereIntervalFrom(f.wa, f.wa2, d, ra, lo, hi);
  } else {
    const double bc = glm::dot(f.wc, d);
    if (f.wc2 - bc * bc > boundRadius * boundRadius) return false;
    const double hd = glm::dot(d, u);
    double s0 = -kInf, s1 = kInf;
    bool inSlab = true;
    if (std::abs(hd) > 1e-15) {
      const double inv = 1.0 / hd;
      s0 = (h0 - f.hw) * inv;
      s1 = (h1 - f.hw) * inv;
      if (s0 > s1) std::swap(s0, s1);
    } else {
      inSlab = f.hw >= h0 && f.hw <= h1;
    }
    bool whole = false;
    if (inSlab) {
      // As in the general test; |d across the axis|^2 = 1 - hd^2 and wp is across the axis.
      const double q1 = k * hd;
      whole = frustumPiece(std::max(0.0, 1.0 - hd * hd) - q1 * q1, glm::dot(f.wp, d) - f.q0 * q1, f.C, s0, s1, lo, hi);
    }
    if (!whole) {
      sphereIntervalFrom(f.wa, f.wa2, d, ra, lo, hi);
      sphereIntervalFrom(f.wb, f.wb2, d, rb, lo, hi);
    }
  }
  if (!(lo < hi)) return false;
  tIn = lo;
  tOut = hi;
  return true;
}

RoundCone RoundCone::make(const glm::dvec3& a, double ra, const glm::dvec3& b, double rb) {
  RoundCone c;
  c.a = a;
  c.b = b;
  c.ra = ra;
  c.rb = rb;
  const double L = glm::length(b - a);
  c.length = L;
  if (L <= std::abs(ra - rb) || L <= 1e-12 * std::max(ra, rb)) {
    c.sphereOnly = true;
    c.sphereIsB = rb > ra;
    c.boundCentre = c.sphereIsB ? b : a;
    c.boundRadius = std::max(ra, rb);
    return c;
  }
  c.u = (b - a) / L;
  // The touching cone's generator makes angle phi with the axis: sin(phi) = (ra - rb) / L.
  const double sinPhi = (ra - rb) / L, cosPhi = std::sqrt(std::max(0.0, 1.0 - sinPhi * sinPhi));
  c.h0 = ra * sinPhi;
  c.h1 = L + rb * sinPhi;
  c.R0 = ra * cosPhi;
  c.k = (rb * cosPhi - c.R0) / (c.h1 - c.h0);
  c.boundCentre = 0.5 * (a + b);
  c.boundRadius = 0.5 * L + std::max(ra, rb);
  return c;
}

bool RoundCone::intersect(const glm::dvec3& o, const glm::dvec3& d, double& tIn, double& tOut) const {
  double lo = kInf, hi = -kInf;
  if (sphereOnly) {
    sphereInterval(o, d, sphereIsB ? b : a, sphereIsB ? rb : ra, lo, hi);
  } else {
    // Quick rejection by the bounding sphere.
    {
      const glm::dvec3 w = o - boundCentre;
      const glm::dvec3 perp = w - glm::dot(w, d) * d;
      if (glm::dot(perp, perp) > boundRadius * boundRadius) return false;
    }
    sphereInterval(o, d, a, ra, lo, hi);
    sphereInterval(o, d, b, rb, lo, hi);
    // Frustum: points with axial h in [h0, h1] and distance to the axis <= R0 + k (h - h0).
    const glm::dvec3 w = o - a;
    const double hw = glm::dot(w, u), hd = glm::dot(d, u);
    double s0 = -kInf, s1 = kInf;  // the slab h0 <= h <= h1 along the ray
    bool inSlab = true;
    if (std::abs(hd) > 1e-15) {
      s0 = (h0 - hw) / hd;
      s1 = (h1 - hw) / hd;
      if (s0 > s1) std::swap(s0, s1);
    } else {
      inSlab = hw >= h0 && hw <= h1;
    }
    if (inSlab) {
      const glm::dvec3 wp = w - hw * u, dp = d - hd * u;  // components across the axis
      const double q0 = R0 + k * (hw - h0), q1 = k * hd;  // radius along the ray: q0 + q1 t
      // f(t) = |wp + t dp|^2 - (q0 + q1 t)^2 = A t^2 + 2 B t + C <= 0 inside the cone.
      frustumPiece(glm::dot(dp, dp) - q1 * q1, glm::dot(wp, dp) - q0 * q1, glm::dot(wp, wp) - q0 * q0, s0, s1, lo, hi);
    }
  }
  if (!(lo < hi)) return false;
  tIn = lo;
  tOut = hi;
  return true;
}

bool RoundCone::contains(const glm::dvec3& p, double tolerance) const {
  // min over s of |p - lerp(a, b, s)| - lerp(ra, rb, s) is convex in s: ternary search.
  double lo = 0, hi = 1;
  const auto excess = [&](double s) { return glm::length(p - (a + s * (b - a))) - (ra + s * (rb - ra)); };
  for (int i = 0; i < 100; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (excess(m1) < excess(m2)) hi = m2;
    else lo = m1;
  }
  return std::min({excess(0.5 * (lo + hi)), excess(0), excess(1)}) <= tolerance;
}

}  // namespace tc
