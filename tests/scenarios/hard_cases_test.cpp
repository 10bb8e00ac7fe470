// The hard cases of DESIGN.md, one named test each: cameras inside the volume or a vessel,
// primitives across the near plane or behind the eye, extreme fields of view, vessels thinner
// than a tenth of a pixel or larger than the image, degenerate polylines, awkward voxel grids,
// tiny and huge images, non-finite voxels, trees outside the volume.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "model/input_error.h"
#include "render_fixtures.h"
#include "renderer/cast/block_mip.h"
#include "renderer/frame_renderer.h"
#include "renderer/reference_renderer.h"
#include "renderer/cast/selective_mip.h"
#include "renderer/cast/mip_kernels.h"
#include "renderer/sampling/volume_sampler.h"
#include "renderer/display.h"

namespace tc {
namespace {

using test::straight;
using test::treeOf;
using test::volumeOf;

// A bright tube of radius 2 mm along x through a 40 mm cube of 1 mm voxels.
Scene tubeScene(glm::dvec3 spacing = glm::dvec3(1.0), glm::dmat3 direction = glm::dmat3(1.0)) {
  Scene s;
  const std::array<std::int64_t, 3> n = {static_cast<std::int64_t>(std::lround(40 / spacing.x)),
                                         static_cast<std::int64_t>(std::lround(40 / spacing.y)),
                                         static_cast<std::int64_t>(std::lround(40 / spacing.z))};
  // Place the grid so that its box is [-20, 20]^3 in world whatever the direction.
  const glm::dvec3 half = 0.5 * glm::dvec3(n[0] - 1, n[1] - 1, n[2] - 1) * spacing;
  const glm::dvec3 origin = -(direction * half);
  s.volume = volumeOf(n, spacing, origin, direction, [](glm::dvec3 p) {
    const double r = std::hypot(p.y, p.z);
    return 100.0 + 1000.0 * std::exp(-r * r / 4.0) * (1.0 + 0.01 * p.x);
  });
  s.tree = treeOf({straight(7, {-16, 0, 0}, {16, 0, 0}, 17, 2.0)});
  return s;
}

std::uint64_t covered(const Frame& f) {
  std::uint64_t n = 0;
  for (std::int32_t v : f.vesselId) n += v >= 0;
  return n;
}

// A camera at `eye` looking at `focal`, superior up, near/far fitted to `scene`.
Camera lookAt(glm::dvec3 eye, glm::dvec3 focal, int w, int h, const Bounds& scene) {
  Camera c;
  c.position = eye;
  c.focalPoint = focal;
  c.viewUp = {0, 0, 1};
  c.width = w;
  c.height = h;
  c.clipTo(scene);
  return c;
}

Footprint projectOnce(const VesselTree& tree, const Camera& c) {
  TilePool pool(2);
  TubeProjector p;
  Footprint fp;
  p.project(tree, {}, c, {}, false, pool, fp);
  return fp;
}

// Renders the scene on both paths with this camera and hands each frame to `check`.
template <class Check>
void forBothPaths(const Scene& s, const Camera& c, Check&& check) {
  TilePool pool(2);
  FrameRenderer r(pool);
  for (RenderPath path : {RenderPath::Selective, RenderPath::Block}) {
    ViewSettings v;
    v.path = path;
    Frame f;
    r.render(s, {}, c, v, f);
    check(path, f);
  }
}

// The fast footprint equals the brute-force one for this camera.
void expectFootprintMatchesReference(const VesselTree& tree, const Camera& camera, TubeSettings o = {}) {
  TilePool pool(2);
  TubeProjector p;
  Footprint fast, ref;
  p.project(tree, {}, camera, o, false, pool, fast);
  referenceFootprint(tree, {}, camera, o, false, 1, pool, ref);
  EXPECT_EQ(fast.vessel, ref.vessel) << camera.toString();
  EXPECT_EQ(std::memcmp(fast.tIn.data(), ref.tIn.data(), fast.tIn.size() * 4), 0);
}

TEST(HardCases, EyeInsideTheVolume) {
  const Scene s = tubeScene();
  Camera c;
  c.position = {0, -6, 3};
  c.focalPoint = {10, 0, 0};
  c.viewUp = {0, 0, 1};
  c.width = c.height = 48;
  c.clipTo(s.tree.bounds(true));
  TilePool pool(2);
  FrameRenderer r(pool);
  ViewSettings v;
  v.path = RenderPath::Block;
  Frame f;
  r.render(s, {}, c, v, f);
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    ASSERT_FALSE(std::isnan(f.value[i])) << "every ray starts inside the box";
    EXPECT_GE(f.depthMm[i], c.nearMm);
  }
  v.path = RenderPath::Selective;
  r.render(s, {}, c, v, f);
  EXPECT_GT(covered(f), 0u);
}

TEST(HardCases, EyeInsideAVessel) {
  const Scene s = tubeScene();
  Camera c;
  c.position = {-10, 0.3, 0.2};  // inside the 2 mm tube, looking along it
  c.focalPoint = {10, 0.3, 0.2};
  c.viewUp = {0, 0, 1};
  c.viewAngleDeg = 60;
  c.width = c.height = 40;
  c.clipTo(s.tree.bounds(true));
  TilePool pool(2);
  TubeProjector p;
  Footprint fp;
  p.project(s.tree, {}, c, {}, false, pool, fp);
  const RayGenerator rays(c);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) {
      const std::size_t i = fp.index(x, y);
      ASSERT_EQ(fp.vessel[i], 0) << "every ray starts inside the vessel";
      EXPECT_FLOAT_EQ(fp.tIn[i], static_cast<float>(rays.nearT(rays.ray(x, y)))) << "entry at the near plane";
      EXPECT_GT(fp.tOut[i], fp.tIn[i]);
    }
  expectFootprintMatchesReference(s.tree, c);
  Frame f;
  FrameRenderer(pool).render(s, {}, c, {}, f);
  for (float v : f.value) EXPECT_FALSE(std::isnan(v));
}

