// The block MIP cast: min-max bricks never change the answer.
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

}  // namespace
}  // namespace tc
