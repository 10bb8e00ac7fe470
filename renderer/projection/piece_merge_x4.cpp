#include "renderer/projection/piece_merge_x4.h"

#include <immintrin.h>

namespace tc {

namespace {

#define TC_AVX __attribute__((target("avx")))

using V = __m256d;

TC_AVX inline V less(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
// std::max(a, b) is (a < b) ? b : a: the same choice, so that equal operands pick the same bits.
TC_AVX inline V maxOf(V a, V b) { return _mm256_blendv_pd(a, b, less(a, b)); }
TC_AVX inline unsigned bits(V m) { return static_cast<unsigned>(_mm256_movemask_pd(m)); }
// One 32-bit lane per bit of `mask`, all ones where set.
TC_AVX inline __m128i laneMask32(unsigned mask) {
  const __m128i bit = _mm_setr_epi32(1, 2, 4, 8);
  return _mm_cmpeq_epi32(_mm_and_si128(_mm_set1_epi32(static_cast<int>(mask)), bit), bit);
}
// One 64-bit lane per bit of `mask`, all ones where set.
TC_AVX inline V laneMask64(unsigned mask) {
  const __m128i m = laneMask32(mask);
  return _mm256_castps_pd(_mm256_set_m128(_mm_castsi128_ps(_mm_unpackhi_epi32(m, m)), _mm_castsi128_ps(_mm_unpacklo_epi32(m, m))));
}
TC_AVX inline void blend32(void* at, __m128i value, unsigned mask) {
  const __m128 old = _mm_loadu_ps(static_cast<const float*>(at));
  _mm_storeu_ps(static_cast<float*>(at), _mm_blendv_ps(old, _mm_castsi128_ps(value), _mm_castsi128_ps(laneMask32(mask))));
}

}  // namespace

TC_AVX MergeResult4 mergeSolidHits4(const double* t0, const double* t1, unsigned met, const double* tNear, unsigned lanes, std::int32_t vessel,
                                    std::uint32_t primitive, const OpenPieces4& open) {
  const V near = _mm256_loadu_pd(tNear), hOut = _mm256_loadu_pd(t1);
  const V t0v = _mm256_loadu_pd(t0);
  const V hIn = _mm256_blendv_pd(t0v, near, less(t0v, near));  // std::max(t0, tNear)
  const unsigned solid = met & lanes & bits(less(near, hOut));
  if (!solid) return {0u, 0u};
  const V in = _mm256_loadu_pd(open.in), out = _mm256_loadu_pd(open.out);
  const V openVessel = _mm256_cvtepi32_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(open.vessel)));
  const V same = _mm256_cmp_pd(openVessel, _mm256_set1_pd(static_cast<double>(vessel)), _CMP_EQ_OQ);
  const V overlaps = _mm256_and_pd(_mm256_cmp_pd(hIn, out, _CMP_LE_OQ), _mm256_cmp_pd(hOut, in, _CMP_GE_OQ));
  const V tie = _mm256_cmp_pd(hIn, in, _CMP_EQ_OQ);
  const unsigned merged = solid & bits(_mm256_andnot_pd(tie, _mm256_and_pd(same, overlaps)));
  if (!merged) return {solid, 0u};
  const unsigned earlier = merged & bits(less(hIn, in));
  _mm256_storeu_pd(open.in, _mm256_blendv_pd(in, hIn, laneMask64(earlier)));
  _mm256_storeu_pd(open.out, _mm256_blendv_pd(out, maxOf(out, hOut), laneMask64(merged)));
  blend32(open.point, _mm_set1_epi32(-1), earlier);
  blend32(open.entry, _mm_set1_epi32(static_cast<int>(primitive)), earlier);
  return {solid, merged};
}

}  // namespace tc
