// The defining properties of each rendering mode: CVP against MIP and against the
// first local maximum; MIDA at its ends; peeling with no layer; loopback on a hollow sphere and
// a thin wall; DVR against the closed form of a slab; opacity correction across steps;
// selective DVR through all intervals against block DVR restricted to the solids;
// pre-integration against post-classification at large steps.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "model/vessel_histogram.h"
#include "renderer/modes/compositing.h"
#include "renderer/cast/composite_cast.h"
#include "renderer/frame_renderer.h"
#include "renderer/reference_renderer.h"
#include "model/transfer_presets.h"
#include "renderer/view_defaults.h"
#include "render_fixtures.h"

namespace tc {
namespace {

using test::smallPhantom;

std::shared_ptr<const TransferFunction> phantomFunction() {
  static const auto tf = std::make_shared<const TransferFunction>(defaultTransferFunction(smallPhantom().volume, smallPhantom().tree));
  return tf;
}

Frame renderWith(const Scene& s, const Camera& cam, RenderPath path, ModeSettings mode, double step = 0.5) {
  TilePool pool(2);
  FrameRenderer r(pool);
  ViewSettings v;
  v.path = path;
  v.sampling.stepVoxels = step;
  v.mode = std::move(mode);
  v.sampling.refinePeak = false;  // the plain MIP's samples alone: what the compositing accumulators see
  Frame f;
  r.render(s, {}, cam, v, f);
  return f;
}

// MIP through every layer of the footprint (the plain selective MIP casts the front interval
// only): what CVP and MIDA see.
Frame allLayersMip(const Scene& s, const Camera& cam, double step = 0.5) {
  TilePool pool(2);
  TubeProjector projector;
  Footprint fp;
  TubeSettings fo;
  fo.simplifyTolerance = kDefaultSimplifyTolerance;
  projector.project(s.tree, {}, cam, fo, true, pool, fp);
  const ModeSettings mip;
  const CompositeSetup setup{mip, deriveModeConstants(s.volume, mip), nullptr};
  Frame f;
  castSelectiveComposite(s.volume, s.tree, fp, cam, setup, step, pool, f);
  return f;
}

ModeSettings modeOf(Compositing c) {
  ModeSettings m;
  m.compositing = c;
  m.transferFunction = phantomFunction();
  return m;
}

Camera phantomCamera(int size = 96) { return defaultCamera(smallPhantom(), 30, 20, 1.0, 20, size, size); }

// --- CVP ---------------------------------------------------------------------------------

float cvpOf(const std::vector<float>& ray, float threshold) {
  CvpAccumulator a;
  a.threshold = threshold;
  for (std::size_t k = 0; k < ray.size(); ++k)
    if (!a.add(ray[k], static_cast<double>(k), 1.0, SamplePoint{})) break;
  return a.best;
}

TEST(Cvp, FirstLocalMaximumAboveTheThresholdOnSyntheticRays) {
  EXPECT_EQ(cvpOf({1, 2, 3, 2, 5, 7, 6, 9}, 4), 7);    // the dip below 4 does not count; 7 is the first peak above it
  EXPECT_EQ(cvpOf({1, 8, 2, 3, 9}, 4), 8);             // a later, higher maximum is not taken
  EXPECT_EQ(cvpOf({1, 5, 5, 5, 4, 9}, 4), 5);          // a plateau is one maximum
  EXPECT_EQ(cvpOf({1, 2, 3, 2, 1}, 4), 3);             // nothing reaches the threshold: the maximum
  EXPECT_EQ(cvpOf({6, 5, 9}, 4), 6);                   // a maximum at the ray's start
  EXPECT_EQ(cvpOf({1, 3, 4.5f}, 4), 4.5f);             // a maximum at the ray's end
}

TEST(Cvp, NeverExceedsMipAndIsCloser) {
  const Scene& s = smallPhantom();
  const Camera cam = phantomCamera();
  for (RenderPath path : {RenderPath::Selective, RenderPath::Block}) {
    ModeSettings cvp = modeOf(Compositing::Cvp);
    cvp.cvpFraction = 0.3;
    // Same samples: in the selective path, MIP through the same layers.
    const Frame a = path == RenderPath::Selective ? allLayersMip(s, cam) : renderWith(s, cam, path, modeOf(Compositing::Mip));
    const Frame b = renderWith(s, cam, path, cvp);
    int lower = 0, compared = 0;
    for (std::size_t i = 0; i < a.value.size(); ++i) {
      ASSERT_EQ(std::isnan(a.value[i]), std::isnan(b.value[i])) << i;
      if (std::isnan(a.value[i])) continue;
      ++compared;
      ASSERT_LE(b.value[i], a.value[i]) << i;
      if (b.value[i] < a.value[i]) {
        ++lower;
        EXPECT_LE(b.depthMm[i], a.depthMm[i]) << "a CVP below the MIP stops before the MIP's sample";
      }
    }
    EXPECT_GT(compared, 500);
    EXPECT_GT(lower, 0) << "the phantom has rays whose first vessel is not their brightest";
  }
}

// --- MIDA and peeling ----------------------------------------------------------------------

void expectSameFrames(const Frame& a, const Frame& b, float tol, const char* what) {
  ASSERT_EQ(a.value.size(), b.value.size());
  for (std::size_t i = 0; i < a.value.size(); ++i) {
    ASSERT_EQ(std::isnan(a.value[i]), std::isnan(b.value[i])) << what << " pixel " << i;
    if (!std::isnan(a.value[i])) {
      ASSERT_NEAR(a.value[i], b.value[i], tol) << what << " pixel " << i;
    }
    if (a.hasColour() && b.hasColour()) {
      for (int k = 0; k < 4; ++k) ASSERT_NEAR(a.rgba[4 * i + k], b.rgba[4 * i + k], tol * 1e-3f) << what << " pixel " << i << " channel " << k;
    }
  }
}

TEST(Mida, GammaMinusOneIsDvrAndOneIsMip) {
  const Scene& s = smallPhantom();
  const Camera cam = phantomCamera();
  for (RenderPath path : {RenderPath::Selective, RenderPath::Block}) {
    ModeSettings mida = modeOf(Compositing::Mida);
    mida.midaGamma = -1;
    expectSameFrames(renderWith(s, cam, path, mida), renderWith(s, cam, path, modeOf(Compositing::Dvr)), 0.0f, "mida -1 vs dvr");
    mida.midaGamma = 1;
    const Frame m = renderWith(s, cam, path, mida);
    const Frame p = path == RenderPath::Selective ? allLayersMip(s, cam) : renderWith(s, cam, path, modeOf(Compositing::Mip));
    const Classifier cls(*phantomFunction(), s.volume, 1, 1, false);
    int lit = 0;
    for (std::size_t i = 0; i < m.value.size(); ++i) {
      ASSERT_EQ(std::isnan(m.value[i]), std::isnan(p.value[i])) << i;
      if (std::isnan(p.value[i])) continue;
      ASSERT_EQ(m.value[i], p.value[i]) << "value at " << i;
      ASSERT_EQ(m.depthMm[i], p.depthMm[i]) << "depth at " << i;
      const float a = cls.rawOpacity(p.value[i]);
      EXPECT_NEAR(m.rgba[4 * i + 3], a, 1e-6f) << "opacity of the classified maximum at " << i;
      lit += a > 0;
    }
    EXPECT_GT(lit, 100);
  }
}

TEST(Mida, ZeroShowsWhatDvrHides) {
  // MIDA lets a bright sample behind faint ones through: its image differs from DVR's and
  // from the MIP's.
  const Scene& s = smallPhantom();
  const Camera cam = phantomCamera();
  ModeSettings mida = modeOf(Compositing::Mida);
  const Frame m = renderWith(s, cam, RenderPath::Block, mida);
  const Frame d = renderWith(s, cam, RenderPath::Block, modeOf(Compositing::Dvr));
  double diff = 0;
  for (std::size_t i = 0; i < m.rgba.size(); ++i) diff += std::abs(m.rgba[i] - d.rgba[i]);
  EXPECT_GT(diff / static_cast<double>(m.rgba.size()), 1e-4);
}

TEST(Peel, NoLayerIsDvr) {
  const Scene& s = smallPhantom();
  const Camera cam = phantomCamera();
  for (RenderPath path : {RenderPath::Selective, RenderPath::Block}) {
    ModeSettings peel = modeOf(Compositing::Peel);
    peel.peelLayers = 0;
    expectSameFrames(renderWith(s, cam, path, peel), renderWith(s, cam, path, modeOf(Compositing::Dvr)), 0.0f, "peel 0 vs dvr");
  }
}

TEST(Peel, LayersRemoveTheFrontVessel) {
  // Two parallel vessels one behind the other; the automatic function makes each vessel two
  // layers (its near and far wall, with faint blood between). Peeling two layers leaves the
  // back vessel alone (its most visible sample is behind the front vessel); one layer is between.
  const VesselTree tree = test::treeOf({test::straight(1, {-10, -4, 0}, {10, -4, 0}, 11, 2.0), test::straight(2, {-10, 6, 0}, {10, 6, 0}, 11, 2.0)});
  Scene s;
  s.tree = tree;
  AngiogramStyle style;
  style.noiseSigma = 0;
  s.volume = volumeAround(s.tree, 0.5, 4.0);
  rasterizeAngiogram(s.volume, s.tree, style);
  Camera cam = defaultCamera(s, 0, 0, 1.0, 20, 64, 64);
  cam.position = glm::dvec3(0, -80, 0);  // looking along +y: vessel 1 (y = -4) is in front
  cam.focalPoint = glm::dvec3(0, 0, 0);
  cam.viewUp = glm::dvec3(0, 0, 1);
  cam.clipTo(sceneBounds(s));
  ModeSettings dvr;
  dvr.compositing = Compositing::Dvr;
  dvr.transferFunction = std::make_shared<const TransferFunction>(defaultTransferFunction(s.volume, s.tree));
  ModeSettings peel = dvr;
  peel.compositing = Compositing::Peel;
  for (RenderPath path : {RenderPath::Selective, RenderPath::Block}) {
    peel.peelLayers = 1;
    const Frame d = renderWith(s, cam, path, dvr), p1 = renderWith(s, cam, path, peel);
    peel.peelLayers = 2;
    const Frame p2 = renderWith(s, cam, path, peel);
    peel.peelLayers = 4;
    const Frame p4 = renderWith(s, cam, path, peel);
    const std::size_t c = d.index(32, 32);
    ASSERT_FALSE(std::isnan(p2.depthMm[c]));
    EXPECT_GT(p2.depthMm[c], 82.0) << "two layers peeled: the back vessel";
    EXPECT_LE(p1.rgba[4 * c + 3], d.rgba[4 * c + 3] + 1e-6f);
    EXPECT_LT(p2.rgba[4 * c + 3], d.rgba[4 * c + 3] - 0.05f);
    EXPECT_EQ(p4.rgba[4 * c + 3], 0.0f) << "all four walls peeled";
  }
}

// --- loopback --------------------------------------------------------------------------------

// A hollow sphere: a bright shell of `thicknessMm` at radius 8 mm in a dark 24 mm cube.
Scene hollowSphere(double thicknessMm) {
  Scene s;
  s.volume = test::volumeOf({49, 49, 49}, glm::dvec3(0.5), glm::dvec3(-12), glm::dmat3(1.0), [&](glm::dvec3 w) {
    const double r = glm::length(w);
    return std::abs(r - 8.0) <= 0.5 * thicknessMm ? 1000.0 : 100.0;
  });
  return s;
}

Camera sphereCamera() {
  Camera c;
  c.position = glm::dvec3(0, 0, -60);
  c.focalPoint = glm::dvec3(0.0);
  c.viewUp = glm::dvec3(0, 1, 0);
  c.viewAngleDeg = 20;
  c.width = c.height = 48;
  c.nearMm = 1;
  c.farMm = 200;
  return c;
}

TEST(Loopback, HollowSphereShowsOnlyTheFarWall) {
  // The structure is the solid ball (a mask volume, like a vessel segmentation); the image is
  // its 2 mm shell. Loopback by the shell's thickness renders the far wall only.
  const Scene s = hollowSphere(2.0);
  ModeSettings mip;
  mip.loopback.enabled = true;
  mip.loopback.distanceMm = 2.0;
  mip.loopback.minThicknessMm = 1.0;  // the mask's voxel staircase flickers where rays graze it
  mip.loopback.mask = std::make_shared<const Volume>(
      test::volumeOf({49, 49, 49}, glm::dvec3(0.5), glm::dvec3(-12), glm::dmat3(1.0), [](glm::dvec3 w) { return glm::length(w) <= 9.0 ? 1.0 : 0.0; }));
  const Frame plain = renderWith(s, sphereCamera(), RenderPath::Block, ModeSettings{});
  const Frame culled = renderWith(s, sphereCamera(), RenderPath::Block, mip);
  const std::size_t c = plain.index(24, 24);
  // Without culling the first maximum is on the near wall (z = -8, 52 mm away); with it, on the far one (68 mm).
  EXPECT_NEAR(plain.depthMm[c], 52.0, 1.5);
  EXPECT_NEAR(culled.depthMm[c], 68.0, 1.5);
  EXPECT_NEAR(culled.value[c], plain.value[c], 1.0);
  // Over the whole disc, no bright sample comes from the near half (before the depth of the
  // sphere's centre along the ray, less a voxel where rays graze the silhouette).
  int far = 0;
  const RayGenerator rays(sphereCamera());
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const std::size_t i = culled.index(x, y);
      if (std::isnan(culled.value[i]) || culled.value[i] <= s.volume.toStored(900)) continue;
      const Ray ray = rays.ray(x, y);
      EXPECT_GT(culled.depthMm[i], glm::dot(-ray.origin, ray.direction) - 1.0) << "pixel " << x << "," << y;
      ++far;
    }
  EXPECT_GT(far, 100);
  // With the shell's own intensity as the structure (threshold), each wall is a structure: the
  // first one seen is the near wall, whose inner side is what loopback shows.
  ModeSettings byThreshold;
  byThreshold.loopback.enabled = true;
  byThreshold.loopback.distanceMm = 1.0;
  byThreshold.loopback.thresholdValue = 500;
  const Frame inner = renderWith(s, sphereCamera(), RenderPath::Block, byThreshold);
  EXPECT_NEAR(inner.depthMm[c], 53.0, 1.0);
  // DVR with loopback: the most visible sample is on the far wall too.
  ModeSettings dvr;
  dvr.compositing = Compositing::Dvr;
  TransferFunction tf;
  tf.points = {{400, {1, 1, 1}, 0.0f}, {900, {1, 1, 1}, 0.6f}};
  dvr.transferFunction = std::make_shared<const TransferFunction>(tf);
  dvr.loopback = mip.loopback;
  const Frame d = renderWith(s, sphereCamera(), RenderPath::Block, dvr);
  EXPECT_NEAR(d.depthMm[c], 68.0, 1.5);
  EXPECT_GT(d.rgba[4 * c + 3], 0.3f);
}

TEST(Loopback, WallThinnerThanTheMinimumDisappears) {
  const Scene s = hollowSphere(1.0);
  ModeSettings m;
  m.loopback.enabled = true;
  m.loopback.thresholdValue = 500;
  m.loopback.minThicknessMm = 3.0;  // both walls are about 1 mm along the central ray
  const Frame f = renderWith(s, sphereCamera(), RenderPath::Block, m);
  const std::size_t c = f.index(24, 24);
  EXPECT_TRUE(std::isnan(f.value[c]) || f.value[c] < s.volume.toStored(200)) << f.value[c];
  // Below the minimum the near wall is kept, and its inner side is what shows.
  m.loopback.minThicknessMm = 0.5;
  const Frame g = renderWith(s, sphereCamera(), RenderPath::Block, m);
  EXPECT_GT(g.value[c], s.volume.toStored(900));
  EXPECT_NEAR(g.depthMm[c], 52.0, 1.0);
}

TEST(Loopback, SelectiveCastsOnlyTheBackOfTheFirstVessel) {
  const Scene& s = smallPhantom();
  const Camera cam = phantomCamera();
  TilePool pool(2);
  FrameRenderer r(pool);
  ViewSettings v;
  v.mode.loopback.enabled = true;
  v.mode.loopback.distanceMm = 0.5;
  Frame f;
  r.render(s, {}, cam, v, f);
  const Footprint& fp = r.footprint();
  int checked = 0;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    if (fp.vessel[i] < 0 || std::isnan(f.depthMm[i]) || fp.intervals(i).size() != 1) continue;
    const float out = fp.intervals(i)[0].tOut;
    EXPECT_GE(f.depthMm[i], out - 0.5f - 1e-3f) << i;
    EXPECT_LE(f.depthMm[i], out + 1e-3f) << i;
    ++checked;
  }
  EXPECT_GT(checked, 300);
  // A minimum thickness above every vessel's diameter culls them all.
  v.mode.loopback.minThicknessMm = 100;
  r.render(s, {}, cam, v, f);
  for (float x : f.value) EXPECT_TRUE(std::isnan(x));
}