TEST(HardCases, SphereAcrossTheNearPlane) {
  // One sphere (a vessel of one point) that the near plane cuts.
  const VesselTree tree = treeOf({{1, -1, -1, {{{0, 0, 0}, 5.0}}}});
  Camera c;
  c.position = {0, -20, 0};
  c.focalPoint = {0, 0, 0};
  c.viewUp = {0, 0, 1};
  c.viewAngleDeg = 90;
  c.width = c.height = 33;
  c.nearMm = 18.0;  // the plane y = -2 cuts the sphere (y from -5 to 5)
  c.farMm = 100;
  TilePool pool(1);
  TubeProjector p;
  Footprint fp;
  p.project(tree, {}, c, {}, false, pool, fp);
  const RayGenerator rays(c);
  const std::size_t centre = fp.index(16, 16);
  ASSERT_EQ(fp.vessel[centre], 0);
  EXPECT_NEAR(fp.tIn[centre], 18.0, 1e-4) << "clipped at the near plane";
  EXPECT_NEAR(fp.tOut[centre], 25.0, 1e-4);
  expectFootprintMatchesReference(tree, c);
}

TEST(HardCases, PrimitivesBehindTheEye) {
  // A vessel from behind the eye to in front of it, and one wholly behind.
  const VesselTree tree = treeOf({straight(1, {0, -40, 0}, {0, 10, 0}, 11, 1.0), straight(2, {5, -60, 0}, {5, -45, 0}, 4, 1.0)});
  Camera c;
  c.position = {0, -20, 3};
  c.focalPoint = {0, 0, 3};
  c.viewUp = {0, 0, 1};
  c.viewAngleDeg = 100;
  c.width = c.height = 41;
  c.nearMm = 0.5;
  c.farMm = 200;
  TilePool pool(2);
  TubeProjector p;
  Footprint fp;
  p.project(tree, {}, c, {}, false, pool, fp);
  bool sawOne = false;
  for (std::size_t i = 0; i < fp.vessel.size(); ++i) {
    EXPECT_NE(fp.vessel[i], 1) << "the vessel behind the eye is drawn";
    if (fp.vessel[i] == 0) {
      sawOne = true;
      EXPECT_GE(fp.tIn[i], 0.5f);
    }
  }
  EXPECT_TRUE(sawOne);
  expectFootprintMatchesReference(tree, c);
}

