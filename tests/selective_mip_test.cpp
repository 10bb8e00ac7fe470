// The cast passes: selective MIP against the fine-step reference, block MIP with and without
// bricks, a margin covering everything against the block, determinism and NaN-freedom.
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
#include "test_paths.h"

namespace tc {
namespace {

bool sameBytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(SelectiveMip, CloseToTheFineStepReference) {
  const Scene& s = test::smallPhantom();
  const Camera camera = Camera::fitted(s.tree.bounds(true), 40, 15, 1.2, 20, 96, 96);
  TilePool pool(2);
  FrameRenderer renderer(pool);
  ViewSettings view;
  Frame fast, ref;
  renderer.render(s, {}, camera, view, fast);
  ReferenceOptions ro;
  Footprint refFp;
  renderReferenceSelective(s.volume, s.tree, {}, camera, ro, pool, refFp, ref);
  const double range = s.volume.storedMax - s.volume.storedMin;
  double sum = 0, worst = 0;
  int n = 0;
  std::size_t idMismatch = 0, refCovered = 0;
  for (std::size_t i = 0; i < fast.value.size(); ++i) {
    refCovered += ref.vesselId[i] >= 0;
    if (fast.vesselId[i] != ref.vesselId[i]) {  // the default projection simplifies the tubes a little
      ++idMismatch;
      continue;
    }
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
  // Fast values never exceed the reference's maximum along the same interval by more than noise:
  // the finer sampling sees every peak the coarse one sees.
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

// The eight-wide kernels give the scalar fast path's bits: random runs through the real aorta
// (anisotropic voxels), each sample and each run's maximum and its position.
TEST(WideMip, SameBitsAsTheScalarFastPath) {
  SceneRequest req;
  req.volumePath = test::dataPath("vmtk-aorta-cta/aorta.mha");
  const Volume v = loadScene(req).scene.volume;
  const VolumeSampler s(v);
  if (!haveWideMip()) {  // no AVX2 here (or TC_SCALAR): the sampler must then keep to the scalar kernels
    EXPECT_FALSE(s.wideMip());
    return;
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::int64_t* n = s.dims();
  int runs = 0;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 a(u(rng) * (n[0] - 1), u(rng) * (n[1] - 1), u(rng) * (n[2] - 1));
    const glm::dvec3 b(u(rng) * (n[0] - 1), u(rng) * (n[1] - 1), u(rng) * (n[2] - 1));
    const double len = glm::length(b - a);
    if (len < 1e-3) continue;
    const IndexRay r{a, (b - a) / len};
    const double step = 0.05 + u(rng);
    const SampleRun run = sampleRun(s, r, 0.0, len, step, -1e9, 1e9);
    if (!run.fast || run.count <= 0) continue;
    ++runs;
    MipSample wide, scalar;
    mipOfFastRunWide(s, run, wide);
    int bestK = -1;
    for (int k = 0; k < run.count; ++k) {
      const float x = trilinearFast(s, run.p0f + static_cast<float>(k) * run.dpf);
      if (x > scalar.value) {
        scalar.value = x;
        bestK = k;
      }
    }
    ASSERT_EQ(std::memcmp(&wide.value, &scalar.value, sizeof(float)), 0) << "run " << i;
    ASSERT_EQ(wide.t, run.t0 + bestK * run.step) << "run " << i;
    float px[8], py[8], pz[8], out[8];
    for (int j = 0; j < 8; ++j) {
      const glm::vec3 p = run.p0f + static_cast<float>(j % run.count) * run.dpf;
      px[j] = p.x;
      py[j] = p.y;
      pz[j] = p.z;
    }
    trilinearFast8(s, px, py, pz, out);
    for (int j = 0; j < 8; ++j) {
      const float x = trilinearFast(s, glm::vec3(px[j], py[j], pz[j]));
      ASSERT_EQ(std::memcmp(&x, &out[j], sizeof x), 0) << "run " << i << " lane " << j;
    }
  }
  EXPECT_GT(runs, 1000);
}

// Refining the peak between samples only ever raises a ray's maximum, keeps every pixel's ids and
// coverage, and brings the step-0.5 MIP much closer to the step-1/16 definition (selective
// and block alike).
TEST(PeakRefinement, RaisesTheMaximumTowardsTheFineStep) {
  const Scene& s = test::smallPhantom();
  const Camera camera = Camera::fitted(s.tree.bounds(true), 40, 15, 1.2, 20, 96, 96);
  TilePool pool(2);
  const double range = s.volume.storedMax - s.volume.storedMin;
  for (RenderPath path : {RenderPath::Selective, RenderPath::Block}) {
    FrameRenderer renderer(pool);
    ViewSettings view;
    view.path = path;
    view.tubes.simplifyTolerance = 0;
    Frame refined, plain, fine;
    renderer.render(s, {}, camera, view, refined);
    view.sampling.refinePeak = false;
    renderer.render(s, {}, camera, view, plain);
    view.sampling.stepVoxels = 1.0 / 16.0;
    renderer.render(s, {}, camera, view, fine);
    double errRefined = 0, errPlain = 0;
    int n = 0;
    for (std::size_t i = 0; i < plain.value.size(); ++i) {
      ASSERT_EQ(refined.vesselId[i], plain.vesselId[i]);
      ASSERT_EQ(std::isnan(refined.value[i]), std::isnan(plain.value[i])) << i;
      if (std::isnan(plain.value[i])) continue;
      ASSERT_GE(refined.value[i], plain.value[i]) << i;
      errRefined += std::abs(refined.value[i] - fine.value[i]) / range;
      errPlain += std::abs(plain.value[i] - fine.value[i]) / range;
      ++n;
    }
    ASSERT_GT(n, 500);
    EXPECT_LT(errRefined, 0.5 * errPlain) << "mean error " << 100 * errRefined / n << "% refined, " << 100 * errPlain / n << "% plain";
  }
}

TEST(BlockMip, BricksNeverChangeTheAnswer) {
  const Scene& s = test::smallPhantom();
  TilePool pool(2);
  const MinMaxBricks bricks(s.volume);
  for (double az : {0.0, 45.0, 170.0})
    for (bool vesselBox : {false, true}) {
      const Camera camera = Camera::fitted(s.tree.bounds(true), az, 25, 1.0, 20, 90, 70);
      const VesselTree* boxTree = vesselBox ? &s.tree : nullptr;
      Frame with, without;
      const CastStats a = castBlockMip(s.volume, &bricks, boxTree, camera, {}, pool, with);
      const CastStats b = castBlockMip(s.volume, nullptr, boxTree, camera, {}, pool, without);
      EXPECT_TRUE(sameBytes(with.value, without.value)) << "azimuth " << az;
      EXPECT_TRUE(sameBytes(with.depthMm, without.depthMm)) << "azimuth " << az;
      EXPECT_LE(a.samples, b.samples);
    }
}

TEST(BlockMip, BricksNeverChangeTheAnswerOnTheRealAorta) {
  SceneRequest req;
  req.volumePath = test::dataPath("vmtk-aorta-cta/aorta.mha");
  req.treePath = test::dataPath("vmtk-aorta-cta/aorta-centerline-branches.vtp");
  req.frame = TubesFrame::Ras;
  const Scene s = loadScene(req).scene;
  TilePool pool(2);
  const MinMaxBricks bricks(s.volume);
  const Camera camera = Camera::fitted(s.tree.bounds(true), 30, 60, 1.0, 20, 80, 80);
  Frame with, without;
  const CastStats a = castBlockMip(s.volume, &bricks, nullptr, camera, {}, pool, with);
  const CastStats b = castBlockMip(s.volume, nullptr, nullptr, camera, {}, pool, without);
  EXPECT_TRUE(sameBytes(with.value, without.value));
  EXPECT_TRUE(sameBytes(with.depthMm, without.depthMm));
  EXPECT_LT(a.samples, b.samples) << "bricks should skip something in a CT with bone";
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
  int compared = 0;
  double worst = 0;
  for (std::size_t i = 0; i < sel.value.size(); ++i) {
    if (std::isnan(block.value[i])) continue;
    ASSERT_GE(sel.vesselId[i], 0);
    ASSERT_FALSE(std::isnan(sel.value[i]));
    // Same ray, same step; only the phase of the samples differs (box entry vs vessel entry).
    worst = std::max(worst, std::abs(sel.value[i] - block.value[i]) / range);
    ++compared;
  }
  EXPECT_GT(compared, 1000);
  EXPECT_LT(worst, 0.03) << "max difference " << 100 * worst << "% of the range";
}

}  // namespace
}  // namespace tc