// --- DVR -------------------------------------------------------------------------------------

TEST(Dvr, ConstantSlabMatchesTheClosedForm) {
  // A 20 mm slab of constant value seen head-on (orthographic): opacity 1 - exp(-tau L), with
  // tau from the function's opacity per reference length (the 0.5 mm spacing).
  Scene s;
  s.volume = test::volumeOf({40, 40, 40}, glm::dvec3(0.5), glm::dvec3(-9.75), glm::dmat3(1.0), [](glm::dvec3) { return 1000.0; });
  const double a = 0.05;
  TransferFunction tf;
  tf.points = {{0, {1, 0.5, 0.25}, static_cast<float>(a)}, {2000, {1, 0.5, 0.25}, static_cast<float>(a)}};
  ModeSettings m;
  m.compositing = Compositing::Dvr;
  m.transferFunction = std::make_shared<const TransferFunction>(tf);
  m.earlyTermination = 1.0;
  Camera cam = sphereCamera();
  cam.parallel = true;
  cam.parallelScale = 5;
  const double tau = -std::log(1 - a) / 0.5, L = 20.0;
  const double expected = 1 - std::exp(-tau * L);
  for (double step : {0.5, 0.25, 1.0 / 3.0}) {
    const Frame f = renderWith(s, cam, RenderPath::Block, m, step);
    const std::size_t c = f.index(24, 24);
    EXPECT_NEAR(f.rgba[4 * c + 3], expected, 0.005 * expected) << "step " << step;
    EXPECT_NEAR(f.rgba[4 * c + 0], expected, 0.005 * expected) << "red, premultiplied";
    EXPECT_NEAR(f.rgba[4 * c + 1], 0.5 * expected, 0.005 * expected);
  }
}

