#include "renderer/projection/round_cone_x4.h"

#include <immintrin.h>

#include <cstdlib>
#include <limits>

namespace tc {

namespace {

#define TC_AVX __attribute__((target("avx")))

using V = __m256d;

TC_AVX inline V all(double x) { return _mm256_set1_pd(x); }
TC_AVX inline V less(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
// std::min(a, b) is (b < a) ? b : a and std::max(a, b) is (a < b) ? b : a: the same choices, so
// that equal or signed-zero operands pick the same bits.
TC_AVX inline V minOf(V a, V b) { return _mm256_blendv_pd(a, b, less(b, a)); }
TC_AVX inline V maxOf(V a, V b) { return _mm256_blendv_pd(a, b, less(a, b)); }
// glm::dot of a uniform vector with the lanes' directions: (w.x d.x + w.y d.y) + w.z d.z.
TC_AVX inline V dot(const glm::dvec3& w, V x, V y, V z) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(all(w.x), x), _mm256_mul_pd(all(w.y), y)), _mm256_mul_pd(all(w.z), z));
}
TC_AVX inline V negate(V a) { return _mm256_xor_pd(a, all(-0.0)); }
TC_AVX inline V absOf(V a) { return _mm256_andnot_pd(all(-0.0), a); }

// sphereIntervalFrom of round_cone.cpp, on the lanes of `on`.
TC_AVX inline void sphere(const glm::dvec3& w, double w2, double r, V x, V y, V z, V on, V& lo, V& hi) {
  const V b = dot(w, x, y, z);
  const V disc = _mm256_sub_pd(all(r * r), _mm256_sub_pd(all(w2), _mm256_mul_pd(b, b)));
  const V use = _mm256_and_pd(on, _mm256_cmp_pd(disc, _mm256_setzero_pd(), _CMP_GE_OQ));
  const V s = _mm256_sqrt_pd(disc);
  const V nb = negate(b);
  lo = _mm256_blendv_pd(lo, minOf(lo, _mm256_sub_pd(nb, s)), use);
  hi = _mm256_blendv_pd(hi, maxOf(hi, _mm256_add_pd(nb, s)), use);
}

TC_AVX unsigned intersectAvx(const RoundCone& c, const RoundCone::FromOrigin& f, const double* dx, const double* dy, const double* dz,
                             double* tIn, double* tOut) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const V x = _mm256_loadu_pd(dx), y = _mm256_loadu_pd(dy), z = _mm256_loadu_pd(dz);
  // Quick rejection by the bounding sphere.
  const V bc = dot(f.wc, x, y, z);
  const V reject = _mm256_cmp_pd(_mm256_sub_pd(all(f.wc2), _mm256_mul_pd(bc, bc)), all(c.boundRadius * c.boundRadius), _CMP_GT_OQ);
  const unsigned alive = ~static_cast<unsigned>(_mm256_movemask_pd(reject)) & 0xFu;
  if (!alive) return 0;
  const V hd = dot(c.u, x, y, z);  // dot(d, u): the same products, the same sums
  const V inv = _mm256_div_pd(all(1.0), hd);
  V s0 = _mm256_mul_pd(all(c.h0 - f.hw), inv), s1 = _mm256_mul_pd(all(c.h1 - f.hw), inv);
  const V swap = _mm256_cmp_pd(s0, s1, _CMP_GT_OQ);
  const V t = s0;
  s0 = _mm256_blendv_pd(s0, s1, swap);
  s1 = _mm256_blendv_pd(s1, t, swap);
  const V q1 = _mm256_mul_pd(all(c.k), hd);
  const V A = _mm256_sub_pd(maxOf(_mm256_setzero_pd(), _mm256_sub_pd(all(1.0), _mm256_mul_pd(hd, hd))), _mm256_mul_pd(q1, q1));
  const V B = _mm256_sub_pd(dot(f.wp, x, y, z), _mm256_mul_pd(all(f.q0), q1));
  // The vector form covers the common case: a slab of finite extent along the ray (|hd| > 1e-15)
  // and a cone the ray crosses the ordinary way (A >= 1e-12, one interval).
  const V covered = _mm256_and_pd(_mm256_cmp_pd(absOf(hd), all(1e-15), _CMP_GT_OQ), _mm256_cmp_pd(A, all(1e-12), _CMP_GE_OQ));
  const V disc = _mm256_sub_pd(_mm256_mul_pd(B, B), _mm256_mul_pd(A, all(f.C)));
  const V sq = _mm256_sqrt_pd(disc), invA = _mm256_div_pd(all(1.0), A), nB = negate(B);
  const V x0 = maxOf(_mm256_mul_pd(_mm256_sub_pd(nB, sq), invA), s0);
  const V x1 = minOf(_mm256_mul_pd(_mm256_add_pd(nB, sq), invA), s1);
  const V finite = _mm256_and_pd(less(absOf(x0), all(kInf)), less(absOf(x1), all(kInf)));
  const V piece = _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(disc, _mm256_setzero_pd(), _CMP_GE_OQ), _mm256_cmp_pd(x0, x1, _CMP_LE_OQ)), finite);
  V lo = _mm256_blendv_pd(all(kInf), x0, piece), hi = _mm256_blendv_pd(all(-kInf), x1, piece);
  const V whole = _mm256_and_pd(piece, _mm256_and_pd(_mm256_cmp_pd(x0, s0, _CMP_GT_OQ), less(x1, s1)));
  // The spheres only where the frustum did not give the whole interval (square roots are the
  // costly part: skip them when no live lane needs them).
  if ((static_cast<unsigned>(_mm256_movemask_pd(whole)) & alive) != alive) {
    const V spheres = _mm256_andnot_pd(whole, _mm256_castsi256_pd(_mm256_set1_epi64x(-1)));
    sphere(f.wa, f.wa2, c.ra, x, y, z, spheres, lo, hi);
    sphere(f.wb, f.wb2, c.rb, x, y, z, spheres, lo, hi);
  }
  const unsigned met = static_cast<unsigned>(_mm256_movemask_pd(less(lo, hi)));
  const unsigned vector = static_cast<unsigned>(_mm256_movemask_pd(covered));
  _mm256_storeu_pd(tIn, lo);
  _mm256_storeu_pd(tOut, hi);
  unsigned result = met & vector & alive;
  for (unsigned lane = 0; lane < 4; ++lane) {
    if (!(alive >> lane & 1u) || (vector >> lane & 1u)) continue;
    if (c.intersect(f, glm::dvec3(dx[lane], dy[lane], dz[lane]), tIn[lane], tOut[lane])) result |= 1u << lane;
  }
  return result;
}

}  // namespace

bool haveWideConeTest() {
  static const bool have = __builtin_cpu_supports("avx") && !std::getenv("TC_SCALAR");  // TC_SCALAR: the scalar test, for comparisons
  return have;
}

unsigned intersect4(const RoundCone& c, const RoundCone::FromOrigin& f, const double* dx, const double* dy, const double* dz,
                    double* tIn, double* tOut) {
  if (haveWideConeTest()) return intersectAvx(c, f, dx, dy, dz, tIn, tOut);
  unsigned result = 0;
  for (unsigned lane = 0; lane < 4; ++lane)
    if (c.intersect(f, glm::dvec3(dx[lane], dy[lane], dz[lane]), tIn[lane], tOut[lane])) result |= 1u << lane;
  return result;
}

}  // namespace tc
