#include "renderer/lines/segment_tile.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace tc {

namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();


// The view depth at screen parameter u of s: 1 / depth is linear in u under perspective.
inline float depthAt(const ScreenSegment& s, float u, bool parallel) {
  if (parallel) return s.za + u * (s.zb - s.za);
  const float den = (1 - u) * s.zb + u * s.za;
  return s.za * s.zb / den;
}

}  // namespace

bool SegmentTile::haveEightWide() {
  static const bool have = __builtin_cpu_supports("avx") && !std::getenv("TC_SCALAR");  // TC_SCALAR: the scalar path, for comparisons
  return have;
}

void SegmentTile::begin(const Tile& tile) {
  tile_ = tile;
  stride_ = (tile.x1 - tile.x0 + 7) / 8 * 8 + 8;
  const std::size_t n = static_cast<std::size_t>(stride_) * static_cast<std::size_t>(tile.y1 - tile.y0);
  if (z_.size() < n) z_.resize(n), u_.resize(n), id_.resize(n);
  std::fill_n(z_.begin(), n, kFar);
}

SegmentTile::Rows SegmentTile::rowsOf(const ScreenSegment& s) const {
  Rows r;
  const PixelBox box = pixelBox(s, half_, tile_.x1, tile_.y1);  // clamped to the tile's far edges, then to its near ones
  r.x0 = std::max(box.x0, tile_.x0), r.x1 = box.x1, r.y0 = std::max(box.y0, tile_.y0), r.y1 = box.y1;
  const glm::vec2 d = s.b - s.a;
  const float len2 = glm::dot(d, d);
  r.invLen2 = len2 > 0 ? 1.0f / len2 : 0.0f;
  if (r.x1 - r.x0 < 8) return r;  // a row of the box is one eight-wide step: no narrower span to find
  const float len = std::sqrt(len2);
  r.whole = !(std::abs(d.y) > 1e-3f * len);  // along the row (or a dot): every pixel of the box
  if (!r.whole) r.slope = d.x / d.y, r.reach = half_ * len / std::abs(d.y) + 0.5f;
  return r;
}

bool SegmentTile::Rows::span(const ScreenSegment& s, int y, int& lo, int& hi) const {
  lo = x0, hi = x1;
  if (whole) return true;
  // Centres (px, cy) within half of the line: px within reach of the line's crossing of the row
  // (less 0.5 from centre to index). `reach` holds half a pixel to spare, far more than float
  // rounding here; truncation is floor for x >= 0, and lo and hi are clamped to the box (x0 >= 0).
  const float mid = std::clamp(s.a.x + slope * (static_cast<float>(y) + 0.5f - s.a.y), -1e6f, 1e6f) - 0.5f;
  lo = std::max(x0, static_cast<int>(mid - reach));
  hi = std::min(x1, static_cast<int>(mid + reach));
  return lo <= hi;
}

std::uint64_t SegmentTile::draw(const ScreenSegment& s, std::uint32_t id) {
  const Rows rows = rowsOf(s);
  if (rows.x0 > rows.x1 || rows.y0 > rows.y1) return 0;
  return eightWide_ ? drawX8(s, id, rows) : drawScalar(s, id, rows);
}

// The reference for the eight-wide kernel: the same operations in the same order.
std::uint64_t SegmentTile::drawScalar(const ScreenSegment& s, std::uint32_t id, const Rows& rows) {
  const glm::vec2 d = s.b - s.a;
  std::uint64_t won = 0;
  for (int y = rows.y0, lo, hi; y <= rows.y1; ++y) {
    if (!rows.span(s, y, lo, hi)) continue;
    const float cy = static_cast<float>(y) + 0.5f;
    for (int x = lo; x <= hi; ++x) {
      const glm::vec2 c(static_cast<float>(x) + 0.5f, cy);
      const float u = std::clamp(glm::dot(c - s.a, d) * rows.invLen2, 0.0f, 1.0f);
      const glm::vec2 off = c - (s.a + u * d);
      if (glm::dot(off, off) > half2_) continue;
      const float z = depthAt(s, u, parallel_);
      const std::size_t i = at(x, y);
      if (!(z < z_[i])) continue;
      z_[i] = z, u_[i] = u, id_[i] = id;
      ++won;
    }
  }
  return won;
}

#define TC_AVX __attribute__((target("avx")))

namespace {

// A segment's constants in eight lanes, and the test of eight pixel centres against it: the
// scalar kernel's operations, lane by lane.
struct SegmentX8 {
  __m256 ax, ay, dx, dy, inv, half2, za, zb, zazb, dz, ids;
  bool parallel;

  TC_AVX SegmentX8(const ScreenSegment& s, float invLen2, float half2, bool par, std::uint32_t id)
      : ax(_mm256_set1_ps(s.a.x)), ay(_mm256_set1_ps(s.a.y)), dx(_mm256_set1_ps(s.b.x - s.a.x)), dy(_mm256_set1_ps(s.b.y - s.a.y)),
        inv(_mm256_set1_ps(invLen2)), half2(_mm256_set1_ps(half2)), za(_mm256_set1_ps(s.za)), zb(_mm256_set1_ps(s.zb)),
        zazb(_mm256_set1_ps(s.za * s.zb)), dz(_mm256_set1_ps(s.zb - s.za)), ids(_mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(id)))),
        parallel(par) {}

  // The screen parameter u and view depth z at centres (cx, cy), and which lie within the band.
  TC_AVX __m256 test(__m256 cx, __m256 cy, __m256& u, __m256& z) const {
    const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
    const __m256 t = _mm256_add_ps(_mm256_mul_ps(_mm256_sub_ps(cx, ax), dx), _mm256_mul_ps(_mm256_sub_ps(cy, ay), dy));
    u = _mm256_min_ps(one, _mm256_max_ps(zero, _mm256_mul_ps(t, inv)));  // std::clamp's choices
    const __m256 ox = _mm256_sub_ps(cx, _mm256_add_ps(ax, _mm256_mul_ps(u, dx))), oy = _mm256_sub_ps(cy, _mm256_add_ps(ay, _mm256_mul_ps(u, dy)));
    z = parallel ? _mm256_add_ps(za, _mm256_mul_ps(u, dz))
                 : _mm256_div_ps(zazb, _mm256_add_ps(_mm256_mul_ps(_mm256_sub_ps(one, u), zb), _mm256_mul_ps(u, za)));
    return _mm256_cmp_ps(_mm256_add_ps(_mm256_mul_ps(ox, ox), _mm256_mul_ps(oy, oy)), half2, _CMP_NGT_UQ);
  }
};

}  // namespace

