#include "renderer/cast/mip_kernels.h"

#include <immintrin.h>

#include <algorithm>

namespace tc {

#define TC_AVX2 __attribute__((target("avx2")))

namespace {
// The two voxels of a 32-bit load as floats.
TC_AVX2 inline __m256 low(__m256i g, __m256i low16) { return _mm256_cvtepi32_ps(_mm256_and_si256(g, low16)); }
TC_AVX2 inline __m256 high(__m256i g) { return _mm256_cvtepi32_ps(_mm256_srli_epi32(g, 16)); }
// a + f (b - a), the scalar path's form.
TC_AVX2 inline __m256 lerp(__m256 a, __m256 b, __m256 f) { return _mm256_add_ps(a, _mm256_mul_ps(f, _mm256_sub_ps(b, a))); }

// Trilinear samples at eight index positions within the voxel centres (the fast path's float
// arithmetic; cells clamped, so that positions a rounding past the last centre stay in bounds).
TC_AVX2 inline __m256 trilinear8(const VolumeSampler& s, __m256 px, __m256 py, __m256 pz) {
  const std::int64_t* n = s.dims();
  const int sy = static_cast<int>(n[0]), sz = static_cast<int>(n[0] * n[1]);
  const int* base = reinterpret_cast<const int*>(s.voxels());
  const __m256i zero = _mm256_setzero_si256();
  const __m256i x0 = _mm256_min_epi32(_mm256_max_epi32(_mm256_cvttps_epi32(px), zero), _mm256_set1_epi32(static_cast<int>(n[0] - 2)));
  const __m256i y0 = _mm256_min_epi32(_mm256_max_epi32(_mm256_cvttps_epi32(py), zero), _mm256_set1_epi32(static_cast<int>(n[1] - 2)));
  const __m256i z0 = _mm256_min_epi32(_mm256_max_epi32(_mm256_cvttps_epi32(pz), zero), _mm256_set1_epi32(static_cast<int>(n[2] - 2)));
  const __m256 fx = _mm256_sub_ps(px, _mm256_cvtepi32_ps(x0)), fy = _mm256_sub_ps(py, _mm256_cvtepi32_ps(y0)),
               fz = _mm256_sub_ps(pz, _mm256_cvtepi32_ps(z0));
  const __m256i offY = _mm256_set1_epi32(sy), offZ = _mm256_set1_epi32(sz);
  const __m256i idx = _mm256_add_epi32(_mm256_add_epi32(x0, _mm256_mullo_epi32(y0, offY)), _mm256_mullo_epi32(z0, offZ));
  // Each 32-bit load holds a voxel and its +x neighbour (scale 2: uint16 addressing).
  const __m256i g00 = _mm256_i32gather_epi32(base, idx, 2), g10 = _mm256_i32gather_epi32(base, _mm256_add_epi32(idx, offY), 2),
                g01 = _mm256_i32gather_epi32(base, _mm256_add_epi32(idx, offZ), 2),
                g11 = _mm256_i32gather_epi32(base, _mm256_add_epi32(idx, _mm256_set1_epi32(sy + sz)), 2);
  const __m256i low16 = _mm256_set1_epi32(0xFFFF);
  const __m256 c000 = low(g00, low16), c100 = high(g00), c010 = low(g10, low16), c110 = high(g10);
  const __m256 c001 = low(g01, low16), c101 = high(g01), c011 = low(g11, low16), c111 = high(g11);
  const __m256 c00 = lerp(c000, c100, fx), c10 = lerp(c010, c110, fx), c01 = lerp(c001, c101, fx), c11 = lerp(c011, c111, fx);
  const __m256 c0 = lerp(c00, c10, fy), c1 = lerp(c01, c11, fy);
  return lerp(c0, c1, fz);
}

}  // namespace

TC_AVX2 void mipOfFastSpanWide(const VolumeSampler& s, const SampleRun& run, float& best, int& bestK) {
  const __m256 p0x = _mm256_set1_ps(run.p0f.x), p0y = _mm256_set1_ps(run.p0f.y), p0z = _mm256_set1_ps(run.p0f.z);
  const __m256 dpx = _mm256_set1_ps(run.dpf.x), dpy = _mm256_set1_ps(run.dpf.y), dpz = _mm256_set1_ps(run.dpf.z);
  const __m256 lane = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7);
  const int count = run.fastEnd - run.fastBegin;
  for (int j = 0; j < count; j += 8) {
    // p = p0 + j dp, as the scalar path forms it (float(j) * dp, then the add). Lanes past the
    // span's end are computed on clamped cells and ignored.
    const __m256 jf = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(j)), lane);
    alignas(32) float v[8];
    _mm256_store_ps(v, trilinear8(s, _mm256_add_ps(p0x, _mm256_mul_ps(jf, dpx)), _mm256_add_ps(p0y, _mm256_mul_ps(jf, dpy)),
                                  _mm256_add_ps(p0z, _mm256_mul_ps(jf, dpz))));
    const int lanes = std::min(8, count - j);
    for (int l = 0; l < lanes; ++l)
      if (v[l] > best) {
        best = v[l];
        bestK = run.fastBegin + j + l;
      }
  }
}

