#pragma once
// The solid between two consecutive centreline points: the convex hull of the spheres
// (a, ra) and (b, rb), a "round cone". A vessel's solid is the union of its round cones; a
// vessel of one point is one sphere. The hull is convex, so a ray meets it in one interval.
//
// The hull is the union of three convex pieces: both spheres and the frustum of the cone that
// touches both. Their union is convex, so the ray's interval through the hull is [smallest
// entry, largest exit] over the pieces it meets. Everything is exact (double precision).
#include <glm/glm.hpp>

namespace tc {

struct RoundCone {
  glm::dvec3 a{0.0}, b{0.0};
  double ra = 0, rb = 0;
  // Frustum: axis u from a, length L; axial range [h0, h1] from a; radius R0 + k (h - h0).
  glm::dvec3 u{0, 0, 1};
  double length = 0, h0 = 0, h1 = 0, R0 = 0, k = 0;
  bool sphereOnly = false;  // one sphere holds the other (or a == b): the hull is sphere a or b
  bool sphereIsB = false;
  // A sphere holding the whole hull, for quick rejection.
  glm::dvec3 boundCentre{0.0};
  double boundRadius = 0;

  static RoundCone make(const glm::dvec3& a, double ra, const glm::dvec3& b, double rb);

  // The ray o + t d (d unit length) against the solid; [tIn, tOut] with tIn < tOut if it hits.
  bool intersect(const glm::dvec3& o, const glm::dvec3& d, double& tIn, double& tOut) const;

  // The same test for many rays from one origin (a perspective eye): what depends on the
  // origin only is computed once, per frame.
  struct FromOrigin {
    glm::dvec3 wa, wb, wc, wp;  // origin - a, origin - b, origin - bound centre, wa across the axis
    double wa2, wb2, wc2;       // their squared lengths
    double hw, q0, C;           // frustum terms of the origin (see intersect)
  };
  FromOrigin prepare(const glm::dvec3& origin) const;
  bool intersect(const FromOrigin& f, const glm::dvec3& d, double& tIn, double& tOut) const;

  // Whether point p lies inside (a slow, independent test used by the tests): the hull of two
  // spheres is the union of the spheres interpolated between them.
  bool contains(const glm::dvec3& p, double tolerance = 0) const;
};

}  // namespace tc
