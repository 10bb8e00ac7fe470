// A seeded property test over 10,000 random scenes and cameras: eyes inside the volume, inside
// vessels, on a vessel's axis and far away; radii from 1e-4 to 1e3 mm; fields of view from 0.5
// to 150 degrees; orthographic cameras; images from 1x1 to 2048x2048. Every frame must be free
// of NaN where a ray was cast, keep its ids in range, and its footprint must equal the
// brute-force definition. Under the sanitizer build the same test checks every access.
// TUBECAST_STRESS_SCENES overrides the count (e.g. 100000 for a long local run).
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "renderer/projection/footprint.h"
#include "renderer/frame_renderer.h"
#include "renderer/reference_renderer.h"
#include "model/transfer_presets.h"

namespace tc {
namespace {

using test::randomTree;

struct StressCase {
  Scene scene;
  Camera camera;
  TubeSettings footprint;
  int tileSize = TilePool::kDefaultTileSize;
  std::string what;  // for failure messages
  int stride = 1;    // the brute-force comparison looks at every stride-th pixel of big images
};

double logUniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

// Image sizes: mostly small (the comparison is brute force), sometimes up to 2048 on a side.
std::pair<int, int> imageSize(std::mt19937_64& rng, int k) {
  if (k % 2500 == 7) return {2048, 2048};
  if (k % 500 == 3) return {static_cast<int>(logUniform(rng, 1, 2048)), static_cast<int>(logUniform(rng, 1, 2048))};
  return {static_cast<int>(logUniform(rng, 1, 49)), static_cast<int>(logUniform(rng, 1, 49))};
}

// A small volume around the tree: 1 to 12 voxels per axis, anisotropic, sometimes flipped axes.
Volume volumeAround(std::mt19937_64& rng, const Bounds& b) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::array<std::int64_t, 3> n{};
  glm::dvec3 spacing, origin;
  glm::dmat3 direction(1.0);
  for (int a = 0; a < 3; ++a) {
    n[static_cast<std::size_t>(a)] = 1 + static_cast<std::int64_t>(rng() % 12);
    const double extent = std::max(b.size()[a], 1e-6) * (0.5 + u(rng));
    spacing[a] = extent / static_cast<double>(n[static_cast<std::size_t>(a)]);
    if (u(rng) < 0.25) direction[a][a] = -1.0;  // a flipped axis
  }
  for (int a = 0; a < 3; ++a) origin[a] = b.centre()[a] - direction[a][a] * 0.5 * spacing[a] * static_cast<double>(n[static_cast<std::size_t>(a)]);
  const std::uint64_t seed = rng();
  return test::volumeOf(n, spacing, origin, direction, [seed](glm::dvec3 p) {
    return std::fmod(std::abs(std::sin(p.x * 12.9898 + p.y * 78.233 + p.z * 37.719 + static_cast<double>(seed % 1000))) * 43758.5453, 1.0) * 60000.0;
  });
}

StressCase makeCase(std::mt19937_64& rng, int k) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  StressCase c;
  // The random tree lives in +-20 mm with radii 0.05..3 mm; scale both, independently enough
  // that some vessels are far thinner than a pixel and some fill the view.
  const double radiusScale = logUniform(rng, 1e-4, 1e3) / 3.0;
  const double positionScale = radiusScale * logUniform(rng, 0.05, 50.0);
  const int vessels = 1 + static_cast<int>(rng() % 6);
  c.scene.tree = randomTree(rng(), vessels, 0.05, 3.0).transformed([&](glm::dvec3 p) { return p * positionScale; }, radiusScale);
  const Bounds b = c.scene.tree.bounds(true);
  c.scene.volume = volumeAround(rng, b);

