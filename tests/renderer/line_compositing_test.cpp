// Flow lines into a colour and depth image, and the volume composited over them: depth along
// the pixel's ray, the near plane, determinism over threads and tiles; a line inside a hollow
// sphere is hidden by its near wall without loopback and shown with it, in the block and the
// selective path, MIP and DVR.
#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "renderer/display.h"
#include "renderer/frame_renderer.h"
#include "renderer/lines/line_frame.h"
#include "renderer/lines/line_raster.h"
#include "render_fixtures.h"

namespace tc {
namespace {

Camera frontCamera(int size = 64) {
  Camera c;
  c.position = glm::dvec3(0, 0, -60);
  c.focalPoint = glm::dvec3(0.0);
  c.viewUp = glm::dvec3(0, 1, 0);
  c.viewAngleDeg = 20;
  c.width = c.height = size;
  c.nearMm = 1;
  c.farMm = 200;
  return c;
}

FlowLines oneLine(glm::vec3 a, glm::vec3 b, int points = 9, float speed = 100) {
  FlowLines l;
  l.beginLine(FlowClass::Laminar);
  for (int i = 0; i < points; ++i) l.addPoint(a + (b - a) * (static_cast<float>(i) / static_cast<float>(points - 1)), speed, 0);
  l.endLine();
  return l;
}

TEST(LineRaster, DepthIsTheDistanceAlongThePixelsRay) {
  TilePool pool(2);
  LineImage img;
  const Camera cam = frontCamera();
  // A slanted line: from (-6, 2, -5) to (6, -1, 5).
  const glm::dvec3 a(-6, 2, -5), b(6, -1, 5);
  rasterizeLines(oneLine(a, b), cam, LineStyle{}, pool, img);
  const RayGenerator rays(cam);
  int covered = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * cam.width + x);
      if (!img.covered(i)) continue;
      ++covered;
      // The point at that depth along the pixel's ray lies on the segment (within the band).
      const Ray r = rays.ray(x, y);
      const glm::dvec3 p = r.origin + static_cast<double>(img.depthMm[i]) * r.direction;
      const double s = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
      // Within the band's half width (one pixel) at that depth.
      const double pixelMm = 2 * img.depthMm[i] * std::tan(glm::radians(0.5 * cam.viewAngleDeg)) / cam.height;
      EXPECT_LT(glm::distance(p, a + s * (b - a)), 1.01 * pixelMm) << x << "," << y;
    }
  EXPECT_GT(covered, 60);
}

TEST(LineRaster, ALineThroughTheNearPlaneIsClippedThere) {
  TilePool pool(2);
  LineImage img;
  const Camera cam = frontCamera();
  rasterizeLines(oneLine(glm::vec3(0.5f, 0.5f, -80), glm::vec3(0.5f, 0.5f, 20)), cam, LineStyle{}, pool, img);
  rasterizeLines(oneLine(glm::vec3(-3, 1, -61), glm::vec3(3, 1, -55)), cam, LineStyle{}, pool, img);
  for (std::size_t i = 0; i < img.depthMm.size(); ++i)
    if (img.covered(i)) {
      ASSERT_GE(img.depthMm[i], 1.0f) << i;
      ASSERT_TRUE(std::isfinite(img.rgb[3 * i]));
    }
}

// A line from the centre to a point just in front of the near plane, so far to the side that
// its pixel lies beyond int's range: it is drawn from the centre to the image's edge.
TEST(LineRaster, ALineToAPointFarOffTheImageIsDrawnToTheEdge) {
  TilePool pool(2);
  LineImage img;
  for (const float side : {-1e8f, 1e8f}) {  // world x runs to the left of this camera's image
    rasterizeLines(oneLine(glm::vec3(0, 0, 0), glm::vec3(side, 0, -58.9f), 2), frontCamera(), LineStyle{}, pool, img);
    for (int x = 0; x < 64; ++x)
      if (std::abs(x - 32) > 1) {
        EXPECT_EQ(img.covered(static_cast<std::size_t>(32 * 64 + x)), side < 0 ? x > 32 : x < 32) << side << " " << x;
      }
  }
}