TEST(HardCases, FieldOfViewFrom1To120DegreesAndOrthographic) {
  const VesselTree tree = test::randomTree(5, 10);
  for (double fov : {1.0, 5.0, 20.0, 60.0, 120.0}) {
    Camera c = Camera::fitted(tree.bounds(true), 33, 12, fov < 10 ? 0.5 : 1.0, fov, 50, 40);
    expectFootprintMatchesReference(tree, c);
  }
  Camera ortho = Camera::fitted(tree.bounds(true), 70, -30, 1.0, 20, 50, 40, true);
  expectFootprintMatchesReference(tree, ortho);
  TilePool pool(1);
  TubeProjector p;
  Footprint fp;
  p.project(tree, {}, ortho, {}, false, pool, fp);
  EXPECT_GT(fp.coveredCount(), 50u);
}

TEST(HardCases, RadiusBelowATenthOfAPixel) {
  // A 0.001 mm vessel seen from 100 mm with 20 degrees over 100 pixels: ~0.003 px radius.
  const VesselTree tree = treeOf({straight(3, {-10, 0, -10}, {10, 0, 10}, 3, 0.001)});
  const Camera c = lookAt({0, -100, 0}, {0, 0, 0}, 100, 100, tree.bounds(true));
  const Footprint fp = projectOnce(tree, c);
  // At 100 mm a pixel is 2 * 100 tan(10 deg) / 100 = 0.35 mm: the 20 mm diagonal spans ~57
  // columns, and each must hold a covered pixel (no gaps).
  int x0 = 1000, x1 = -1;
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x)
      if (fp.vessel[fp.index(x, y)] == 0) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
      }
  ASSERT_LT(x0, x1);
  for (int x = x0; x <= x1; ++x) {
    bool any = false;
    for (int y = 0; y < c.height; ++y) any |= fp.vessel[fp.index(x, y)] == 0;
    EXPECT_TRUE(any) << "gap at column " << x;
  }
  EXPECT_GT(x1 - x0, 50);
  expectFootprintMatchesReference(tree, c);
}

TEST(HardCases, RadiusLargerThanTheImage) {
  const VesselTree tree = treeOf({straight(1, {-50, 0, 0}, {50, 0, 0}, 5, 30.0)});
  const Camera c = lookAt({0, -40, 0}, {0, 0, 0}, 30, 30, tree.bounds(true));
  EXPECT_EQ(projectOnce(tree, c).coveredCount(), 900u);
  expectFootprintMatchesReference(tree, c);
}

TEST(HardCases, ConsecutiveDuplicatePointsAndZeroLengthSegments) {
  auto withDuplicates = straight(1, {-10, 0, 0}, {10, 0, 0}, 5, 1.5);
  auto plain = withDuplicates;
  withDuplicates.points.insert(withDuplicates.points.begin() + 2, withDuplicates.points[2]);
  withDuplicates.points.insert(withDuplicates.points.begin() + 2, withDuplicates.points[2]);
  withDuplicates.points.push_back(withDuplicates.points.back());
  const VesselTree a = treeOf({plain}), b = treeOf({withDuplicates});
  const Camera c = Camera::fitted(a.bounds(true), 20, 30, 1.0, 20, 60, 60);
  TilePool pool(1);
  TubeProjector p;
  Footprint fa, fb;
  p.project(a, {}, c, {}, false, pool, fa);
  p.project(b, {}, c, {}, false, pool, fb);
  EXPECT_EQ(fa.vessel, fb.vessel);
  for (std::size_t i = 0; i < fa.tIn.size(); ++i)
    if (fa.vessel[i] >= 0) {
      EXPECT_NEAR(fa.tIn[i], fb.tIn[i], 1e-4);
      EXPECT_NEAR(fa.tOut[i], fb.tOut[i], 1e-4);
    }
  // A vessel that is one point repeated is a sphere.
  const VesselTree dot = treeOf({{1, -1, -1, {{{0, 0, 0}, 2.0}, {{0, 0, 0}, 2.0}, {{0, 0, 0}, 2.0}}}});
  Footprint fd;
  p.project(dot, {}, Camera::fitted(dot.bounds(true), 0, 0, 1.0, 20, 40, 40), {}, false, pool, fd);
  EXPECT_GT(fd.coveredCount(), 100u);
}