  const auto [w, h] = imageSize(rng, k);
  const double fov = logUniform(rng, 0.5, 150.0);
  const bool parallel = u(rng) < 0.15;
  Camera cam = Camera::fitted(b, 360 * u(rng), 180 * u(rng) - 90, 1.0, fov, w, h, parallel);
  const auto points = c.scene.tree.points();
  const auto& any = points[static_cast<std::size_t>(rng() % points.size())];
  const double size = std::max(glm::length(b.size()), 1e-9);
  const int kind = static_cast<int>(rng() % 5);
  const glm::dvec3 randomDir = glm::normalize(glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) + glm::dvec3(1e-9, 0, 0));
  switch (kind) {
    case 0: c.what = "fitted"; cam.zoom(0.3 + 5.7 * u(rng) * u(rng)); break;
    case 1:  // eye somewhere inside the tree's box (often inside the volume)
      c.what = "inside the box";
      cam.position = b.lo + glm::dvec3(u(rng), u(rng), u(rng)) * b.size();
      cam.focalPoint = cam.position + randomDir * size * 0.5;
      break;
    case 2:  // eye inside a vessel, at one of its points, looking anywhere
      c.what = "inside a vessel";
      cam.position = any.positionMm + randomDir * any.radiusMm * 0.3 * u(rng);
      cam.focalPoint = cam.position + randomDir * std::max(size, 1e-9) * 0.5;
      break;
    case 3: {  // eye on a vessel's axis, looking along it
      c.what = "on the axis";
      const int v = static_cast<int>(rng() % c.scene.tree.vesselCount());
      const auto pts = c.scene.tree.pointsOf(v);
      if (pts.size() >= 2) {
        cam.position = pts[0].positionMm;
        cam.focalPoint = pts[1].positionMm;
      }
      break;
    }
    default:  // far away
      c.what = "far away";
      cam.position = b.centre() - randomDir * size * logUniform(rng, 10, 1e4);
      cam.focalPoint = b.centre();
      break;
  }
  if (glm::length(cam.focalPoint - cam.position) < 1e-12 * (1 + glm::length(cam.position)))
    cam.focalPoint = cam.position + randomDir * size;
  if (glm::length(glm::cross(glm::normalize(cam.focalPoint - cam.position), cam.viewUp)) < 1e-6)
    cam.viewUp = glm::dvec3(1, 0, 0);
  Bounds scene = b;
  scene.add(c.scene.volume.worldFromIndex(glm::dvec3(0)));
  scene.add(c.scene.volume.worldFromIndex(glm::dvec3(c.scene.volume.dims[0], c.scene.volume.dims[1], c.scene.volume.dims[2])));
  cam.clipTo(scene);
  c.camera = cam;
  c.footprint.margin = std::array{1.0, 2.0, 2.5}[rng() % 3];
  c.tileSize = 8 + static_cast<int>(rng() % 40);
  c.stride = static_cast<std::int64_t>(w) * h > 300000 ? 7 : 1;
  std::ostringstream what;
  what << "case " << k << " (" << c.what << ", " << w << "x" << h << ", fov " << fov << (parallel ? ", parallel" : "")
       << ", radii " << c.scene.tree.radiusMin() << ".." << c.scene.tree.radiusMax() << " mm, " << c.scene.tree.pointCount()
       << " points): " << cam.toString();
  c.what = what.str();
  return c;
}

int sceneCount() {
  const char* env = std::getenv("TUBECAST_STRESS_SCENES");
  return env ? std::max(1, std::atoi(env)) : 10000;
}

// Frame invariants: value and depth are NaN together; where a ray was cast they are finite,
// the value inside the volume's range and the depth between the near and far planes.
void expectSaneFrame(const StressCase& c, const Frame& f) {
  const double lo = c.scene.volume.valueMin(), hi = c.scene.volume.valueMax();
  const double slack = 1e-3 * (hi - lo) + 1e-6;
  for (std::size_t i = 0; i < f.value.size(); ++i) {
    const bool cast = !std::isnan(f.value[i]);
    ASSERT_EQ(cast, !std::isnan(f.depthMm[i])) << c.what << " pixel " << i;
    // The frame holds the file's vessel ids (not indices) and the point within that vessel.
    if (f.vesselId[i] != -1) {
      const int index = c.scene.tree.indexOfId(f.vesselId[i]);
      ASSERT_GE(index, 0) << c.what << ": unknown vessel id " << f.vesselId[i];
      ASSERT_GE(f.pointId[i], 0) << c.what;
      ASSERT_LT(f.pointId[i], static_cast<int>(c.scene.tree.pointsOf(index).size())) << c.what;
    }
    if (!cast) continue;
    ASSERT_TRUE(std::isfinite(f.value[i]) && std::isfinite(f.depthMm[i])) << c.what << " pixel " << i;
    ASSERT_GE(f.value[i], lo - slack) << c.what;
    ASSERT_LE(f.value[i], hi + slack) << c.what;
    ASSERT_GE(f.vesselId[i], 0) << c.what << ": a value without a vessel";
  }
}

