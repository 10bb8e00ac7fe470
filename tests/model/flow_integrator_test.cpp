// The particle integrator on analytic fields: solid-body rotation, Poiseuille flow and a
// uniform field that changes in time; the particles' mask and determinism.
#include <cmath>
#include <functional>
#include <limits>

#include <gtest/gtest.h>

#include "model/flow/particles.h"
#include "model/flow/velocity_field.h"

namespace tc {
namespace {

// A field sampled from f(world mm, phase) on an n-voxel grid of 1 mm voxels centred at 0.
VelocityField fieldOf(std::array<std::int64_t, 3> n, int phases, double phaseMs, const std::function<glm::dvec3(glm::dvec3, int)>& f) {
  VelocityField v;
  v.grid.dims = n;
  v.grid.originMm = -0.5 * (glm::dvec3(n[0], n[1], n[2]) - 1.0);
  v.phaseMs = phases > 1 ? phaseMs : 0;
  for (int p = 0; p < phases; ++p) {
    std::vector<float> a(3 * v.grid.voxelCount());
    for (std::int64_t z = 0; z < n[2]; ++z)
      for (std::int64_t y = 0; y < n[1]; ++y)
        for (std::int64_t x = 0; x < n[0]; ++x) {
          const glm::dvec3 u = f(v.grid.worldFromIndex(glm::dvec3(x, y, z)), p);
          const std::size_t i = static_cast<std::size_t>(x + n[0] * (y + n[1] * z));
          a[3 * i] = static_cast<float>(u.x), a[3 * i + 1] = static_cast<float>(u.y), a[3 * i + 2] = static_cast<float>(u.z);
        }
    v.phases.push_back(std::move(a));
  }
  return v;
}

TEST(FlowIntegrator, SolidBodyRotationClosesItsCircleAfterOneTurn) {
  const double omega = 5.0;  // rad/s: 100 mm/s at 20 mm
  const VelocityField f = fieldOf({96, 96, 4}, 1, 0, [&](glm::dvec3 p, int) { return glm::dvec3(-omega * p.y, omega * p.x, 0.0); });
  const VelocitySampler s(f);
  const double step = defaultStepMs(f), turnMs = 1000.0 * 2 * M_PI / omega;
  for (double r : {5.0, 20.0, 40.0}) {
    glm::dvec3 x(r, 0, 0);
    const int n = static_cast<int>(std::ceil(turnMs / step));
    double worst = 0;
    for (int k = 0; k < n; ++k) {
      x = rk4Step(s, x, 0, turnMs / n);
      worst = std::max(worst, std::abs(std::hypot(x.x, x.y) - r));
    }
    EXPECT_LT(glm::distance(x, glm::dvec3(r, 0, 0)), 1e-3 * r) << "radius " << r << ", " << n << " steps of " << turnMs / n << " ms";
    EXPECT_LT(worst, 1e-3 * r);
  }
}

TEST(FlowIntegrator, PoiseuilleFlowGivesStraightLinesWithExactTransitTimes) {
  const double radius = 10, vmax = 500;  // mm, mm/s along z
  const VelocityField f = fieldOf({24, 24, 64}, 1, 0, [&](glm::dvec3 p, int) {
    const double r2 = (p.x * p.x + p.y * p.y) / (radius * radius);
    return glm::dvec3(0, 0, r2 < 1 ? vmax * (1 - r2) : 0.0);
  });
  const VelocitySampler s(f);
  const double length = 40;
  for (const glm::dvec3 start : {glm::dvec3(0.5, 0.5, -20), glm::dvec3(4.5, -2.5, -20), glm::dvec3(-6.5, 5.5, -20)}) {
    const double v = vmax * (1 - (start.x * start.x + start.y * start.y) / (radius * radius));
    const double transit = 1000.0 * length / v;
    glm::dvec3 x = start;
    const int n = 200;
    for (int k = 0; k < n; ++k) x = rk4Step(s, x, 0, transit / n);
    EXPECT_NEAR(x.x, start.x, 1e-12);
    EXPECT_NEAR(x.y, start.y, 1e-12);
    EXPECT_NEAR(x.z, start.z + length, 1e-4) << "at r " << std::hypot(start.x, start.y) << ": " << v << " mm/s";
  }
}

TEST(FlowIntegrator, FollowsAUniformFieldThatChangesInTimeExactly) {
  // Phase k: (100 + 50 k, -30 k, 20) mm/s, 40 ms apart, four phases (the cycle wraps to phase 0).
  const VelocityField f = fieldOf({128, 48, 24}, 4, 40.0, [](glm::dvec3, int k) { return glm::dvec3(100 + 50 * k, -30 * k, 20); });
  const VelocitySampler s(f);
  auto velocity = [](double t) {  // the piecewise-linear truth, periodic over 160 ms
    const double u = std::fmod(t, 160.0) / 40.0;
    const int k = static_cast<int>(u);
    const double a = u - k;
    const glm::dvec3 v0(100 + 50 * k, -30 * k, 20), v1(100 + 50 * ((k + 1) % 4), -30 * ((k + 1) % 4), 20);
    return v0 + a * (v1 - v0);
  };
  const glm::dvec3 start(-50, 10, -5);
  glm::dvec3 x = start, truth = start;
  const double dt = 4.0;  // ten steps a phase: none straddles a phase, where Simpson's rule is exact
  for (int k = 0; k < 80; ++k) {
    const double t = k * dt;
    x = rk4Step(s, x, t, dt);
    truth += (dt / 1000.0) * (velocity(t) + 4.0 * velocity(t + 0.5 * dt) + velocity(t + dt)) / 6.0;
  }
  EXPECT_LT(glm::distance(x, truth), 1e-9) << "after 320 ms";
  EXPECT_GT(glm::distance(truth, start), 40.0);
}

TEST(FlowIntegrator, ATimeThatIsNotANumberReadsTheFirstPhase) {
  const VelocityField f = fieldOf({8, 8, 8}, 3, 40.0, [](glm::dvec3, int k) { return glm::dvec3(10 + k, 0, 0); });
  const VelocitySampler s(f);
  const glm::dvec3 v = s.at(glm::dvec3(0.0), std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(v, glm::dvec3(10, 0, 0));
  EXPECT_TRUE(std::isfinite(s.at(glm::dvec3(0.0), -1e300).x)) << "a time far before the cycle";
}

TEST(FlowIntegrator, OutsideTheGridTheFieldIsZero) {
  const VelocityField f = fieldOf({4, 4, 4}, 1, 0, [](glm::dvec3, int) { return glm::dvec3(1, 2, 3); });
  const VelocitySampler s(f);
  bool inside = true;
  EXPECT_EQ(s.at(glm::dvec3(10, 0, 0), 0, &inside), glm::dvec3(0.0));
  EXPECT_FALSE(inside);
  EXPECT_NEAR(s.at(glm::dvec3(0.3, -0.2, 1.1), 0, &inside).y, 2.0, 1e-6);
  EXPECT_TRUE(inside);
}

FlowMask cylinderMask(const VelocityField& f, double radius) {
  std::vector<std::uint8_t> in(f.grid.voxelCount());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto n = f.grid.dims;
    const glm::dvec3 p = f.grid.worldFromIndex(glm::dvec3(static_cast<double>(static_cast<std::int64_t>(i) % n[0]),
                                                         static_cast<double>(static_cast<std::int64_t>(i) / n[0] % n[1]), 0));
    in[i] = p.x * p.x + p.y * p.y < radius * radius;
  }
  return FlowMask(f.grid, std::move(in));
}

TEST(Particles, StayInTheirMaskAndAreReseededWhenTheyLeave) {
  const double radius = 8;
  const VelocityField f = fieldOf({24, 24, 32}, 1, 0, [&](glm::dvec3 p, int) {
    const double r2 = (p.x * p.x + p.y * p.y) / (radius * radius);
    return glm::dvec3(0, 0, r2 < 1 ? 300 * (1 - r2) : 0.0);
  });
  const FlowMask mask = cylinderMask(f, radius - 1);
  ParticleOptions o;
  o.count = 3000;
  ParticleSystem ps(f, mask, o);
  ps.advanceTo(400);
  EXPECT_GT(ps.reseeded(), 100u) << "the flow carries particles out of the open ends";
  for (std::size_t i = 0; i < ps.count(); ++i) ASSERT_TRUE(mask.contains(ps.position(i))) << "particle " << i;
  FlowLines lines;
  ps.trails(lines);
  EXPECT_GT(lines.lineCount(), 2000u);
  for (std::size_t l = 0; l < lines.lineCount(); ++l) EXPECT_EQ(lines.lineClass[l], FlowClass::Laminar);
}

TEST(Particles, TheSameWhateverTheThreadCount) {
  const VelocityField f = fieldOf({32, 32, 8}, 3, 50, [](glm::dvec3 p, int k) { return (1.0 + k) * glm::dvec3(-20 * p.y, 20 * p.x, 5); });
  std::vector<std::uint8_t> all(f.grid.voxelCount(), 1);
  const FlowMask mask(f.grid, all);
  ParticleOptions o;
  o.count = 1000;
  o.threads = 1;
  ParticleSystem one(f, mask, o);
  o.threads = 2;
  ParticleSystem two(f, mask, o);
  one.advanceTo(300);
  two.advanceTo(300);
  for (std::size_t i = 0; i < one.count(); ++i) ASSERT_EQ(one.position(i), two.position(i)) << i;
  EXPECT_EQ(one.reseeded(), two.reseeded());
  FlowLines a, b;
  one.trails(a);
  two.trails(b);  // copied on two threads
  EXPECT_EQ(a.lineStart, b.lineStart);
  EXPECT_EQ(a.lineClass, b.lineClass);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.speedMmS, b.speedMmS);
  EXPECT_EQ(a.timeMs, b.timeMs);
}

TEST(Particles, AVortexWindsAndLaminarFlowDoesNot) {
  ParticleOptions o;
  o.count = 400;
  o.lifetimeMs = 1e9;
  o.trailMs = 100;
  // A vortex of 8 rad/s: 1.3 turns in a second.
  const VelocityField vortex = fieldOf({48, 48, 8}, 1, 0, [](glm::dvec3 p, int) { return glm::dvec3(-8 * p.y, 8 * p.x, 0); });
  std::vector<std::uint8_t> disc(vortex.grid.voxelCount());
  for (std::size_t i = 0; i < disc.size(); ++i) {
    const glm::dvec3 p = vortex.grid.worldFromIndex(glm::dvec3(static_cast<double>(i % 48), static_cast<double>(i / 48 % 48), 0));
    disc[i] = glm::length(glm::dvec2(p)) < 20;
  }
  ParticleSystem spinning(vortex, FlowMask(vortex.grid, disc), o);
  spinning.advanceTo(1000);
  std::size_t wound = 0;
  for (std::size_t i = 0; i < spinning.count(); ++i) wound += spinning.classOf(i) == FlowClass::Vortex;
  EXPECT_GE(wound, spinning.count() * 95 / 100) << "of " << spinning.count() << ", " << spinning.reseeded() << " reseeded";
  // Hiding laminar lines keeps the vortex lines as they are, in order.
  FlowLines every, vortices;
  spinning.trails(every);
  spinning.trails(vortices, true);
  std::size_t k = 0;
  for (std::size_t l = 0; l < every.lineCount(); ++l) {
    if (every.lineClass[l] != FlowClass::Vortex) continue;
    ASSERT_LT(k, vortices.lineCount());
    ASSERT_EQ(vortices.lineClass[k], FlowClass::Vortex);
    ASSERT_EQ(vortices.lineStart[k + 1] - vortices.lineStart[k], every.lineStart[l + 1] - every.lineStart[l]) << l;
    EXPECT_EQ(vortices.points[vortices.lineStart[k]], every.points[every.lineStart[l]]) << l;
    ++k;
  }
  EXPECT_EQ(k, vortices.lineCount());
  // Laminar: straight along a slowly bending course.
  const VelocityField bend = fieldOf({48, 48, 8}, 1, 0, [](glm::dvec3 p, int) { return glm::dvec3(150, 3 * p.x, 0); });
  std::vector<std::uint8_t> all(bend.grid.voxelCount(), 1);
  ParticleSystem straight(bend, FlowMask(bend.grid, all), o);
  straight.advanceTo(1000);
  for (std::size_t i = 0; i < straight.count(); ++i) ASSERT_EQ(straight.classOf(i), FlowClass::Laminar) << i;
  FlowLines none;
  straight.trails(none, true);
  EXPECT_EQ(none.lineCount(), 0u);
  EXPECT_TRUE(none.points.empty());
  EXPECT_GT(straight.reseeded(), 300u);
}

}  // namespace
}  // namespace tc
