// Properties of the projection pass: it equals the brute-force definition, for any camera,
// thread count and tile size; hiding removes exactly a subtree.
#include <array>
#include <cstring>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "footprint_tilings.h"
#include "render_fixtures.h"
#include "renderer/projection/footprint.h"
#include "renderer/reference_renderer.h"
#include "renderer/view_settings.h"
#include "model/visibility.h"

namespace tc {
namespace {

using test::randomTree;

Camera randomCamera(std::mt19937_64& rng, const Bounds& b) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int w = 17 + static_cast<int>(rng() % 48), h = 17 + static_cast<int>(rng() % 48);
  const double fov = 1.0 + 119.0 * u(rng) * u(rng);
  const bool parallel = u(rng) < 0.2;
  // Zoom up to 6x puts the eye inside the tree's box (and often inside a vessel).
  const double zoom = 0.3 + 5.7 * u(rng) * u(rng);
  Camera c = Camera::fitted(b, 360 * u(rng), 180 * u(rng) - 90, zoom, fov, w, h, parallel);
  c.clipTo(b);
  return c;
}

TEST(Footprint, MatchesBruteForceOn200RandomCameras) {
  TilePool pool(2);
  TubeProjector projector;
  std::mt19937_64 rng(2001);
  std::uint64_t pixels = 0, differ = 0, unexplained = 0, covered = 0;
  for (int k = 0; k < 200; ++k) {
    const VesselTree tree = randomTree(100 + k / 20, 12);
    const Camera camera = randomCamera(rng, tree.bounds(true));
    TubeSettings o;
    o.margin = std::array{1.0, 2.0, 2.5}[k % 3];
    pool.setTileSize(8 + static_cast<int>(rng() % 40));
    Footprint fast, ref;
    projector.project(tree, {}, camera, o, false, pool, fast);
    referenceFootprint(tree, {}, camera, o, false, 1, pool, ref);
    for (std::size_t i = 0; i < fast.vessel.size(); ++i) {
      ++pixels;
      covered += ref.vessel[i] >= 0;
      if (fast.vessel[i] == ref.vessel[i]) {
        if (ref.vessel[i] >= 0) {
          EXPECT_EQ(fast.tIn[i], ref.tIn[i]) << "camera " << k << " pixel " << i;
          EXPECT_EQ(fast.tOut[i], ref.tOut[i]) << "camera " << k << " pixel " << i;
          EXPECT_EQ(fast.point[i], ref.point[i]) << "camera " << k << " pixel " << i;
        }
        continue;
      }
      ++differ;
      // A tie: both cover the pixel and their entries coincide.
      const bool tie = fast.vessel[i] >= 0 && ref.vessel[i] >= 0 && std::abs(fast.tIn[i] - ref.tIn[i]) < 1e-4f * (1 + std::abs(ref.tIn[i]));
      if (!tie) {
        ++unexplained;
        ADD_FAILURE() << "camera " << k << " (" << camera.toString() << ") pixel " << i % camera.width << "," << i / camera.width
                      << ": fast vessel " << fast.vessel[i] << " reference " << ref.vessel[i];
      }
    }
  }
  RecordProperty("pixels", std::to_string(pixels));
  EXPECT_GT(covered, pixels / 20) << "the cameras should see the trees";
  EXPECT_LE(differ * 1000, pixels) << differ << " of " << pixels << " pixels differ";
  EXPECT_EQ(unexplained, 0u);
}

// The level of detail's promise: every dropped sphere lies within tolerance x its radius of the
// simplified tube, so the simplified solids lie between the exact ones with every radius scaled
// by (1 - tolerance) and by (1 + tolerance). Every pixel the simplified projection covers is
// covered by the inflated reference, and every pixel the deflated reference covers is covered by
// it; at the default tolerance at most 0.1 % of covered pixels change vessel.
TEST(Footprint, SimplifiedProjectionStaysWithinItsTolerance) {
  TilePool pool(2);
  TubeProjector projector;
  std::mt19937_64 rng(2002);
  for (double tol : {kDefaultSimplifyTolerance, 0.01, 0.05}) {
    std::uint64_t covered = 0, differ = 0, outside = 0, dropped = 0;
    for (int k = 0; k < 200; ++k) {
      const VesselTree tree = randomTree(300 + k / 20, 12);
      const Camera camera = randomCamera(rng, tree.bounds(true));
      TubeSettings exact;
      exact.margin = std::array{1.0, 2.0, 2.5}[k % 3];
      TubeSettings simplified = exact, inner = exact, outer = exact;
      simplified.simplifyTolerance = tol;
      inner.margin *= (1 - tol) * (1 - 1e-9);
      outer.margin *= (1 + tol) * (1 + 1e-9);
      Footprint fast, ref, in, out;
      const ProjectStats st = projector.project(tree, {}, camera, simplified, false, pool, fast);
      dropped += projector.project(tree, {}, camera, exact, false, pool, ref).primitives - st.primitives;
      referenceFootprint(tree, {}, camera, inner, false, 1, pool, in);
      referenceFootprint(tree, {}, camera, outer, false, 1, pool, out);
      for (std::size_t i = 0; i < fast.vessel.size(); ++i) {
        covered += ref.vessel[i] >= 0;
        differ += ref.vessel[i] >= 0 && fast.vessel[i] != ref.vessel[i];
        const bool bad = (fast.vessel[i] >= 0 && out.vessel[i] < 0) || (in.vessel[i] >= 0 && fast.vessel[i] < 0);
        outside += bad;
        if (bad) {
          ADD_FAILURE() << "tolerance " << tol << " camera " << k << " pixel " << i << " leaves the tolerance's bounds";
        }
      }
    }
    EXPECT_EQ(outside, 0u) << "tolerance " << tol;
    EXPECT_GT(dropped, 0u) << "tolerance " << tol << " should drop some cones";
    RecordProperty("differ_per_million_at_" + std::to_string(tol), std::to_string(differ * 1000000 / std::max<std::uint64_t>(1, covered)));
    if (tol == kDefaultSimplifyTolerance) {
      EXPECT_LE(differ * 1000, covered) << differ << " of " << covered << " covered pixels change vessel";
    }
  }
}

// The projector caches its solids between frames; a new tree assigned into the same object (same
// address, same point buffer) must not be drawn with the old tree's solids.
TEST(Footprint, CacheFollowsTheTreeNotItsAddress) {
  TilePool pool(1);
  TubeProjector cached;
  VesselTree tree = randomTree(7, 12);
  const Camera camera = Camera::fitted(tree.bounds(true), 30, 20, 1.0, 30, 40, 40);
  Footprint first, second, fresh;
  cached.project(tree, {}, camera, {}, false, pool, first);
  const TubePoint* before = tree.points().data();
  const VesselTree other = randomTree(8, 6);
  ASSERT_LE(other.pointCount(), tree.pointCount());
  tree = other;  // a copy into fewer points: the vector keeps its buffer
  ASSERT_EQ(tree.points().data(), before);
  cached.project(tree, {}, camera, {}, false, pool, second);
  TubeProjector().project(tree, {}, camera, {}, false, pool, fresh);
  EXPECT_EQ(second.vessel, fresh.vessel);
  EXPECT_EQ(second.point, fresh.point);
}

TEST(Footprint, SameForAnyThreadCountAndTileSize) {
  const Scene& s = test::smallPhantom();
  const Camera camera = Camera::fitted(s.tree.bounds(true), 30, 20, 1.3, 20, 97, 83);
  TubeSettings o;
  o.margin = 2.0;
  test::expectSameForAnyTiling(s.tree, camera, o, false, 500);
}

TEST(Footprint, HidingASubtreeRemovesExactlyItsVessels) {
  const Scene& s = test::smallPhantom();
  const Camera camera = Camera::fitted(s.tree.bounds(true), 0, 0, 1.0, 20, 120, 120);
  TilePool pool(2);
  TubeProjector projector;
  Footprint all, hidden;
  projector.project(s.tree, {}, camera, {}, false, pool, all);
  // Hide the subtree of the first root that has children.
  int target = -1;
  for (int r : s.tree.roots())
    if (!s.tree.children(r).empty()) target = target < 0 ? r : target;
  ASSERT_GE(target, 0);
  Visibility vis(s.tree);
  const int changed = vis.hideSubtree(s.tree, target);
  const std::vector<int> sub = s.tree.subtree(target);
  EXPECT_EQ(changed, static_cast<int>(sub.size()));
  const std::set<int> gone(sub.begin(), sub.end());
  projector.project(s.tree, vis.mask(), camera, {}, false, pool, hidden);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < all.vessel.size(); ++i) {
    EXPECT_EQ(gone.count(hidden.vessel[i]), 0u) << "hidden vessel still drawn at pixel " << i;
    if (all.vessel[i] >= 0 && !gone.count(all.vessel[i])) {
      EXPECT_EQ(hidden.vessel[i], all.vessel[i]) << "pixel " << i;
    }
    removed += all.vessel[i] >= 0 && gone.count(all.vessel[i]);
  }
  EXPECT_GT(removed, 0u);
  // Isolate keeps only the subtree; show all brings everything back.
  Visibility iso(s.tree);
  iso.isolateSubtree(s.tree, target);
  EXPECT_EQ(iso.visibleCount(), static_cast<int>(sub.size()));
  Footprint isolated;
  projector.project(s.tree, iso.mask(), camera, {}, false, pool, isolated);
  for (std::int32_t v : isolated.vessel) EXPECT_TRUE(v < 0 || gone.count(v));
  vis.showAll();
  EXPECT_EQ(vis, Visibility(s.tree));
}

TEST(Footprint, WiderMarginsCoverMore) {
  const Scene& s = test::smallPhantom();
  const Camera camera = Camera::fitted(s.tree.bounds(true), 10, 10, 1.0, 20, 100, 100);
  TilePool pool(2);
  TubeProjector projector;
  std::uint64_t last = 0;
  for (double m : {1.0, 2.0, 2.5, 3.0}) {
    TubeSettings o;
    o.margin = m;
    Footprint f;
    projector.project(s.tree, {}, camera, o, false, pool, f);
    EXPECT_GT(f.coveredCount(), last) << "margin " << m;
    last = f.coveredCount();
  }
  TubeSettings extra;
  extra.extraMarginMm = 1.0;
  Footprint f;
  projector.project(s.tree, {}, camera, extra, false, pool, f);
  Footprint plain;
  projector.project(s.tree, {}, camera, {}, false, pool, plain);
  EXPECT_GT(f.coveredCount(), plain.coveredCount());
}

}  // namespace
}  // namespace tc