double meanColourDifference(const Frame& a, const Frame& b, double* maxDiff = nullptr) {
  double sum = 0, worst = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.value.size(); ++i) {
    if (!(a.rgba[4 * i + 3] > 0) && !(b.rgba[4 * i + 3] > 0)) continue;
    for (int k = 0; k < 4; ++k) {
      const double d = std::abs(a.rgba[4 * i + k] - b.rgba[4 * i + k]);
      sum += d;
      worst = std::max(worst, d);
    }
    n += 4;
  }
  if (maxDiff) *maxDiff = worst;
  return n ? sum / static_cast<double>(n) : 0.0;
}

TEST(Dvr, OpacityCorrectionKeepsTheImageWhenTheStepHalves) {
  // A smooth function (tissue to blood), so that what changes with the step is the opacity per
  // sample, not which narrow features the samples catch: corrected, the image stays within 1 %;
  // uncorrected (the same per-sample opacity at half the step) it would nearly double.
  const Scene& s = smallPhantom();
  const Camera cam = phantomCamera();
  TransferFunction tf;
  tf.points = {{300, {1, 0.4f, 0.3f}, 0.0f}, {1700, {1, 0.9f, 0.8f}, 0.2f}};
  ModeSettings m;
  m.compositing = Compositing::Dvr;
  m.transferFunction = std::make_shared<const TransferFunction>(tf);
  for (RenderPath path : {RenderPath::Selective, RenderPath::Block}) {
    const Frame a = renderWith(s, cam, path, m, 0.5);
    const Frame b = renderWith(s, cam, path, m, 0.25);
    double worst = 0;
    EXPECT_LT(meanColourDifference(a, b, &worst), 0.01) << "worst channel difference " << worst;
  }
}

