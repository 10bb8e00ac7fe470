// The MIP kernels shared by both casts: the eight-wide AVX2 kernel against the scalar one, and
// the refinement of a ray's maximum between samples.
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
#include "renderer/cast/run_values.h"
#include "renderer/sampling/volume_sampler.h"
#include "test_paths.h"

namespace tc {
namespace {



// The eight-wide kernels give the scalar fast path's bits: random runs through the real aorta
// (anisotropic voxels), each sample and each run's maximum and its position, from nothing or
// after an earlier maximum.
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
    if (run.fastEnd - run.fastBegin <= 0) continue;
    ++runs;
    // Every third run comes after a stretch that already found a maximum (one of this run's own
    // samples, so that ties with it occur): only a strictly higher sample replaces it.
    const int count = run.fastEnd - run.fastBegin;
    const float before = i % 3 ? -1.0f : trilinearFast(s, fastPosition(run, run.fastBegin + static_cast<int>(u(rng) * count) % count));
    float wideBest = before, scalarBest = before;
    int wideK = -1, bestK = -1;
    mipOfFastSpanWide(s, run, wideBest, wideK);
    for (int k = run.fastBegin; k < run.fastEnd; ++k) {
      const float x = trilinearFast(s, fastPosition(run, k));
      if (x > scalarBest) {
        scalarBest = x;
        bestK = k;
      }
    }
    MipSample wide, scalar;
    wide.value = wideBest, scalar.value = scalarBest;
    wide.t = run.t0 + wideK * run.step;
    ASSERT_EQ(wideK, bestK) << "run " << i;
    ASSERT_EQ(std::memcmp(&wide.value, &scalar.value, sizeof(float)), 0) << "run " << i;
    ASSERT_EQ(wide.t, run.t0 + bestK * run.step) << "run " << i;
    float px[8], py[8], pz[8], out[8];
    for (int j = 0; j < 8; ++j) {
      const glm::vec3 p = fastPosition(run, run.fastBegin + j % (run.fastEnd - run.fastBegin));
      px[j] = p.x;
      py[j] = p.y;
      pz[j] = p.z;
    }
    trilinearFast8(s, px, py, pz, out);
    for (int j = 0; j < 8; ++j) {
      const float x = trilinearFast(s, glm::vec3(px[j], py[j], pz[j]));
      ASSERT_EQ(std::memcmp(&x, &out[j], sizeof x), 0) << "run " << i << " lane " << j;
    }
    // Eight samples of the run from any of its span's samples; past the span's end, its last.
    const int k = run.fastBegin + static_cast<int>(u(rng) * count) % count;
    fastSamples8(s, run, k, out);
    for (int j = 0; j < 8; ++j) {
      const float x = trilinearFast(s, fastPosition(run, std::min(k + j, run.fastEnd - 1)));
      ASSERT_EQ(std::memcmp(&x, &out[j], sizeof x), 0) << "run " << i << " sample " << k + j;
    }
  }
  EXPECT_GT(runs, 1000);
}

// The values fetched eight at a time are sampleOf's to the bit, visited in order with jumps
// forward and back (a brick skipped, a loopback restart), in and out of the fast span.
TEST(RunValues, SameBitsAsSampleOfInAnyOrder) {
  SceneRequest req;
  req.volumePath = test::dataPath("vmtk-aorta-cta/aorta.mha");
  const Volume v = loadScene(req).scene.volume;
  const VolumeSampler s(v);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::int64_t* n = s.dims();
  std::size_t compared = 0, mismatched = 0;
  for (int i = 0; i < 500; ++i) {
    // Rays from a little outside the volume to a little outside: runs with slow ends.
    const glm::dvec3 a(u(rng) * (n[0] + 3) - 2, u(rng) * (n[1] + 3) - 2, u(rng) * (n[2] + 3) - 2);
    const glm::dvec3 b(u(rng) * (n[0] + 3) - 2, u(rng) * (n[1] + 3) - 2, u(rng) * (n[2] + 3) - 2);
    const double len = glm::length(b - a);
    if (len < 1e-3) continue;
    const IndexRay r{a, (b - a) / len};
    const SampleRun run = sampleRun(s, r, 0.0, len, 0.1 + u(rng), -1e9, 1e9);
    RunValues values(s, run);
    for (int k = 0; k < run.count;) {
      const float got = values.at(k), want = sampleOf(s, run, k);
      mismatched += std::memcmp(&got, &want, sizeof(float)) != 0;
      ++compared;
      const double jump = u(rng);
      k = jump < 0.1 ? std::max(0, k - 5) : jump < 0.2 ? k + 11 : k + 1;  // back a little, forward past the eight, or on
      if (jump < 0.1 && i % 2) break;  // some runs stop early
    }
  }
  EXPECT_EQ(mismatched, 0u);
  EXPECT_GT(compared, 10000u);
}

