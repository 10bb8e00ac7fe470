// Every sampler goes through the one trilinear kernel (model/trilinear.h): where a position and
// its fractions are exact in float, the clamped sampler, the fast float path, Volume::sampleStored
// and the eight-wide kernel give the same bits.
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "renderer/cast/mip_kernels.h"
#include "renderer/sampling/volume_sampler.h"

namespace tc {
namespace {

TEST(VolumeSampler, AllSamplersShareOneKernel) {
  std::mt19937_64 rng(3);
  const Volume v = test::volumeOf({9, 7, 5}, glm::dvec3(0.5, 0.7, 2.0), glm::dvec3(0), glm::dmat3(1.0),
                                  [&](glm::dvec3) { return static_cast<double>(rng() % 60000); });
  const VolumeSampler s(v);
  std::uniform_int_distribution<int> eighth(0, 8 * 4);
  for (int k = 0; k < 2000; k += 8) {
    alignas(32) float px[8], py[8], pz[8], wide[8];
    for (int j = 0; j < 8; ++j) {
      // Multiples of 1/8 within the voxel centres: exact in float and double alike.
      px[j] = static_cast<float>(eighth(rng) % (8 * 8 + 1)) / 8.0f;
      py[j] = static_cast<float>(eighth(rng) % (8 * 6 + 1)) / 8.0f;
      pz[j] = static_cast<float>(eighth(rng) % (8 * 4 + 1)) / 8.0f;
    }
    if (haveWideMip()) trilinearFast8(s, px, py, pz, wide);
    for (int j = 0; j < 8; ++j) {
      const glm::dvec3 p(px[j], py[j], pz[j]);
      const float clamped = s.sample(p), fast = trilinearFast(s, glm::vec3(px[j], py[j], pz[j])), model = v.sampleStored(p);
      EXPECT_EQ(std::memcmp(&clamped, &fast, sizeof(float)), 0) << "at " << p.x << "," << p.y << "," << p.z;
      EXPECT_EQ(std::memcmp(&clamped, &model, sizeof(float)), 0) << "at " << p.x << "," << p.y << "," << p.z;
      if (haveWideMip()) {
        EXPECT_EQ(std::memcmp(&clamped, &wide[j], sizeof(float)), 0) << "at " << p.x << "," << p.y << "," << p.z;
      }
    }
  }
}

TEST(VolumeSampler, ClampsAtTheFacesAndClipsRaysToTheBox) {
  const Volume v = test::volumeOf({4, 4, 4}, glm::dvec3(1.0), glm::dvec3(0), glm::dmat3(1.0), [](glm::dvec3 p) { return 100.0 * p.x; });
  const VolumeSampler s(v);
  EXPECT_EQ(s.sample(glm::dvec3(-0.5, 1, 1)), s.sample(glm::dvec3(0, 1, 1))) << "half a voxel outside repeats the face";
  EXPECT_EQ(s.sample(glm::dvec3(3.5, 1, 1)), s.sample(glm::dvec3(3, 1, 1)));
  IndexRay r{glm::dvec3(-10, 1.5, 1.5), glm::dvec3(1, 0, 0)};
  double t0 = 0, t1 = 1e9;
  ASSERT_TRUE(VolumeSampler::clipToBox(r, s.boxLo(), s.boxHi(), t0, t1));
  EXPECT_DOUBLE_EQ(t0, 9.5);
  EXPECT_DOUBLE_EQ(t1, 13.5);
  IndexRay miss{glm::dvec3(-10, 9, 1.5), glm::dvec3(1, 0, 0)};
  t0 = 0;
  t1 = 1e9;
  EXPECT_FALSE(VolumeSampler::clipToBox(miss, s.boxLo(), s.boxHi(), t0, t1)) << "parallel to a slab and outside it";
}

}  // namespace
}  // namespace tc