TC_AVX2 void fastSamples8(const VolumeSampler& s, const SampleRun& run, int k, float* out) {
  // m = min(k + lane, fastEnd - 1) - fastBegin; p = p0f + float(m) dpf, as fastPosition forms it.
  const __m256i m = _mm256_sub_epi32(_mm256_min_epi32(_mm256_add_epi32(_mm256_set1_epi32(k), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)),
                                                      _mm256_set1_epi32(run.fastEnd - 1)),
                                     _mm256_set1_epi32(run.fastBegin));
  const __m256 mf = _mm256_cvtepi32_ps(m);
  const __m256 px = _mm256_add_ps(_mm256_set1_ps(run.p0f.x), _mm256_mul_ps(mf, _mm256_set1_ps(run.dpf.x)));
  const __m256 py = _mm256_add_ps(_mm256_set1_ps(run.p0f.y), _mm256_mul_ps(mf, _mm256_set1_ps(run.dpf.y)));
  const __m256 pz = _mm256_add_ps(_mm256_set1_ps(run.p0f.z), _mm256_mul_ps(mf, _mm256_set1_ps(run.dpf.z)));
  _mm256_storeu_ps(out, trilinear8(s, px, py, pz));
}

namespace {
// The lanes whose bit is set in `bits`, as a float mask.
TC_AVX2 inline __m256 laneMask(int bits) {
  const __m256i lane = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  return _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(bits), lane), lane));
}
}  // namespace

TC_AVX2 bool refinePeakWide(const VolumeSampler& s, const IndexRay& r, double lo, double hi, double step, MipSample& m) {
  const std::int64_t* n = s.dims();
  if (n[0] < 2 || n[1] < 2 || n[2] < 2) return false;
  // t = m.t + offset step and p = origin + t direction, in double as the scalar path forms
  // them, four offsets at a time; the float positions, and which lanes are valid and inside.
  int validBits = 0, insideBits = 0;
  __m128 f[3][2];
  for (int h = 0; h < 2; ++h) {
    const __m256d t = _mm256_add_pd(_mm256_set1_pd(m.t), _mm256_mul_pd(_mm256_loadu_pd(kRefineOffsets + 4 * h), _mm256_set1_pd(step)));
    const __m256d valid = _mm256_and_pd(_mm256_cmp_pd(t, _mm256_set1_pd(lo), _CMP_GE_OQ), _mm256_cmp_pd(t, _mm256_set1_pd(hi), _CMP_LT_OQ));
    __m256d inside = valid;
    for (int a = 0; a < 3; ++a) {
      const __m256d p = _mm256_add_pd(_mm256_set1_pd(r.origin[a]), _mm256_mul_pd(t, _mm256_set1_pd(r.direction[a])));
      inside = _mm256_and_pd(inside, _mm256_and_pd(_mm256_cmp_pd(p, _mm256_setzero_pd(), _CMP_GE_OQ),
                                                   _mm256_cmp_pd(p, _mm256_set1_pd(static_cast<double>(n[a] - 1)), _CMP_LE_OQ)));
      f[a][h] = _mm256_cvtpd_ps(_mm256_and_pd(p, valid));  // invalid lanes sample at 0
    }
    validBits |= _mm256_movemask_pd(valid) << (4 * h);
    insideBits |= _mm256_movemask_pd(inside) << (4 * h);
  }
  // A valid sample outside the voxel centres needs the clamped scalar sample: the caller's path.
  if (validBits & ~insideBits) return false;
  m.samples += static_cast<std::uint64_t>(__builtin_popcount(static_cast<unsigned>(validBits)));
  const __m256 px = _mm256_set_m128(f[0][1], f[0][0]), py = _mm256_set_m128(f[1][1], f[1][0]), pz = _mm256_set_m128(f[2][1], f[2][0]);
  const __m256 v = _mm256_blendv_ps(_mm256_set1_ps(-std::numeric_limits<float>::infinity()), trilinear8(s, px, py, pz), laneMask(validBits));
  // The first strict maximum in offset order: the largest value at its first lane.
  __m256 top = _mm256_max_ps(v, _mm256_permute_ps(v, 0b10110001));
  top = _mm256_max_ps(top, _mm256_permute_ps(top, 0b01001110));
  top = _mm256_max_ps(top, _mm256_permute2f128_ps(top, top, 1));
  const float best = _mm256_cvtss_f32(top);
  if (!(best > m.value)) return true;
  const int first = __builtin_ctz(static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(v, top, _CMP_EQ_OQ))));
  m.value = best;
  m.t = m.t + kRefineOffsets[first] * step;
  return true;
}

TC_AVX2 void trilinearFast8(const VolumeSampler& s, const float* px, const float* py, const float* pz, float* out) {
  _mm256_storeu_ps(out, trilinear8(s, _mm256_loadu_ps(px), _mm256_loadu_ps(py), _mm256_loadu_ps(pz)));
}

}  // namespace tc