TEST(LineRaster, TheSameForEveryThreadCountAndTileSize) {
  FlowLines many;
  for (int k = 0; k < 200; ++k) {
    const float a = 0.1f * static_cast<float>(k);
    FlowLines one = oneLine(glm::vec3(8 * std::cos(a), 8 * std::sin(a), -5), glm::vec3(-6 * std::sin(a), 7 * std::cos(2 * a), 6), 12,
                            static_cast<float>(k));
    many.beginLine(FlowClass::Laminar);
    for (std::size_t i = 0; i < one.points.size(); ++i) many.addPoint(one.points[i], one.speedMmS[i], 0);
    many.endLine();
  }
  LineImage ref;
  TilePool one(1, 32);
  rasterizeLines(many, frontCamera(200), LineStyle{}, one, ref);
  for (auto [threads, tile] : {std::pair{2, 32}, {2, 7}, {1, 64}}) {
    TilePool pool(threads, tile);
    LineImage img;
    rasterizeLines(many, frontCamera(200), LineStyle{}, pool, img);
    EXPECT_EQ(img.depthMm, ref.depthMm) << threads << " threads, tiles of " << tile;
    EXPECT_EQ(img.rgb, ref.rgb);
  }
}

// Curves whose points lie a tenth of a pixel apart, each in its own part of the image and
// running in depth: merged into fewer segments, they cover nearly the same pixels at nearly the
// same depths as the exact drawing.
TEST(LineRaster, MergingSubPixelRunsKeepsThePicture) {
  FlowLines many;
  for (int k = 0; k < 64; ++k) {
    many.beginLine(FlowClass::Laminar);
    const double ox = 2.2 * (k % 8) - 7.7, oy = 2.2 * (k / 8) - 7.7;
    for (int i = 0; i < 400; ++i) {
      const double a = M_PI * i / 399;
      many.addPoint(glm::vec3(static_cast<float>(ox + 0.9 * std::cos(a)), static_cast<float>(oy + 0.45 * std::sin(2 * a)),
                              static_cast<float>(4 * std::sin(a + k))),
                    static_cast<float>(50 + i % 97), 0);
    }
    many.endLine();
  }
  TilePool pool(2);
  LineStyle exact;
  exact.simplifyPx = 0;
  LineImage a, b;
  const LineStats all = rasterizeLines(many, frontCamera(200), exact, pool, a);
  const LineStats merged = rasterizeLines(many, frontCamera(200), LineStyle{}, pool, b);
  EXPECT_LT(merged.segments, all.segments / 4);  // measured 2,178 of 25,536
  // A line that runs in depth spans a range of depths across its band (the exact drawing keeps
  // the nearest of the segments there): compare with the line's own depth change over a pixel,
  // at most 4 mm per 2.2 mm of screen here, 0.2 mm a pixel.
  std::size_t covered = 0, differ = 0;
  std::vector<float> gaps;
  for (std::size_t i = 0; i < a.depthMm.size(); ++i) {
    covered += a.covered(i);
    differ += a.covered(i) != b.covered(i);
    if (a.covered(i) && b.covered(i)) gaps.push_back(std::abs(a.depthMm[i] - b.depthMm[i]));
  }
  std::sort(gaps.begin(), gaps.end());
  ASSERT_FALSE(gaps.empty());
  const float median = gaps[gaps.size() / 2], p99 = gaps[gaps.size() * 99 / 100];
  EXPECT_GT(covered, 2000u);
  EXPECT_LE(differ, covered / 50) << differ << " of " << covered << " covered pixels differ";
  EXPECT_LE(median, 0.15f);  // measured 0.08 mm
  EXPECT_LE(p99, 0.5f);      // measured 0.32 mm
}