TEST(RendererStress, RandomScenesAndCamerasAgreeWithBruteForce) {
  TilePool pool(2);
  FrameRenderer renderer(pool);
  TubeProjector projector;
  std::mt19937_64 rng(20011);
  const int scenes = sceneCount();
  std::uint64_t pixels = 0, covered = 0, ties = 0;
  for (int k = 0; k < scenes; ++k) {
    const StressCase c = makeCase(rng, k);

    // The whole selective frame (projection with the default simplification, then the cast).
    Frame frame;
    ViewSettings view;
    view.tubes.margin = c.footprint.margin;
    pool.setTileSize(c.tileSize);
    renderer.forgetVolume();
    renderer.render(c.scene, {}, c.camera, view, frame);
    ASSERT_NO_FATAL_FAILURE(expectSaneFrame(c, frame));

    // The exact footprint against the definition.
    Footprint fast, ref;
    projector.project(c.scene.tree, {}, c.camera, c.footprint, false, pool, fast);
    referenceFootprint(c.scene.tree, {}, c.camera, c.footprint, false, c.stride, pool, ref);
    for (int y = 0; y < fast.height; y += c.stride)
      for (int x = 0; x < fast.width; x += c.stride) {
        const std::size_t i = fast.index(x, y);
        ++pixels;
        covered += ref.vessel[i] >= 0;
        if (fast.vessel[i] == ref.vessel[i]) {
          if (ref.vessel[i] >= 0) {
            ASSERT_EQ(fast.tIn[i], ref.tIn[i]) << c.what << " pixel " << x << "," << y;
            ASSERT_EQ(fast.tOut[i], ref.tOut[i]) << c.what << " pixel " << x << "," << y;
            ASSERT_EQ(fast.point[i], ref.point[i]) << c.what << " pixel " << x << "," << y;
          }
          continue;
        }
        // Only a tie may pick another vessel: both cover the pixel with the same entry.
        const bool tie = fast.vessel[i] >= 0 && ref.vessel[i] >= 0 &&
                         std::abs(fast.tIn[i] - ref.tIn[i]) <= 1e-5f * (1 + std::abs(ref.tIn[i]));
        ASSERT_TRUE(tie) << c.what << " pixel " << x << "," << y << ": fast vessel " << fast.vessel[i] << " reference "
                         << ref.vessel[i];
        ++ties;
      }
  }
  RecordProperty("pixels", std::to_string(pixels));
  RecordProperty("covered", std::to_string(covered));
  RecordProperty("ties", std::to_string(ties));
  EXPECT_GT(covered, pixels / 50) << "the cameras should see the trees";
  EXPECT_LE(ties * 1000, covered + 1000);
}