TEST(Dvr, SelectiveThroughAllIntervalsEqualsBlockRestrictedToTheSolids) {
  // Block DVR where a sample counts only inside a solid (brute force over all cones), against
  // the selective cast through the footprint's layers, both at a fine step. Vessels are wider
  // than a pixel here: the thin-vessel rule (which covers pixels the solid misses) stays out.
  Scene s;
  s.tree = test::randomTree(7, 12, 1.0, 3.0);
  s.volume = volumeAround(s.tree, 0.5, 3.0);
  rasterizeAngiogram(s.volume, s.tree, AngiogramStyle{});
  const Camera cam = defaultCamera(s, 30, 20, 1.0, 20, 64, 64);
  const double stepVoxels = 0.125;
  ModeSettings m = modeOf(Compositing::Dvr);
  m.transferFunction = std::make_shared<const TransferFunction>(defaultTransferFunction(s.volume, s.tree));
  const Frame sel = renderWith(s, cam, RenderPath::Selective, m, stepVoxels);

  const TubeSolids solids = buildTubeSolids(s.tree, {}, TubeSettings{});
  const VolumeSampler sampler(s.volume);
  const double stepMm = stepVoxels * sampler.minSpacingMm();
  const Classifier cls(*m.transferFunction, s.volume, stepMm, sampler.minSpacingMm(), false);
  ColourContext cc;
  cc.classifier = &cls;
  cc.stepMm = stepMm;
  const RayGenerator rays(cam);
  double sum = 0, worst = 0;
  int compared = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const Ray ray = rays.ray(x, y);
      const IndexRay r = sampler.toIndex(ray);
      double t0 = rays.nearT(ray), t1 = 1e300;
      DvrAccumulator acc;
      acc.c = &cc;
      if (VolumeSampler::clipToBox(r, sampler.boxLo(), sampler.boxHi(), t0, t1)) {
        bool wasInside = false;
        for (double t = t0 + 0.5 * stepMm; t < t1; t += stepMm) {
          const glm::dvec3 w = ray.origin + t * ray.direction;
          bool inside = false;
          for (const RoundCone& cone : solids.cones)
            if (glm::distance(w, cone.boundCentre) <= cone.boundRadius && cone.contains(w)) {
              inside = true;
              break;
            }
          if (!inside) {
            if (wasInside) acc.gap();
            wasInside = false;
            continue;
          }
          wasInside = true;
          const glm::dvec3 p = r.origin + t * r.direction;
          if (!acc.add(sampler.sample(p), t, stepMm, SamplePoint{&sampler, p})) break;
        }
      }
      const std::size_t i = sel.index(x, y);
      const double d = std::abs(acc.a - sel.rgba[4 * i + 3]);
      sum += d;
      worst = std::max(worst, d);
      compared += acc.a > 0 || sel.rgba[4 * i + 3] > 0;
    }
  EXPECT_GT(compared, 100);
  EXPECT_LT(sum / std::max(1, compared), 0.005) << "mean opacity difference";
  EXPECT_LT(worst, 0.08) << "worst opacity difference (a ray grazing a solid's edge)";
}

