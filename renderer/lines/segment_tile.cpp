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
  const float len2 = glm::dot(d, d), len = std::sqrt(len2);
  r.invLen2 = len2 > 0 ? 1.0f / len2 : 0.0f;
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

TC_AVX std::uint64_t SegmentTile::drawX8(const ScreenSegment& s, std::uint32_t id, const Rows& rows) {
  const glm::vec2 d = s.b - s.a;
  const __m256 iota = _mm256_setr_ps(0, 1, 2, 3, 4, 5, 6, 7), zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
  const __m256 ax = _mm256_set1_ps(s.a.x), ay = _mm256_set1_ps(s.a.y), dx = _mm256_set1_ps(d.x), dy = _mm256_set1_ps(d.y);
  const __m256 inv = _mm256_set1_ps(rows.invLen2), half2 = _mm256_set1_ps(half2_), za = _mm256_set1_ps(s.za), zb = _mm256_set1_ps(s.zb);
  const __m256 zazb = _mm256_set1_ps(s.za * s.zb), dz = _mm256_set1_ps(s.zb - s.za), ids = _mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(id)));
  std::uint64_t won = 0;
  for (int y = rows.y0, lo, hi; y <= rows.y1; ++y) {
    if (!rows.span(s, y, lo, hi)) continue;
    const __m256 ry = _mm256_set1_ps(static_cast<float>(y) + 0.5f - s.a.y), cy = _mm256_set1_ps(static_cast<float>(y) + 0.5f);
    for (int x = lo; x <= hi; x += 8) {
    const __m256 cx = _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(static_cast<float>(x)), iota), _mm256_set1_ps(0.5f));
    const __m256 t = _mm256_add_ps(_mm256_mul_ps(_mm256_sub_ps(cx, ax), dx), _mm256_mul_ps(ry, dy));
    const __m256 u = _mm256_min_ps(one, _mm256_max_ps(zero, _mm256_mul_ps(t, inv)));  // std::clamp's choices
    const __m256 ox = _mm256_sub_ps(cx, _mm256_add_ps(ax, _mm256_mul_ps(u, dx))), oy = _mm256_sub_ps(cy, _mm256_add_ps(ay, _mm256_mul_ps(u, dy)));
    const __m256 inBand = _mm256_cmp_ps(_mm256_add_ps(_mm256_mul_ps(ox, ox), _mm256_mul_ps(oy, oy)), half2, _CMP_NGT_UQ);
    const __m256 z = parallel_ ? _mm256_add_ps(za, _mm256_mul_ps(u, dz))
                               : _mm256_div_ps(zazb, _mm256_add_ps(_mm256_mul_ps(_mm256_sub_ps(one, u), zb), _mm256_mul_ps(u, za)));
    const __m256 inRow = _mm256_cmp_ps(iota, _mm256_set1_ps(static_cast<float>(hi - x)), _CMP_LE_OQ);
    const std::size_t i = at(x, y);
    const __m256 old = _mm256_loadu_ps(&z_[i]);
    const __m256 win = _mm256_and_ps(_mm256_and_ps(inBand, inRow), _mm256_cmp_ps(z, old, _CMP_LT_OQ));
    const int bits = _mm256_movemask_ps(win);
    if (!bits) continue;
    _mm256_storeu_ps(&z_[i], _mm256_blendv_ps(old, z, win));
    _mm256_storeu_ps(&u_[i], _mm256_blendv_ps(_mm256_loadu_ps(&u_[i]), u, win));
    float* idAt = reinterpret_cast<float*>(&id_[i]);  // the ids move as bits through float lanes
    _mm256_storeu_ps(idAt, _mm256_blendv_ps(_mm256_loadu_ps(idAt), ids, win));
    won += static_cast<std::uint64_t>(__builtin_popcount(static_cast<unsigned>(bits)));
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
