// The exact ray / round-cone intersection against an independent inside test.
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "renderer/projection/round_cone.h"
#include "renderer/projection/round_cone_x4.h"

namespace tc {
namespace {

struct Case {
  glm::dvec3 a, b;
  double ra, rb;
};

// Points just inside the reported interval are inside the hull, points just outside are not,
// and rays reported as misses have no inside point along them.
void checkRay(const RoundCone& c, const glm::dvec3& o, const glm::dvec3& d) {
  double t0, t1;
  const double eps = 1e-6 * (1.0 + c.boundRadius);
  if (c.intersect(o, d, t0, t1)) {
    ASSERT_LT(t0, t1);
    EXPECT_TRUE(c.contains(o + (t0 + eps) * d, 1e-9)) << "entry";
    EXPECT_TRUE(c.contains(o + (t1 - eps) * d, 1e-9)) << "exit";
    EXPECT_TRUE(c.contains(o + 0.5 * (t0 + t1) * d, 1e-9)) << "middle";
    EXPECT_FALSE(c.contains(o + (t0 - 10 * eps) * d, -1e-9)) << "before entry";
    EXPECT_FALSE(c.contains(o + (t1 + 10 * eps) * d, -1e-9)) << "after exit";
    // The origin-prepared test agrees.
    double u0, u1;
    ASSERT_TRUE(c.intersect(c.prepare(o), d, u0, u1));
    EXPECT_NEAR(u0, t0, 1e-6 * (1 + std::abs(t0)));
    EXPECT_NEAR(u1, t1, 1e-6 * (1 + std::abs(t1)));
  } else {
    // Sample the ray finely near the hull: nothing may be inside (beyond grazing).
    const double tc = glm::dot(c.boundCentre - o, d);
    for (int i = -200; i <= 200; ++i) {
      const double t = tc + c.boundRadius * i / 200.0;
      EXPECT_FALSE(c.contains(o + t * d, -1e-7 * (1 + c.boundRadius))) << "missed an inside point at t=" << t;
    }
  }
}

TEST(RoundCone, MatchesInsideTestOnRandomRays) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Case cases[] = {{{0, 0, 0}, {10, 0, 0}, 2, 2},     {{0, 0, 0}, {10, 0, 0}, 3, 0.5},   {{0, 0, 0}, {2, 1, 0}, 0.2, 4},
                        {{1, 2, 3}, {1, 2, 3.1}, 1, 1},     {{0, 0, 0}, {0, 0, 1}, 5, 0.1},   {{-3, 4, 1}, {5, -2, 7}, 0.05, 0.07},
                        {{0, 0, 0}, {0, 0, 0}, 1.5, 1.5},   {{0, 0, 0}, {1, 0, 0}, 0.1, 2}};
  for (const Case& k : cases) {
    const RoundCone c = RoundCone::make(k.a, k.ra, k.b, k.rb);
    for (int i = 0; i < 400; ++i) {
      // Rays aimed near the hull from outside and from inside.
      const glm::dvec3 target = c.boundCentre + c.boundRadius * glm::dvec3(u(rng), u(rng), u(rng));
      const glm::dvec3 o = i % 4 == 0 ? c.boundCentre + 0.3 * c.boundRadius * glm::dvec3(u(rng), u(rng), u(rng))
                                      : target + 5 * c.boundRadius * glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
      const glm::dvec3 d = glm::normalize(target - o + glm::dvec3(1e-9, 0, 0));
      SCOPED_TRACE(i);
      checkRay(c, o, d);
    }
  }
}

// The four-ray test gives the scalar answers to the bit: rays from one eye at random, along the
// axis (the scalar fallback), grazing, and from inside, on tapered, cylindrical and tiny cones.
TEST(RoundCone, FourRayTestIsTheScalarTestBitForBit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Case cases[] = {{{0, 0, 0}, {10, 0, 0}, 2, 2},   {{0, 0, 0}, {10, 0, 0}, 3, 0.5},  {{0, 0, 0}, {5, 1, 0}, 0.2, 4},
                        {{1, 2, 3}, {1, 2, 3.1}, 1, 1.02}, {{0, 0, 0}, {0, 0, 8}, 5, 0.1},  {{-3, 4, 1}, {5, -2, 7}, 0.05, 0.07},
                        {{100, 50, -20}, {100.4, 50.1, -20}, 6.1, 5.9}};
  int lanesMet = 0;
  for (const Case& k : cases) {
    const RoundCone c = RoundCone::make(k.a, k.ra, k.b, k.rb);
    ASSERT_FALSE(c.sphereOnly);
    for (int i = 0; i < 300; ++i) {
      const glm::dvec3 eye = i % 5 == 0 ? c.boundCentre + 0.3 * c.boundRadius * glm::dvec3(u(rng), u(rng), u(rng))
                                        : c.boundCentre + (3 + 40 * std::abs(u(rng))) * c.boundRadius * glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)));
      const RoundCone::FromOrigin f = c.prepare(eye);
      double dx[4], dy[4], dz[4];
      for (int lane = 0; lane < 4; ++lane) {
        glm::dvec3 target = c.boundCentre + 1.2 * c.boundRadius * glm::dvec3(u(rng), u(rng), u(rng));
        if (i % 7 == 0 && lane == 0) target = eye + (c.b - c.a);  // along the axis
        if (i % 11 == 0 && lane == 1) target = c.a + c.ra * glm::normalize(glm::cross(c.b - c.a, glm::dvec3(0.3, 1, 0.2)));  // grazing
        const glm::dvec3 d = glm::normalize(target - eye);
        dx[lane] = d.x;
        dy[lane] = d.y;
        dz[lane] = d.z;
      }
      double in4[4], out4[4];
      const unsigned met = intersect4(c, f, dx, dy, dz, in4, out4);
      for (int lane = 0; lane < 4; ++lane) {
        double t0, t1;
        const bool m = c.intersect(f, glm::dvec3(dx[lane], dy[lane], dz[lane]), t0, t1);
        ASSERT_EQ(m, (met >> lane & 1u) != 0) << "case " << &k - cases << " ray " << i << " lane " << lane;
        if (!m) continue;
        ++lanesMet;
        EXPECT_EQ(std::memcmp(&t0, &in4[lane], sizeof t0), 0) << t0 << " vs " << in4[lane];
        EXPECT_EQ(std::memcmp(&t1, &out4[lane], sizeof t1), 0) << t1 << " vs " << out4[lane];
      }
    }
  }
  EXPECT_GT(lanesMet, 1000);
}