TEST(HardCases, RadiusZeroOrNaNIsRejectedAtLoad) {
  for (double r : {0.0, -1.0, std::nan(""), static_cast<double>(INFINITY)}) {
    VesselTreeBuilder b;
    const TubePoint pts[] = {{{0, 0, 0}, 1.0}, {{1, 0, 0}, r}};
    b.addVessel(1, -1, -1, pts);
    EXPECT_THROW(std::move(b).build(), InputError) << "radius " << r;
  }
  VesselTreeBuilder b;
  const TubePoint pts[] = {{{0, std::nan(""), 0}, 1.0}};
  b.addVessel(1, -1, -1, pts);
  EXPECT_THROW(std::move(b).build(), InputError);
}

// The same world scene on different voxel grids renders (nearly) the same MIP.
void expectSameMip(const Scene& a, const Scene& b, double tolerance) {
  const Camera c = Camera::fitted(a.tree.bounds(true), 25, 35, 1.0, 20, 48, 48);
  TilePool pool(2);
  FrameRenderer ra(pool), rb(pool);
  ViewSettings v;
  v.tubes.margin = 1.5;  // 3 mm: still inside the 40 mm box
  Frame fa, fb;
  ra.render(a, {}, c, v, fa);
  rb.render(b, {}, c, v, fb);
  EXPECT_EQ(fa.vesselId, fb.vesselId);
  int n = 0;
  for (std::size_t i = 0; i < fa.value.size(); ++i) {
    if (fa.vesselId[i] < 0) continue;
    ASSERT_FALSE(std::isnan(fa.value[i]));
    ASSERT_FALSE(std::isnan(fb.value[i]));
    EXPECT_NEAR(a.volume.toValue(fa.value[i]), b.volume.toValue(fb.value[i]), tolerance) << "pixel " << i;
    ++n;
  }
  EXPECT_GT(n, 100);
}

TEST(HardCases, AnisotropicSpacing) {
  const Scene iso = tubeScene(glm::dvec3(0.5));
  const Scene aniso = tubeScene(glm::dvec3(0.4, 0.4, 3.0 * 40.0 / 39.0 * 0.975));
  // A 3 mm slice spacing blurs the 2 mm Gaussian along z: compare loosely, and check the step
  // follows the finest spacing.
  expectSameMip(iso, aniso, 250.0);
  const VolumeSampler s(aniso.volume);
  EXPECT_NEAR(s.minSpacingMm(), 0.4, 1e-12);
}

