// The block MIP cast: min-max bricks never change the answer.
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "model/io/volume_io.h"
#include "model/scene_loader.h"
#include "render_fixtures.h"
#include "renderer/cast/block_mip.h"
#include "renderer/cast/cast_pass.h"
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

// The block casts set up rays only within the rectangle about the box's projected corners:
// no ray outside it meets the box, from random cameras far, near, inside the volume and
// orthographic.
TEST(BlockMip, NoRayOutsideTheBoxsRectangleMeetsTheBox) {
  const Scene& s = test::smallPhantom();
  TilePool pool(1);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1), far(0.2, 4);
  glm::dvec3 lo(1e300), hi(-1e300);
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 w = s.volume.worldFromIndex(glm::dvec3(c & 1 ? s.volume.dims[0] : 0, c & 2 ? s.volume.dims[1] : 0, c & 4 ? s.volume.dims[2] : 0));
    lo = glm::min(lo, w), hi = glm::max(hi, w);
  }
  const glm::dvec3 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  int narrowed = 0;
  for (int k = 0; k < 200; ++k) {
    Camera c;
    c.width = 61, c.height = 47;
    c.parallel = k % 5 == 0;
    c.parallelScale = glm::length(half) * far(rng);
    const glm::dvec3 dir(unit(rng), unit(rng), unit(rng));
    c.position = centre + (k % 4 == 0 ? 0.5 : 3.0 * far(rng)) * half * dir;  // a quarter inside the box
    c.focalPoint = centre + 0.3 * half * glm::dvec3(unit(rng), unit(rng), unit(rng));
    c.viewUp = glm::normalize(glm::cross(c.focalPoint - c.position, glm::dvec3(unit(rng), unit(rng), 1.0)));
    c.viewAngleDeg = 10 + 50 * (unit(rng) + 1);
    Frame f;
    const CastPass pass(s.volume, c, 0.5, pool, f);
    const glm::dvec3 boxLo = pass.sampler.boxLo(), boxHi = pass.sampler.boxHi();
    const Tile rect = pass.pixelsMeeting(s.volume, boxLo, boxHi);
    narrowed += (rect.x1 - rect.x0) * (rect.y1 - rect.y0) < c.width * c.height;
    int missed = 0;
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        if (x >= rect.x0 && x < rect.x1 && y >= rect.y0 && y < rect.y1) continue;
        const Ray world = pass.rays.ray(x, y);
        double t0 = pass.rays.nearT(world), t1 = std::numeric_limits<double>::infinity();
        missed += VolumeSampler::clipToBox(pass.sampler.toIndex(world), boxLo, boxHi, t0, t1);
      }
    EXPECT_EQ(missed, 0) << "camera " << k;
  }
  EXPECT_GT(narrowed, 50);  // the test means something: many rectangles leave pixels out
}

}  // namespace
}  // namespace tc