TEST(RoundCone, RayAlongTheAxisSpansBothCaps) {
  const RoundCone c = RoundCone::make({0, 0, 0}, 2, {10, 0, 0}, 1);
  double t0, t1;
  ASSERT_TRUE(c.intersect(glm::dvec3(-10, 0, 0), glm::dvec3(1, 0, 0), t0, t1));
  EXPECT_NEAR(t0, 8.0, 1e-12);   // sphere a's far cap at x = -2
  EXPECT_NEAR(t1, 21.0, 1e-12);  // sphere b's cap at x = 11
}

TEST(RoundCone, OneSphereInsideTheOtherIsTheBiggerSphere) {
  const RoundCone c = RoundCone::make({0, 0, 0}, 5, {1, 0, 0}, 1);
  EXPECT_TRUE(c.sphereOnly);
  double t0, t1;
  ASSERT_TRUE(c.intersect(glm::dvec3(0, 0, -10), glm::dvec3(0, 0, 1), t0, t1));
  EXPECT_NEAR(t0, 5.0, 1e-12);
  EXPECT_NEAR(t1, 15.0, 1e-12);
}

TEST(RoundCone, CylinderSideHit) {
  const RoundCone c = RoundCone::make({0, 0, 0}, 1, {10, 0, 0}, 1);
  double t0, t1;
  ASSERT_TRUE(c.intersect(glm::dvec3(5, -10, 0), glm::dvec3(0, 1, 0), t0, t1));
  EXPECT_NEAR(t0, 9.0, 1e-12);
  EXPECT_NEAR(t1, 11.0, 1e-12);
  EXPECT_FALSE(c.intersect(glm::dvec3(5, -10, 1.01), glm::dvec3(0, 1, 0), t0, t1));
}

}  // namespace
}  // namespace tc