TEST(Dvr, ShadingAndTwoDimensionalFunctionsRender) {
  const Scene& s = smallPhantom();
  const Camera cam = phantomCamera(64);
  ModeSettings shaded = modeOf(Compositing::Dvr);
  shaded.shading = true;
  const Frame a = renderWith(s, cam, RenderPath::Selective, shaded), b = renderWith(s, cam, RenderPath::Selective, modeOf(Compositing::Dvr));
  EXPECT_GT(meanColourDifference(a, b), 1e-3) << "shading changes the colours";
  TransferFunction tf2;
  tf2.kind = TransferFunction::Kind::TwoD;
  Widget2D w;
  w.shape = WidgetShape::Trapezoid;
  w.valueLo = 600, w.valueHi = 1800, w.topLo = 900, w.topHi = 1500, w.gradientLo = 0, w.gradientHi = 1e6;
  w.opacity = 0.3f;
  tf2.widgets = {w};
  ModeSettings two = modeOf(Compositing::Dvr);
  two.transferFunction = std::make_shared<const TransferFunction>(tf2);
  const Frame c = renderWith(s, cam, RenderPath::Block, two);
  float maxA = 0;
  for (std::size_t i = 0; i < c.value.size(); ++i) maxA = std::max(maxA, c.rgba[4 * i + 3]);
  EXPECT_GT(maxA, 0.5f);
  // A widget limited to low gradients hides the vessels' rims: less opacity overall.
  w.gradientHi = 50;
  tf2.widgets = {w};
  two.transferFunction = std::make_shared<const TransferFunction>(tf2);
  const Frame d = renderWith(s, cam, RenderPath::Block, two);
  double sumC = 0, sumD = 0;
  for (std::size_t i = 0; i < c.value.size(); ++i) sumC += c.rgba[4 * i + 3], sumD += d.rgba[4 * i + 3];
  EXPECT_LT(sumD, 0.9 * sumC);
}

