// Coarse to fine against the exact projection: what it promises (coarse_to_fine.h), over random
// trees and cameras (inside vessels, across the near plane, orthographic, sub-pixel vessels),
// and that it stays the same for any tiling, thread count and choice of intervals.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "footprint_tilings.h"
#include "render_fixtures.h"
#include "renderer/projection/coarse_to_fine.h"
#include "renderer/projection/footprint.h"

namespace tc {
namespace {

using test::randomTree;

// Larger frames and closer cameras than the exact projection's test: coarse to fine works only
// where a vessel is thick on the screen.
Camera randomCamera(std::mt19937_64& rng, const Bounds& b) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int w = 64 + static_cast<int>(rng() % 160), h = 64 + static_cast<int>(rng() % 160);
  const double fov = 5.0 + 85.0 * u(rng);
  const bool parallel = u(rng) < 0.2;
  const double zoom = 0.7 + 5.3 * u(rng) * u(rng);  // up to 6x: the eye inside the box, often in a vessel
  Camera c = Camera::fitted(b, 360 * u(rng), 180 * u(rng) - 90, zoom, fov, w, h, parallel);
  c.clipTo(b);
  return c;
}

// A pixel's width in mm at depth t.
double pixelMm(const Camera& c, double t) {
  const RayGenerator r(c);
  return 2.0 * r.halfHeight() / c.height * (c.parallel ? 1.0 : t);
}

// Against the exact projection: at most 0.1 % of covered pixels change vessel, 0.1 % of entries or
// exits move by over a pixel's width, and 0.01 % of points lie beyond kCoarsePointSpread. The
// rule aims at a quarter of a pixel, but that is an estimate from second differences, not a bound.
TEST(CoarseToFine, RarelyDiffersFromTheExactProjectionOn200RandomCameras) {
  TilePool pool(2);
  TubeProjector coarse, exact;
  std::mt19937_64 rng(2003);
  std::uint64_t covered = 0, differ = 0, compared = 0, overOnePixel = 0, points = 0, coarseTests = 0, exactTests = 0;
  double worstPx = 0;
  int worstPoint = 0;
  for (int k = 0; k < 200; ++k) {
    const VesselTree tree = randomTree(500 + k, 12, 0.05, 6.0);
    const Camera camera = randomCamera(rng, tree.bounds(true));
    TubeSettings o;
    o.margin = std::array{1.0, 2.0, 2.5}[k % 3];
    pool.setTileSize(8 + static_cast<int>(rng() % 40));
    TubeSettings c = o;
    c.coarseToFine = true;
    Footprint fast, ref;
    coarseTests += coarse.project(tree, {}, camera, c, k % 2 == 0, pool, fast).pixelTests;
    exactTests += exact.project(tree, {}, camera, o, k % 2 == 0, pool, ref).pixelTests;
    for (std::size_t i = 0; i < ref.vessel.size(); ++i) {
      covered += ref.vessel[i] >= 0;
      if (fast.vessel[i] != ref.vessel[i]) {
        ++differ;
        continue;
      }
      if (ref.vessel[i] < 0) continue;
      ++compared;
      const double px = pixelMm(camera, ref.tIn[i]);
      const double err = std::max(std::abs(fast.tIn[i] - ref.tIn[i]), std::abs(fast.tOut[i] - ref.tOut[i])) / px;
      worstPx = std::max(worstPx, err);
      overOnePixel += err > 1.0;
      points += std::abs(fast.point[i] - ref.point[i]) > kCoarsePointSpread;
      worstPoint = std::max(worstPoint, std::abs(fast.point[i] - ref.point[i]));
    }
  }
  RecordProperty("covered", std::to_string(covered));
  RecordProperty("differ_per_million", std::to_string(differ * 1000000 / std::max<std::uint64_t>(1, covered)));
  RecordProperty("worst_depth_error_px", std::to_string(worstPx));
  RecordProperty("worst_point_error", std::to_string(worstPoint));
  RecordProperty("over_one_pixel_per_million", std::to_string(overOnePixel * 1000000 / std::max<std::uint64_t>(1, compared)));
  RecordProperty("points_over_spread", std::to_string(points));
  RecordProperty("tests_per_thousand_exact", std::to_string(coarseTests * 1000 / std::max<std::uint64_t>(1, exactTests)));
  EXPECT_GT(covered, 200000u) << "the cameras should see the trees";
  EXPECT_LT(coarseTests * 10, exactTests * 9) << "coarse to fine should save tests on these views";
  EXPECT_LE(differ * 1000, covered) << differ << " of " << covered << " covered pixels change vessel";
  EXPECT_LE(overOnePixel * 1000, compared) << overOnePixel << " of " << compared << " pixels err by over a pixel's width in depth";
  // The point is a grid neighbour's; where the exact one lies beyond all of theirs (a cone's end
  // between them) it may be further off than they are from each other.
  EXPECT_LE(points * 10000, compared) << points << " of " << compared << " points further than the spread from the exact one";
}

// A thick view of the small phantom, where most pixels are interpolated.
Camera closeUp(const Scene& s, int w, int h) { return Camera::fitted(s.tree.bounds(true), 30, 20, 6.0, 20, w, h); }

TEST(CoarseToFine, SameForAnyThreadCountAndTileSize) {
  const Scene& s = test::smallPhantom();
  TubeSettings o;
  o.coarseToFine = true;
  const Camera camera = closeUp(s, 241, 203);
  for (bool intervals : {false, true}) test::expectSameForAnyTiling(s.tree, camera, o, intervals, 2000);
  TilePool pool(2);
  TubeProjector projector;
  Footprint f;
  const std::uint64_t coarseTests = projector.project(s.tree, {}, camera, o, false, pool, f).pixelTests;
  o.coarseToFine = false;
  EXPECT_LT(coarseTests, projector.project(s.tree, {}, camera, o, false, pool, f).pixelTests) << "some pixels are interpolated";
}

// Sampling every vessel or only the nearest must not change the nearest: its first interval is
// the footprint's own, and both decide alike.
TEST(CoarseToFine, TheNearestIntervalIsTheSameWithOrWithoutTheOthers) {
  const Scene& s = test::smallPhantom();
  const Camera camera = closeUp(s, 240, 240);
  TilePool pool(2);
  TubeProjector projector;
  TubeSettings o;
  o.coarseToFine = true;
  Footprint with, without;
  const ProjectStats st = projector.project(s.tree, {}, camera, o, true, pool, with);
  projector.project(s.tree, {}, camera, o, false, pool, without);
  TubeSettings exactly = o;
  exactly.coarseToFine = false;
  Footprint exact;
  EXPECT_LT(st.pixelTests, projector.project(s.tree, {}, camera, exactly, false, pool, exact).pixelTests) << "some pixels are interpolated";
  EXPECT_EQ(with.vessel, without.vessel);
  EXPECT_EQ(with.point, without.point);
  EXPECT_EQ(std::memcmp(with.tIn.data(), without.tIn.data(), with.tIn.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(with.tOut.data(), without.tOut.data(), with.tOut.size() * sizeof(float)), 0);
  for (std::size_t i = 0; i < with.vessel.size(); ++i) {
    if (with.vessel[i] < 0) continue;
    ASSERT_FALSE(with.intervals(i).empty());
    EXPECT_EQ(with.intervals(i)[0].vessel, with.vessel[i]);
    EXPECT_EQ(with.intervals(i)[0].tIn, with.tIn[i]);
  }
}

// A sub-pixel vessel in front of a thick one, along an odd row (between the grid's rows), is kept.
TEST(CoarseToFine, KeepsAThinVesselBetweenTheGridsPixels) {
  const VesselTree tree = test::treeOf({test::straight(1, {-30, 0, 0}, {30, 0, 0}, 31, 12.0),
                                        test::straight(2, {-30, -14, 0.16}, {30, -14, 0.16}, 31, 0.05)});
  Camera c;
  c.position = {0, -200, 0};
  c.focalPoint = {0, 0, 0};
  c.viewUp = {0, 0, 1};
  c.width = c.height = 200;
  c.clipTo(tree.bounds(true));
  TilePool pool(2);
  TubeProjector projector;
  TubeSettings o;
  o.coarseToFine = true;
  Footprint fast, ref;
  projector.project(tree, {}, c, o, true, pool, fast);
  o.coarseToFine = false;
  projector.project(tree, {}, c, o, true, pool, ref);
  int thin = 0;
  for (std::size_t i = 0; i < ref.vessel.size(); ++i) {
    if (ref.vessel[i] != 1) continue;
    ++thin;
    EXPECT_EQ(fast.vessel[i], 1) << "pixel " << i % c.width << "," << i / c.width;
  }
  EXPECT_GT(thin, 50);
}

}  // namespace
}  // namespace tc