// The hollow sphere of the loopback tests: a bright 2 mm shell at radius 8 mm, dark inside; its
// segmentation (the solid ball) is the loopback mask; a vessel of radius 9 through it for the
// selective path. The line runs across the centre, 60 mm from the eye.
struct SphereWithLine {
  Scene scene;
  std::shared_ptr<const Volume> ball;
  LineImage lines;
  SphereWithLine() {
    scene.volume = test::volumeOf({49, 49, 49}, glm::dvec3(0.5), glm::dvec3(-12), glm::dmat3(1.0),
                                  [](glm::dvec3 w) { return std::abs(glm::length(w) - 8.0) <= 1.0 ? 1000.0 : 100.0; });
    ball = std::make_shared<const Volume>(
        test::volumeOf({49, 49, 49}, glm::dvec3(0.5), glm::dvec3(-12), glm::dmat3(1.0), [](glm::dvec3 w) { return glm::length(w) <= 9.0 ? 1.0 : 0.0; }));
    scene.tree = test::treeOf({test::straight(1, glm::dvec3(0, 0, -11), glm::dvec3(0, 0, 11), 12, 9.0)});
    TilePool pool(2);
    LineStyle style;
    style.widthPx = 3;
    rasterizeLines(oneLine(glm::vec3(-4, 0, 0), glm::vec3(4, 0, 0)), frontCamera(), style, pool, lines);
  }
  // The centre pixel's colour after compositing, and how far it is from the line's.
  double distanceFromLineColour(RenderPath path, Compositing mode, bool loopback, bool inFront = false) const {
    TilePool pool(2);
    FrameRenderer r(pool);
    ViewSettings v;
    v.path = path;
    v.mode.compositing = mode;
    TransferFunction tf;
    tf.points = {{400, {1, 1, 1}, 0.0f}, {900, {1, 1, 1}, 0.6f}};
    v.mode.transferFunction = std::make_shared<const TransferFunction>(tf);
    v.mode.loopback.enabled = loopback;
    v.mode.loopback.distanceMm = 2.0;
    v.mode.loopback.minThicknessMm = 1.0;
    v.mode.loopback.mask = ball;
    Frame f;
    r.render(scene, {}, frontCamera(), v, f, inFront ? std::span<const float>() : std::span<const float>(lines.depthMm));
    DisplayOptions d;
    d.window = scene.volume.toStored(1000) - scene.volume.toStored(100);
    d.level = scene.volume.toStored(100) + 0.5 * d.window;
    attachLines(lines, inFront, f);
    std::vector<std::uint8_t> rgb = displayFrame(f, d);
    const std::size_t c = static_cast<std::size_t>(32 * 64 + 32);
    EXPECT_TRUE(lines.covered(c));
    double dist = 0;
    for (int k = 0; k < 3; ++k) dist = std::max(dist, std::abs(rgb[3 * c + static_cast<std::size_t>(k)] / 255.0 - lines.rgb[3 * c + static_cast<std::size_t>(k)]));
    return dist;
  }
};

TEST(LineCompositing, ALineInsideTheSphereIsHiddenByItsNearWallAndShownWithLoopback) {
  const SphereWithLine s;
  for (RenderPath path : {RenderPath::Block, RenderPath::Selective})
    for (Compositing mode : {Compositing::Mip, Compositing::Dvr}) {
      const char* name = path == RenderPath::Block ? "block" : "selective";
      EXPECT_GT(s.distanceFromLineColour(path, mode, false), 0.3) << name << " " << compositingName(mode) << ": the near wall covers the line";
      EXPECT_LT(s.distanceFromLineColour(path, mode, true), 0.02) << name << " " << compositingName(mode) << " with loopback: the line shows";
      EXPECT_LT(s.distanceFromLineColour(path, mode, false, true), 0.01) << name << " " << compositingName(mode) << ": lines in front";
    }
}

}  // namespace
}  // namespace tc