// --- pre-integration -------------------------------------------------------------------------

TEST(PreIntegration, BeatsPostClassificationAtLargeSteps) {
  // A narrow opacity peak (the wall's rim): at steps 1 and 2 post-classification misses it
  // on many rays; pre-integration integrates it between the samples (about half the error at
  // step 1, 0.6 of it at step 2, where the data itself is no longer linear between samples).
  const Scene& s = smallPhantom();
  const Camera cam = phantomCamera(64);
  TransferFunction tf;
  tf.points = {{700, {1, 0.8f, 0.6f}, 0.0f}, {760, {1, 0.8f, 0.6f}, 0.5f}, {820, {1, 0.8f, 0.6f}, 0.0f}};
  ModeSettings post;
  post.compositing = Compositing::Dvr;
  post.transferFunction = std::make_shared<const TransferFunction>(tf);
  ModeSettings pre = post;
  pre.preIntegrated = true;
  const Frame ref = renderWith(s, cam, RenderPath::Block, post, 1.0 / 16.0);
  for (double step : {1.0, 2.0}) {
    const double ePost = meanColourDifference(renderWith(s, cam, RenderPath::Block, post, step), ref);
    const double ePre = meanColourDifference(renderWith(s, cam, RenderPath::Block, pre, step), ref);
    EXPECT_LT(ePre, 0.7 * ePost) << "step " << step << ": pre-integrated " << ePre << ", post-classified " << ePost;
  }
  // At a fine step both agree with the reference.
  EXPECT_LT(meanColourDifference(renderWith(s, cam, RenderPath::Block, pre, 0.125), ref), 0.01);
}

