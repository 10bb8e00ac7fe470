// The selective MIP cast: against the fine-step reference, NaN-free where covered, the same for
// any thread count and tile size, and equal to the block MIP when the margin covers the volume.
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "model/io/volume_io.h"
#include "model/scene_loader.h"
#include "render_fixtures.h"
#include "renderer/cast/block_mip.h"
#include "renderer/frame_renderer.h"
#include "renderer/reference_renderer.h"
#include "renderer/cast/selective_mip.h"
#include "renderer/cast/mip_kernels.h"
#include "renderer/sampling/volume_sampler.h"
#include "model/transfer_presets.h"
#include "test_paths.h"

namespace tc {
namespace {

bool sameBytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);  // memcmp must not see null
}


// Whether the vessel with id `id` holds depth t on pixel i of a footprint with intervals.
bool holds(const VesselTree& tree, const Footprint& fp, std::size_t i, std::int32_t id, float t) {
  for (const RayInterval& r : fp.intervals(i))
    if (tree.vessels()[static_cast<std::size_t>(r.vessel)].id == id && r.tIn <= t && t <= r.tOut) return true;
  return false;
}

TEST(SelectiveMip, CloseToTheFineStepReference) {
  const Scene& s = test::smallPhantom();
  const Camera camera = Camera::fitted(s.tree.bounds(true), 40, 15, 1.2, 20, 96, 96);
  TilePool pool(2);
  for (RayVessels rule : {RayVessels::Every, RayVessels::Nearest}) {
    SCOPED_TRACE(rayVesselsName(rule));
    FrameRenderer renderer(pool);
    ViewSettings view;
    view.sampling.vessels = rule;
    Frame fast, ref;
    renderer.render(s, {}, camera, view, fast);
    ReferenceOptions ro;
    ro.sampling.vessels = rule;
    Footprint refFp;
    renderReferenceSelective(s.volume, s.tree, {}, camera, ro, pool, refFp, ref);
    const double range = s.volume.storedMax - s.volume.storedMin;
    double sum = 0, worst = 0;
    int n = 0;
    std::size_t idMismatch = 0, refCovered = 0;
    for (std::size_t i = 0; i < fast.value.size(); ++i) {
      refCovered += ref.vesselId[i] >= 0;
      if ((fast.vesselId[i] < 0) != (ref.vesselId[i] < 0)) {  // the default projection simplifies the tubes a little
        ++idMismatch;
        continue;
      }
      // Through every vessel, two vessels on a ray may hold nearly the same maximum (a junction,
      // or a vessel behind another), and the step decides which: a different name is right when
      // that vessel holds the fast maximum and the value is within the error target (2 %).
      const bool swapped = rule == RayVessels::Every && holds(s.tree, refFp, i, fast.vesselId[i], fast.depthMm[i]) &&
                           std::abs(fast.value[i] - ref.value[i]) <= 0.02 * range;
      if (fast.vesselId[i] != ref.vesselId[i] && !swapped) ++idMismatch;
      if (std::isnan(ref.value[i])) continue;
      ASSERT_FALSE(std::isnan(fast.value[i]));
      const double e = std::abs(fast.value[i] - ref.value[i]) / range;
      sum += e;
      worst = std::max(worst, e);
      ++n;
    }
    ASSERT_GT(n, 500);
    EXPECT_LE(idMismatch * 200, refCovered) << idMismatch << " of " << refCovered << " covered pixels differ in vessel id";
    // Step 0.5 voxel against 1/16: a MIP can only miss a little of a peak.
    EXPECT_LT(sum / n, 0.01) << "mean error " << 100 * sum / n << "% of the range";
    EXPECT_LT(worst, 0.10) << "max error " << 100 * worst << "%";
  }
}

TEST(SelectiveMip, NoNaNWhereCoveredInsideTheVolume) {
  const Scene& s = test::smallPhantom();
  TilePool pool(2);
  FrameRenderer renderer(pool);
  for (double az : {0.0, 90.0, 200.0}) {
    const Camera camera = Camera::fitted(s.tree.bounds(true), az, 30, 1.0, 20, 80, 80);
    Frame f;
    renderer.render(s, {}, camera, {}, f);
    for (std::size_t i = 0; i < f.value.size(); ++i) {
      if (f.vesselId[i] < 0) {
        EXPECT_TRUE(std::isnan(f.value[i]));
        EXPECT_EQ(f.pointId[i], -1);
        continue;
      }
      EXPECT_FALSE(std::isnan(f.value[i])) << "pixel " << i;  // the phantom's tree lies inside its volume
      EXPECT_TRUE(std::isfinite(f.depthMm[i]));
      EXPECT_GE(f.pointId[i], 0);
    }
  }
}

TEST(SelectiveMip, SameForAnyThreadCountAndTileSize) {
  const Scene& s = test::smallPhantom();
  const Camera camera = Camera::fitted(s.tree.bounds(true), 123, -20, 1.5, 30, 101, 77);
  Frame first;
  for (int threads : {1, 2, 4})
    for (int tile : {5, 32, 128}) {
      TilePool pool(threads);
      FrameRenderer renderer(pool);
      ViewSettings v;
      pool.setTileSize(tile);
      v.tubes.margin = 2.5;
      Frame f;
      renderer.render(s, {}, camera, v, f);
      if (first.width == 0) {
        first = f;
        continue;
      }
      EXPECT_TRUE(sameBytes(f.value, first.value)) << threads << " threads, tile " << tile;
      EXPECT_TRUE(sameBytes(f.depthMm, first.depthMm));
      EXPECT_EQ(f.vesselId, first.vesselId);
      EXPECT_EQ(f.pointId, first.pointId);
    }
}