// Where equal maxima fall in different lanes, the first sample wins, as in the sequential scan:
// a ray along x through voxel centres of a volume whose every third column is bright.
TEST(WideMip, EqualMaximaKeepTheFirst) {
  const Volume v = test::volumeOf({64, 4, 4}, glm::dvec3(1), glm::dvec3(0), glm::dmat3(1.0),
                                  [](glm::dvec3 p) { return std::lround(p.x) % 3 == 0 ? 2000.0 : 100.0 + p.x; });
  const VolumeSampler s(v);
  if (!haveWideMip()) {  // no AVX2 here (or TC_SCALAR): the sampler must then keep to the scalar kernels
    EXPECT_FALSE(s.wideMip());
    return;
  }
  for (double start : {-0.5, 0.5, 1.5, 2.5}) {
    const IndexRay r{glm::dvec3(start, 1, 1), glm::dvec3(1, 0, 0)};
    const SampleRun run = sampleRun(s, r, 0.0, 62.0 - start, 1.0, -1e9, 1e9);
    ASSERT_GT(run.fastEnd - run.fastBegin, 16);
    float wideBest = -1, scalarBest = -1;
    int wideK = -1, scalarK = -1;
    mipOfFastSpanWide(s, run, wideBest, wideK);
    for (int k = run.fastBegin; k < run.fastEnd; ++k) {
      const float x = trilinearFast(s, fastPosition(run, k));
      if (x > scalarBest) scalarBest = x, scalarK = k;
    }
    EXPECT_EQ(wideBest, scalarBest) << "start " << start;
    EXPECT_EQ(wideK, scalarK) << "start " << start;
    EXPECT_EQ(wideBest, 2000.0f) << "start " << start;
  }
}

// The eight refinement samples taken at once give the scalar refinement's bits: maximum, depth
// and sample count, for peaks anywhere in the real aorta (near its faces too, where the wide path
// hands over to the scalar one), with the interval's ends cutting some of the eight.
TEST(PeakRefinement, WideAndScalarGiveTheSameBits) {
  SceneRequest req;
  req.volumePath = test::dataPath("vmtk-aorta-cta/aorta.mha");
  const Volume v = loadScene(req).scene.volume;
  const VolumeSampler s(v);
  if (!haveWideMip()) {
    EXPECT_FALSE(s.wideMip());
    return;
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::int64_t* n = s.dims();
  int wide = 0, handedOver = 0;
  for (int i = 0; i < 20000; ++i) {
    // Peaks within a voxel of the volume's box on each side, on rays in any direction.
    const glm::dvec3 at(u(rng) * (n[0] + 1) - 1, u(rng) * (n[1] + 1) - 1, u(rng) * (n[2] + 1) - 1);
    const glm::dvec3 d = glm::normalize(glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
    const double step = 0.05 + 2 * u(rng), tPeak = 10 * u(rng);
    const IndexRay r{at - tPeak * d, d};
    MipSample a;
    a.t = tPeak;
    a.value = i % 4 ? s.sample(at) : static_cast<float>(4000 * u(rng));
    a.samples = 7;
    const double lo = tPeak - step * (i % 2 ? 0.3 * u(rng) : 1.0), hi = tPeak + step * (i % 3 ? 0.3 * u(rng) : 1.0);
    MipSample b = a;
    const bool took = refinePeakWide(s, r, lo, hi, step, a);
    if (!took) {
      ++handedOver;
      ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "peak " << i << ": the wide path changed what it handed over";
      continue;
    }
    ++wide;
    refinePeakScalar(s, r, lo, hi, step, b);
    ASSERT_EQ(std::memcmp(&a.value, &b.value, sizeof(float)), 0) << "peak " << i;
    ASSERT_EQ(a.t, b.t) << "peak " << i;
    ASSERT_EQ(a.samples, b.samples) << "peak " << i;
  }
  EXPECT_GT(wide, 10000);
  EXPECT_GT(handedOver, 100);
}

// A run whose first and last positions are clear of the volume's faces is fast from end to end;
// every run's fast span holds only positions within the voxel centres, and the samples just
// outside it are not clear of the faces (no fast sample is left to the slow path).
TEST(WideMip, FastSpanIsEverySampleClearOfTheFaces) {
  const VolumeSampler s(test::smallPhantom().volume);
  const std::int64_t* n = s.dims();
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto within = [&](const glm::dvec3& p, double clear) {
    for (int a = 0; a < 3; ++a)
      if (!(p[a] >= clear && p[a] <= static_cast<double>(n[a] - 1) - clear)) return false;
    return true;
  };
  int whole = 0, cut = 0;
  for (int i = 0; i < 20000; ++i) {
    const glm::dvec3 a(u(rng) * (n[0] + 4) - 2, u(rng) * (n[1] + 4) - 2, u(rng) * (n[2] + 4) - 2);
    const glm::dvec3 d = glm::normalize(glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
    const double step = 0.05 + u(rng), len = 40 * u(rng);
    const SampleRun run = sampleRun(s, IndexRay{a, d}, 0.0, len, step, -1e9, 1e9);
    if (run.count <= 0) continue;
    const auto position = [&](int k) { return run.origin + (run.t0 + k * run.step) * run.direction; };
    for (int k = run.fastBegin; k < run.fastEnd; ++k) ASSERT_TRUE(within(position(k), 0.0)) << "run " << i << " sample " << k;
    if (run.fastBegin > 0) {
      ASSERT_FALSE(within(position(run.fastBegin - 1), 2e-3)) << "run " << i;
    }
    if (run.fastEnd < run.count) {
      ASSERT_FALSE(within(position(run.fastEnd), 2e-3)) << "run " << i;
    }
    if (within(position(0), 1e-3) && within(position(run.count - 1), 1e-3)) {
      ASSERT_TRUE(run.fast) << "run " << i;
      ++whole;
    } else {
      ++cut;
    }
  }
  EXPECT_GT(whole, 1000);
  EXPECT_GT(cut, 1000);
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
    // Through every vessel a pixel is named after the vessel holding its maximum, which the
    // refinement may move across a junction; the nearest rule keeps the names fixed.
    view.sampling.vessels = RayVessels::Nearest;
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

}  // namespace
}  // namespace tc