// Eight pixels at once: a row's span in steps of eight, or, where the box is at most four
// pixels wide, two rows in one step (lanes 0-3 row y, 4-7 row y + 1).
TC_AVX std::uint64_t SegmentTile::drawX8(const ScreenSegment& s, std::uint32_t id, const Rows& rows) {
  const SegmentX8 seg(s, rows.invLen2, half2_, parallel_, id);
  std::uint64_t won = 0;
  // The lanes' pixels at z_[i0 ...] (lanes 0-3) and z_[i1 ...] (lanes 4-7), i1 = i0 + 4 for one row.
  const auto step = [&](__m256 cx, __m256 cy, __m256 inRow, std::size_t i0, std::size_t i1) TC_AVX {
    __m256 u, z;
    const __m256 inBand = seg.test(cx, cy, u, z);
    const __m256 old = _mm256_loadu2_m128(&z_[i1], &z_[i0]);
    const __m256 win = _mm256_and_ps(_mm256_and_ps(inBand, inRow), _mm256_cmp_ps(z, old, _CMP_LT_OQ));
    const int bits = _mm256_movemask_ps(win);
    if (!bits) return;
    _mm256_storeu2_m128(&z_[i1], &z_[i0], _mm256_blendv_ps(old, z, win));
    _mm256_storeu2_m128(&u_[i1], &u_[i0], _mm256_blendv_ps(_mm256_loadu2_m128(&u_[i1], &u_[i0]), u, win));
    float* idAt0 = reinterpret_cast<float*>(&id_[i0]);  // the ids move as bits through float lanes
    float* idAt1 = reinterpret_cast<float*>(&id_[i1]);
    _mm256_storeu2_m128(idAt1, idAt0, _mm256_blendv_ps(_mm256_loadu2_m128(idAt1, idAt0), seg.ids, win));
    won += static_cast<std::uint64_t>(__builtin_popcount(static_cast<unsigned>(bits)));
  };
  const __m256 iota = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7), half = _mm256_set1_ps(0.5f);
  int y = rows.y0;
  if (rows.whole && rows.x1 - rows.x0 < 4) {
    const __m256 iota4 = _mm256_setr_ps(0, 1, 2, 3, 0, 1, 2, 3), rowOf = _mm256_setr_ps(0, 0, 0, 0, 1, 1, 1, 1);
    const __m256 cx = _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(static_cast<float>(rows.x0)), iota4), half);
    const __m256 inRow = _mm256_cmp_ps(iota4, _mm256_set1_ps(static_cast<float>(rows.x1 - rows.x0)), _CMP_LE_OQ);
    for (; y < rows.y1; y += 2) {
      const __m256 cy = _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(static_cast<float>(y)), rowOf), half);
      step(cx, cy, inRow, at(rows.x0, y), at(rows.x0, y + 1));
    }
  }
  for (int lo, hi; y <= rows.y1; ++y) {
    if (!rows.span(s, y, lo, hi)) continue;
    const __m256 cy = _mm256_set1_ps(static_cast<float>(y) + 0.5f);
    for (int x = lo; x <= hi; x += 8) {
      const __m256 cx = _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(static_cast<float>(x)), iota), half);
      const std::size_t i = at(x, y);
      step(cx, cy, _mm256_cmp_ps(iota, _mm256_set1_ps(static_cast<float>(hi - x)), _CMP_LE_OQ), i, i + 4);
    }
  }
  return won;
}

void SegmentTile::resolve(const ScreenSegment* const* segments, const RayGenerator& rays, LineImage& out) const {
  for (int y = tile_.y0; y < tile_.y1; ++y)
    for (int x = tile_.x0; x < tile_.x1; ++x) {
      const std::size_t k = at(x, y);
      if (!(z_[k] < kFar)) continue;
      const ScreenSegment& s = *segments[id_[k]];
      const float u = u_[k];
      // u to the segment's own parameter, for the colour
      const float w = parallel_ ? u : u * s.za / ((1 - u) * s.zb + u * s.za);
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x);
      // View depth to distance along the pixel's ray: along a unit ray, view depth grows by the
      // cosine of its angle to the forward axis.
      out.depthMm[i] = parallel_ ? z_[k] : static_cast<float>(z_[k] / glm::dot(rays.ray(x, y).direction, rays.forward()));
      float ca[3], cb[3];
      colouring_.rgb(s.colourA, ca);
      colouring_.rgb(s.colourB, cb);
      for (int c = 0; c < 3; ++c) out.rgb[3 * i + static_cast<std::size_t>(c)] = ca[c] + w * (cb[c] - ca[c]);
    }
}

}  // namespace tc