// The projection and the casts skip the tiles that stay background from one frame to the next:
// whatever came before (a closer camera, the block path, a colour mode, another tile size), a
// frame equals one rendered afresh.
TEST(SelectiveMip, AFrameEqualsAFreshOneWhateverCameBefore) {
  const Scene& s = test::smallPhantom();
  const Camera near = Camera::fitted(s.tree.bounds(true), 30, 10, 3.0, 30, 160, 120);
  const Camera far = Camera::fitted(s.tree.bounds(true), 200, -30, 0.6, 30, 160, 120);
  ViewSettings mip, block, dvr;
  block.path = RenderPath::Block;
  dvr.mode.compositing = Compositing::Dvr;
  dvr.mode.transferFunction = std::make_shared<const TransferFunction>(defaultTransferFunction(s.volume, s.tree));
  struct Step {
    const Camera* camera;
    const ViewSettings* view;
    int tile;
  };
  const Step steps[] = {{&near, &mip, 32}, {&far, &mip, 32}, {&near, &block, 32}, {&far, &mip, 32}, {&near, &dvr, 32},
                        {&far, &dvr, 32},  {&far, &mip, 16}, {&near, &mip, 16}, {&far, &mip, 16}};
  TilePool pool(2);
  FrameRenderer kept(pool);
  Frame frame;
  for (const Step& step : steps) {
    pool.setTileSize(step.tile);
    kept.render(s, {}, *step.camera, *step.view, frame);
    TilePool freshPool(2, step.tile);
    FrameRenderer fresh(freshPool);
    Frame expected;
    fresh.render(s, {}, *step.camera, *step.view, expected);
    const auto at = &step - steps;
    EXPECT_TRUE(sameBytes(frame.value, expected.value)) << "step " << at;
    EXPECT_TRUE(sameBytes(frame.depthMm, expected.depthMm)) << "step " << at;
    EXPECT_TRUE(sameBytes(frame.rgba, expected.rgba)) << "step " << at;
    EXPECT_EQ(frame.vesselId, expected.vesselId) << "step " << at;
    EXPECT_EQ(frame.pointId, expected.pointId) << "step " << at;
    if (step.view->path != RenderPath::Selective) continue;  // the block path projects nothing
    EXPECT_EQ(kept.footprint().vessel, fresh.footprint().vessel) << "step " << at;
    EXPECT_TRUE(sameBytes(kept.footprint().tIn, fresh.footprint().tIn)) << "step " << at;
    EXPECT_TRUE(sameBytes(kept.footprint().tOut, fresh.footprint().tOut)) << "step " << at;
    EXPECT_EQ(kept.footprint().point, fresh.footprint().point) << "step " << at;
  }
}

TEST(SelectiveMip, MarginCoveringTheVolumeGivesTheBlockMip) {
  const Scene& s = test::smallPhantom();
  const Camera camera = Camera::fitted(s.tree.bounds(true), 20, 10, 1.0, 20, 64, 64);
  TilePool pool(2);
  FrameRenderer renderer(pool);
  ViewSettings v;
  v.tubes.extraMarginMm = 200.0;  // every vessel swells past the volume's box
  v.sampling.stepVoxels = 0.25;
  Frame sel, block;
  renderer.render(s, {}, camera, v, sel);
  v.path = RenderPath::Block;
  renderer.render(s, {}, camera, v, block);
  const double range = s.volume.storedMax - s.volume.storedMin;
  int compared = 0, unsampled = 0;
  double worst = 0;
  for (std::size_t i = 0; i < sel.value.size(); ++i) {
    if (std::isnan(block.value[i])) continue;
    ASSERT_GE(sel.vesselId[i], 0);
    // A ray that only clips the box's edge for less than a step may fall between the selective
    // samples (their phase is the vessel's entry); the block path samples from the box's entry.
    if (std::isnan(sel.value[i])) {
      const int x = static_cast<int>(i % 64), y = static_cast<int>(i / 64);
      bool onSilhouette = false;
      for (const auto& [dx, dy] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
        const int nx = x + dx, ny = y + dy;
        onSilhouette |= nx < 0 || ny < 0 || nx >= 64 || ny >= 64 || std::isnan(block.value[static_cast<std::size_t>(ny * 64 + nx)]);
      }
      EXPECT_TRUE(onSilhouette) << "pixel " << x << "," << y << " has no selective sample inside the box's silhouette";
      ++unsampled;
      continue;
    }
    // Same ray, same step; only the phase of the samples differs (box entry vs vessel entry).
    worst = std::max(worst, std::abs(sel.value[i] - block.value[i]) / range);
    ++compared;
  }
  EXPECT_GT(compared, 1000);
  EXPECT_LE(unsampled, compared / 500);
  EXPECT_LT(worst, 0.03) << "max difference " << 100 * worst << "% of the range";
}

}  // namespace
}  // namespace tc