TEST(PreIntegration, ConstantSegmentsMatchPostClassification) {
  const Scene& s = smallPhantom();
  const Classifier post(*phantomFunction(), s.volume, 0.4, 0.8, false), pre(*phantomFunction(), s.volume, 0.4, 0.8, true);
  for (float v = s.volume.storedMin; v <= s.volume.storedMax; v += 97.0f) {
    const SampleColour a = post.at(v), b = pre.segment(v, v);
    EXPECT_NEAR(b.a, a.a, 0.01f) << v;
    EXPECT_NEAR(b.r, a.r * a.a, 0.01f) << v;
  }
}

// --- determinism ------------------------------------------------------------------------------

TEST(Modes, SameImageForAnyThreadCountAndTile) {
  const Scene& s = smallPhantom();
  const Camera cam = phantomCamera(80);
  for (Compositing c : {Compositing::Cvp, Compositing::Dvr, Compositing::Mida, Compositing::Peel})
    for (RenderPath path : {RenderPath::Selective, RenderPath::Block}) {
      ViewSettings v;
      v.path = path;
      v.mode = modeOf(c);
      v.mode.loopback.enabled = c == Compositing::Dvr;
      Frame a, b;
      TilePool one(1), three(3);
      FrameRenderer ra(one), rb(three);
      ra.render(s, {}, cam, v, a);
      three.setTileSize(7);
      rb.render(s, {}, cam, v, b);
      ASSERT_EQ(a.rgba, b.rgba) << compositingName(c);
      for (std::size_t i = 0; i < a.value.size(); ++i) {
        ASSERT_EQ(std::isnan(a.value[i]), std::isnan(b.value[i]));
        if (!std::isnan(a.value[i])) {
          ASSERT_EQ(a.value[i], b.value[i]) << compositingName(c) << " pixel " << i;
        }
      }
    }
}

