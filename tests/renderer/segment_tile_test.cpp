// Segments drawn into one tile: the eight-wide kernel makes the scalar one's choices to the bit,
// and both find every pixel a brute-force test of the whole tile finds (the rows' spans only
// skip pixels the band cannot reach): short and long segments, along rows and columns, dots,
// ends far off the tile, perspective and orthographic depths.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/lines/segment_tile.h"

namespace tc {
namespace {

ScreenSegment segmentOf(glm::vec2 a, glm::vec2 b, float za, float zb) { return {a, b, za, zb, 0.3f, 1.7f}; }

std::vector<ScreenSegment> randomSegments(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pos(-4, 44), len(0, 3), depth(20, 80), angle(0, 6.2831853f);
  std::vector<ScreenSegment> out;
  for (int k = 0; k < 3000; ++k) {
    const glm::vec2 a(pos(rng), pos(rng));
    const float l = k % 10 == 0 ? 60 * len(rng) : k % 10 == 1 ? 0.0f : len(rng), t = k % 7 == 0 ? 0.0f : k % 7 == 1 ? 1.5707963f : angle(rng);
    out.push_back(segmentOf(a, a + l * glm::vec2(std::cos(t), std::sin(t)), depth(rng), depth(rng)));
  }
  return out;
}

Camera camera(bool parallel) {
  Camera c;
  c.position = glm::dvec3(0, 0, -60);
  c.focalPoint = glm::dvec3(0.0);
  c.viewUp = glm::dvec3(0, 1, 0);
  c.viewAngleDeg = 20;
  c.parallel = parallel;
  c.parallelScale = 20;
  c.width = c.height = 48;
  return c;
}

LineImage drawn(const std::vector<ScreenSegment>& segments, float halfWidth, bool parallel, bool eightWide, const Tile& tile, std::uint64_t& won) {
  SegmentTile t;
  t.setStyle(halfWidth, parallel);
  t.setEightWide(eightWide);
  t.begin(tile);
  won = 0;
  std::vector<const ScreenSegment*> order;
  for (const ScreenSegment& s : segments) {
    won += t.draw(s, static_cast<std::uint32_t>(order.size()));
    order.push_back(&s);
  }
  LineImage img;
  img.reset(48, 48);
  t.resolve(order.data(), RayGenerator(camera(parallel)), img);
  return img;
}

// Every pixel of the tile tested against every segment, nearest first, ties to the first.
std::vector<float> bruteDepths(const std::vector<ScreenSegment>& segments, float halfWidth, bool parallel, const Tile& tile) {
  std::vector<float> z(48 * 48, std::numeric_limits<float>::infinity());
  for (const ScreenSegment& s : segments) {
    const float x0 = std::floor(std::min(s.a.x, s.b.x) - halfWidth), x1 = std::floor(std::max(s.a.x, s.b.x) + halfWidth);
    const float y0 = std::floor(std::min(s.a.y, s.b.y) - halfWidth), y1 = std::floor(std::max(s.a.y, s.b.y) + halfWidth);
    const float len2 = glm::dot(s.b - s.a, s.b - s.a), invLen2 = len2 > 0 ? 1.0f / len2 : 0.0f;
    for (int y = tile.y0; y < tile.y1; ++y)
      for (int x = tile.x0; x < tile.x1; ++x) {
        const float fx = static_cast<float>(x), fy = static_cast<float>(y);
        if (fx < x0 || fx > x1 || fy < y0 || fy > y1) continue;
        const glm::vec2 d = s.b - s.a, c(fx + 0.5f, fy + 0.5f);
        const float u = std::clamp(glm::dot(c - s.a, d) * invLen2, 0.0f, 1.0f);
        const glm::vec2 off = c - (s.a + u * d);
        if (glm::dot(off, off) > halfWidth * halfWidth) continue;
        const float depth = parallel ? s.za + u * (s.zb - s.za) : s.za * s.zb / ((1 - u) * s.zb + u * s.za);
        float& at = z[static_cast<std::size_t>(y * 48 + x)];
        if (depth < at) at = depth;
      }
  }
  return z;
}

TEST(SegmentTile, EightWideMatchesScalarAndTheBruteForceTest) {
  const bool avx = SegmentTile::haveEightWide();  // without it both runs take the scalar kernel
  const Tile tile{5, 3, 45, 42};  // a tile whose rows are no multiple of eight
  for (const float half : {0.5f, 1.0f, 2.5f})
    for (const bool parallel : {false, true}) {
      const auto segments = randomSegments(7 + static_cast<std::uint32_t>(10 * half));
      std::uint64_t wonWide = 0, wonScalar = 0;
      const LineImage wide = drawn(segments, half, parallel, true, tile, wonWide), scalar = drawn(segments, half, parallel, false, tile, wonScalar);
      EXPECT_EQ(wide.depthMm, scalar.depthMm) << half << (parallel ? " parallel" : " perspective") << (avx ? "" : " (no AVX)");
      EXPECT_EQ(wide.rgb, scalar.rgb);
      EXPECT_EQ(wonWide, wonScalar);
      // The image holds distances along the rays; the brute force, view depths: compare coverage
      // and, orthographic, the depths themselves.
      const std::vector<float> brute = bruteDepths(segments, half, parallel, tile);
      std::size_t covered = 0;
      for (std::size_t i = 0; i < brute.size(); ++i) {
        ASSERT_EQ(wide.covered(i), brute[i] < std::numeric_limits<float>::infinity()) << "pixel " << i % 48 << "," << i / 48;
        covered += wide.covered(i);
        if (parallel) {
          EXPECT_EQ(wide.depthMm[i], brute[i]);
        }
      }
      EXPECT_GT(covered, 1000u);
    }
}

// Each segment alone, in an empty tile, wins exactly the pixels whose centres its band holds:
// a span that is too tight by a fraction of a pixel shows here, where overlapping segments
// would hide it.
TEST(SegmentTile, EachSegmentAloneWinsEveryPixelOfItsBand) {
  const Tile tile{5, 3, 45, 42};
  for (const float half : {0.5f, 1.0f, 2.5f})
    for (const bool eightWide : {false, true}) {
      SegmentTile t;
      t.setStyle(half, false);
      t.setEightWide(eightWide);
      std::size_t mismatched = 0, pixels = 0;
      for (const ScreenSegment& s : randomSegments(11 + static_cast<std::uint32_t>(10 * half))) {
        t.begin(tile);
        const std::uint64_t won = t.draw(s, 0);
        const std::vector<float> brute = bruteDepths({s}, half, false, tile);
        const auto inBand = static_cast<std::uint64_t>(std::count_if(brute.begin(), brute.end(), [](float z) { return z < std::numeric_limits<float>::infinity(); }));
        mismatched += won != inBand;
        pixels += inBand;
      }
      EXPECT_EQ(mismatched, 0u) << "half width " << half << (eightWide ? ", eight-wide" : ", scalar");
      EXPECT_GT(pixels, 5000u);
    }
}

}  // namespace
}  // namespace tc