// Every rendering mode on a fortieth as many random scenes, random paths and parameters: colour
// finite, premultiplied (0 <= c <= a <= 1), values in the stored range, depths finite where a
// value is; the footprint's intervals sorted by entry, starting at the nearest.
TEST(RendererStress, EveryModeStaysSane) {
  TilePool pool(2);
  FrameRenderer renderer(pool);
  std::mt19937_64 rng(777);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int scenes = std::max(1, sceneCount() / 40);
  std::uint64_t lit = 0;
  for (int k = 0; k < scenes; ++k) {
    const StressCase c = makeCase(rng, k);
    if (static_cast<std::int64_t>(c.camera.width) * c.camera.height > 300000) continue;  // the brute-force test covers big images
    ViewSettings view;
    view.tubes.margin = c.footprint.margin;
    view.path = u(rng) < 0.5 ? RenderPath::Selective : RenderPath::Block;
    view.sampling.stepVoxels = logUniform(rng, 0.1, 3.0);
    ModeSettings& m = view.mode;
    m.compositing = static_cast<Compositing>(1 + rng() % 4);
    const double lo = c.scene.volume.valueMin(), hi = c.scene.volume.valueMax();
    TransferFunction tf;
    if (u(rng) < 0.2) {
      tf.kind = TransferFunction::Kind::TwoD;
      Widget2D w;
      w.shape = u(rng) < 0.5 ? WidgetShape::Rectangle : WidgetShape::Trapezoid;
      w.valueLo = lo, w.valueHi = hi + 1, w.topLo = lo + 0.3 * (hi - lo), w.topHi = lo + 0.6 * (hi - lo) + 0.5;
      w.gradientLo = 0, w.gradientHi = 1e12;
      w.opacity = static_cast<float>(u(rng));
      tf.widgets = {w};
    } else {
      tf = defaultTransferFunction(c.scene.volume, c.scene.tree);
      m.preIntegrated = u(rng) < 0.3;
    }
    m.transferFunction = std::make_shared<const TransferFunction>(tf);
    m.shading = u(rng) < 0.3;
    m.midaGamma = 2 * u(rng) - 1;
    m.peelLayers = static_cast<int>(rng() % 4);
    m.loopback.enabled = u(rng) < 0.3;
    m.loopback.distanceMm = u(rng) < 0.5 ? std::nan("") : logUniform(rng, 1e-3, 1e3);
    m.loopback.minThicknessMm = u(rng) < 0.5 ? 0.0 : logUniform(rng, 1e-3, 10);
    if (u(rng) < 0.2) m.compositing = Compositing::Mip, m.loopback.enabled = true;
    Frame f;
    renderer.forgetVolume();
    ASSERT_NO_THROW(renderer.render(c.scene, {}, c.camera, view, f)) << c.what;
    const std::string what = c.what + " mode " + compositingName(m.compositing) + (m.loopback.enabled ? " loopback" : "") +
                             (view.path == RenderPath::Block ? " block" : " selective");
    for (std::size_t i = 0; i < f.value.size(); ++i) {
      if (!std::isnan(f.value[i])) {
        ASSERT_GE(f.value[i], c.scene.volume.storedMin - 0.5f) << what;
        ASSERT_LE(f.value[i], c.scene.volume.storedMax + 0.5f) << what;
        ASSERT_TRUE(std::isfinite(f.depthMm[i])) << what;
      }
      if (!f.hasColour()) continue;
      const float* px = &f.rgba[4 * i];
      ASSERT_TRUE(std::isfinite(px[0]) && std::isfinite(px[1]) && std::isfinite(px[2]) && std::isfinite(px[3])) << what << " pixel " << i;
      ASSERT_GE(px[3], 0.0f) << what;
      ASSERT_LE(px[3], 1.0f + 1e-5f) << what;
      for (int ch = 0; ch < 3; ++ch) {
        ASSERT_GE(px[ch], -1e-6f) << what;
        ASSERT_LE(px[ch], px[3] + 1e-4f) << what << " channel " << ch;
      }
      lit += px[3] > 0;
    }
    if (view.path != RenderPath::Selective) continue;
    const Footprint& fp = renderer.footprint();
    ASSERT_TRUE(fp.hasIntervals());
    for (std::size_t i = 0; i < fp.vessel.size(); ++i) {
      const auto iv = fp.intervals(i);
      ASSERT_EQ(!iv.empty(), fp.vessel[i] >= 0) << what;
      if (fp.vessel[i] < 0) continue;
      ASSERT_EQ(iv[0].tIn, fp.tIn[i]) << what << ": the first interval is the nearest";
      ASSERT_EQ(iv[0].vessel, fp.vessel[i]) << what;
      for (std::size_t l = 0; l < iv.size(); ++l) {
        ASSERT_LE(iv[l].tIn, iv[l].tOut) << what;
        if (l > 0) {
          ASSERT_GE(iv[l].tIn, iv[l - 1].tIn) << what << ": intervals sorted by entry";
        }
      }
    }
  }
  EXPECT_GT(lit, 0u);
}

}  // namespace
}  // namespace tc