// --- automatic transfer function -------------------------------------------------------------

TEST(AutoTransferFunction, FitsTheBloodOfThePhantom) {
  // The phantom's lumen is 1500 +- noise 35 (times a +-12 % bias field): the fit lands near it,
  // and the local histogram holds the vessels that the global one drowns in tissue. (At the
  // default 0.4 mm voxels: the small phantom's 0.8 mm ones leave most vessels partial volume.)
  static const Scene s = makePhantom();
  const Histogram local = vesselHistogram(s.volume, s.tree, {}, 256), global = globalHistogram(s.volume, 256);
  EXPECT_GT(local.total, 100);
  EXPECT_LT(local.total, 0.2 * global.total);
  const GaussianFit fit = fitGaussian(local);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.mu, 1500, 250);
  EXPECT_GT(fit.sigma, 20);
  EXPECT_LT(fit.sigma, 400);
  const TransferFunction tf = automaticTransferFunction(fit);
  EXPECT_LT(tf.classify(fit.mu).a, 0.1f) << "blood faint";
  EXPECT_GT(tf.classify(fit.mu - 4 * fit.sigma).a, 0.2f) << "wall visible";
  EXPECT_GT(tf.classify(fit.mu + 3 * fit.sigma).a, 0.85f) << "plaque above mu + 3 sigma opaque";
}

TEST(AutoTransferFunction, RecoversAKnownGaussian) {
  Histogram h;
  h.lo = 0;
  h.hi = 1000;
  h.counts.assign(200, 0);
  for (std::size_t k = 0; k < 200; ++k) {
    const double x = h.binCentre(k);
    h.counts[k] = 1e5 * std::exp(-0.5 * std::pow((x - 420) / 35, 2)) + (x < 200 ? 300 : 0);  // plus partial-volume clutter
    h.total += h.counts[k];
  }
  const GaussianFit fit = fitGaussian(h);
  EXPECT_NEAR(fit.mu, 420, 3);
  EXPECT_NEAR(fit.sigma, 35, 3);
}

}  // namespace
}  // namespace tc
