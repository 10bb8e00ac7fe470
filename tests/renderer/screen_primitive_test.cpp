// A round cone as the camera sees it: its pixel bound holds every pixel the coverage test
// accepts, the two-part test equals the one-part one, and a sub-pixel vessel keeps the pixel of
// its centreline.
#include <random>

#include <gtest/gtest.h>

#include "renderer/projection/screen_primitive.h"

namespace tc {
namespace {

Camera cameraAt(double azimuth, int w, int h, bool parallel = false) {
  Bounds b;
  b.add(glm::dvec3(-20));
  b.add(glm::dvec3(20));
  Camera c = Camera::fitted(b, azimuth, 15, 1.0, 30, w, h);
  c.parallel = parallel;
  c.parallelScale = 25;
  return c;
}

TEST(ScreenPrimitive, BoundHoldsEveryCoveredPixelAndTheTwoPartTestAgrees) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-15.0, 15.0), r(0.02, 4.0);
  int covered = 0;
  for (int k = 0; k < 60; ++k) {
    const Camera cam = cameraAt(37.0 * k, 48, 40, k % 5 == 0);
    const RayGenerator rays(cam);
    const RoundCone cone = RoundCone::make(glm::dvec3(u(rng), u(rng), u(rng)), r(rng), glm::dvec3(u(rng), u(rng), u(rng)), r(rng));
    const ScreenPrimitive p = projectPrimitive(cone, rays);
    for (int y = 0; y < cam.height; ++y)
      for (int x = 0; x < cam.width; ++x) {
        const Ray ray = rays.ray(x, y);
        PixelHit full, part;
        bool solid = false;
        const bool hit = testPixel(p, ray, rays.nearT(ray), x, y, true, full);
        const bool hitPart = testPixelInterval(p, ray, rays.nearT(ray), x, y, true, part, solid);
        ASSERT_EQ(hit, hitPart) << "case " << k << " pixel " << x << "," << y;
        if (!hit) continue;
        ++covered;
        EXPECT_TRUE(!p.culled() && x >= p.x0 && x <= p.x1 && y >= p.y0 && y <= p.y1) << "case " << k << ": covered pixel outside the bound";
        EXPECT_EQ(full.tIn, part.tIn);
        EXPECT_EQ(full.tOut, part.tOut);
        EXPECT_EQ(full.point, solid ? entryPoint(p, ray, part.tIn) : part.point);
      }
  }
  EXPECT_GT(covered, 1000);
}

TEST(ScreenPrimitive, SubPixelVesselKeepsThePixelOfItsCentre) {
  const Camera cam = cameraAt(0, 64, 64);
  const RayGenerator rays(cam);
  // A cone of 0.001 mm about the focal point: far under a pixel.
  const RoundCone cone = RoundCone::make(glm::dvec3(-5, 0, 0), 0.001, glm::dvec3(5, 0, 0), 0.001);
  const ScreenPrimitive p = projectPrimitive(cone, rays);
  ASSERT_FALSE(p.culled());
  EXPECT_TRUE(p.mayBeThin);
  int covered = 0;
  for (int y = p.y0; y <= p.y1; ++y)
    for (int x = p.x0; x <= p.x1; ++x) {
      const Ray ray = rays.ray(x, y);
      PixelHit h;
      covered += testPixel(p, ray, rays.nearT(ray), x, y, true, h);
    }
  EXPECT_GE(covered, 10) << "a 10 mm line across the view covers a row of pixels";
}

TEST(ScreenPrimitive, ConeBehindTheEyeIsCulled) {
  const Camera cam = cameraAt(0, 32, 32);
  const RayGenerator rays(cam);
  const glm::dvec3 behind = cam.position - 50.0 * glm::normalize(cam.focalPoint - cam.position);
  const ScreenPrimitive p = projectPrimitive(RoundCone::make(behind, 1.0, behind + glm::dvec3(0.5, 0, 0), 1.0), rays);
  EXPECT_TRUE(p.culled());
}

}  // namespace
}  // namespace tc