TEST(HardCases, FlippedAndObliqueDirectionCosines) {
  const Scene plain = tubeScene();
  const glm::dmat3 flipped(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
  const double a = 0.5;
  const glm::dmat3 oblique(glm::dvec3(std::cos(a), std::sin(a), 0), glm::dvec3(-std::sin(a), std::cos(a), 0), glm::dvec3(0, 0, 1));
  expectSameMip(plain, tubeScene(glm::dvec3(1.0), flipped), 1.0);
  // Rotated voxels resample the 2 mm Gaussian differently: a few percent of its peak.
  expectSameMip(tubeScene(glm::dvec3(0.5)), tubeScene(glm::dvec3(0.5), oblique), 40.0);
}

TEST(HardCases, OneVoxelVolume) {
  Scene s;
  s.volume = volumeOf({1, 1, 1}, glm::dvec3(2.0), glm::dvec3(0.0), glm::dmat3(1.0), [](glm::dvec3) { return 321.0; });
  s.tree = treeOf({straight(1, {-0.5, 0, 0}, {0.5, 0, 0}, 2, 0.5)});
  const Camera c = Camera::fitted(s.tree.bounds(true), 0, 0, 1.0, 20, 16, 16);
  forBothPaths(s, c, [&](RenderPath, const Frame& f) {
    int n = 0;
    for (float x : f.value)
      if (!std::isnan(x)) {
        EXPECT_EQ(s.volume.toValue(x), 321.0);
        ++n;
      }
    EXPECT_GT(n, 0);
  });
}

TEST(HardCases, Image1x1And4096x4096) {
  const Scene s = tubeScene();
  TilePool pool(2);
  FrameRenderer r(pool);
  Camera one = Camera::fitted(s.tree.bounds(true), 0, 0, 1.0, 20, 1, 1);
  Frame f;
  r.render(s, {}, one, {}, f);
  EXPECT_EQ(f.vesselId[0], 7) << "the centre pixel sees the tube";
  Camera huge = Camera::fitted(s.tree.bounds(true), 10, 10, 1.0, 20, 4096, 4096);
  r.render(s, {}, huge, {}, f);
  ASSERT_EQ(f.value.size(), 4096u * 4096u);
  // Against the reference on every 64th pixel in x and y.
  Footprint ref;
  referenceFootprint(s.tree, {}, huge, {}, false, 64, pool, ref);
  const Footprint& fast = r.footprint();
  for (int y = 0; y < 4096; y += 64)
    for (int x = 0; x < 4096; x += 64) EXPECT_EQ(fast.vessel[fast.index(x, y)], ref.vessel[ref.index(x, y)]) << x << "," << y;
}

TEST(HardCases, NaNAndInfVoxels) {
  Scene s = tubeScene();
  // Rebuild the volume from float data holding NaN and +-Inf, as a loader would.
  const std::uint64_t count = s.volume.voxelCount();
  auto* buffer = static_cast<float*>(allocateConversionBuffer(ElementType::Float32, count));
  for (std::uint64_t i = 0; i < count; ++i) buffer[i] = static_cast<float>(s.volume.stored()[i]);
  buffer[count / 2] = NAN;
  buffer[count / 2 + 1] = INFINITY;
  buffer[count / 2 + 2] = -INFINITY;
  Volume v;
  v.dims = s.volume.dims;
  v.spacingMm = s.volume.spacingMm;
  v.originMm = s.volume.originMm;
  adoptAndQuantize(v, buffer, ElementType::Float32, count);
  EXPECT_EQ(v.nonFiniteCount, 3u);
  s.volume = std::move(v);
  const Camera c = Camera::fitted(s.tree.bounds(true), 0, 90, 1.0, 20, 40, 40);
  forBothPaths(s, c, [](RenderPath, const Frame& f) {
    for (std::size_t i = 0; i < f.value.size(); ++i) {
      EXPECT_FALSE(std::isinf(f.value[i]));
      if (f.vesselId[i] >= 0) {
        EXPECT_TRUE(std::isfinite(f.value[i])) << "pixel " << i;
      }
    }
  });
}

TEST(HardCases, TreePartlyAndWhollyOutsideTheVolume) {
  Scene s = tubeScene();
  // One vessel from inside to 30 mm outside the box, one wholly outside.
  s.tree = treeOf({straight(1, {0, 0, 0}, {50, 0, 0}, 11, 2.0), straight(2, {0, 40, 12}, {0, 60, 12}, 5, 2.0)});
  TilePool pool(2);
  FrameRenderer r(pool);
  const Camera c = Camera::fitted(s.tree.bounds(true), 0, 0, 1.0, 20, 80, 80);
  Frame f;
  r.render(s, {}, c, {}, f);
  int inside = 0, outside = 0, second = 0;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    if (f.vesselId[i] < 0) continue;
    if (f.vesselId[i] == 2) ++second;
    if (std::isnan(f.value[i])) ++outside;
    else ++inside;
  }
  EXPECT_GT(inside, 0);
  EXPECT_GT(outside, 0) << "parts outside the volume keep their ids but have no value";
  EXPECT_GT(second, 0) << "a vessel wholly outside can still be seen and picked";
  DisplayOptions d;
  const auto rgb = displayFrame(f, d);
  EXPECT_EQ(rgb.size(), f.value.size() * 3);
  TilePool two(2);
  EXPECT_EQ(displayFrame(f, d, &two), rgb) << "rows in parallel give the same bytes";
}

}  // namespace
}  // namespace tc
