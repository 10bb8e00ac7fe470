// The flow phantom: divergence-free within a stated bound, its files read back the same in
// every form, particles kept in the lumen, the aneurysm's vortex told from the tube's laminar
// flow.
#include <cmath>

#include <gtest/gtest.h>

#include "model/flow/flow_phantom.h"
#include "model/flow/particles.h"
#include "model/flow/velocity_io.h"
#include "flow_fixtures.h"
#include "test_paths.h"

namespace tc {
namespace {

using test::flowPhantom;

TEST(FlowPhantom, FollowsTheRealWaveformAndIsDivergenceFree) {
  const FlowPhantom& p = flowPhantom();
  ASSERT_EQ(p.field.phases.size(), 19u);
  EXPECT_DOUBLE_EQ(p.field.phaseMs, 50);
  // The waveform of flow4d-inlet-profiles' SOURCE.md: mean inlet speed 0.033 m/s at phase 0, 0.32 at 5.
  const std::vector<double> w = readInletWaveform(test::dataPath("flow4d-inlet-profiles"));
  EXPECT_NEAR(w[0], 0.033, 0.002);
  EXPECT_NEAR(w[5], 0.32, 0.01);
  // The tube's centreline speed at the arc's middle, away from the sac: twice the mean.
  const VelocitySampler s(p.field);
  EXPECT_NEAR(glm::length(s.at(glm::dvec3(20 * std::cos(0.7), 20 * std::sin(0.7), 0), 5 * 50.0)), 2000 * w[5], 0.02 * 2000 * w[5]);
  for (std::size_t k = 0; k < p.field.phases.size(); ++k) EXPECT_LT(relativeDivergence(p.field, k, p.lumen), 0.005) << "phase " << k;
}

TEST(FlowPhantom, ParticlesStayInTheLumenAndTheVortexIsToldFromTheTube) {
  const FlowPhantom& p = flowPhantom();
  ParticleOptions o;
  o.count = 4000;
  ParticleSystem ps(p.field, FlowMask(p.field.grid, p.lumen), o, -2 * p.field.cycleMs());
  ps.advanceTo(5 * p.field.phaseMs);
  const FlowPhantomGeometry& g = p.geometry;
  int sac = 0, sacVortex = 0, tube = 0, tubeVortex = 0;
  for (std::size_t i = 0; i < ps.count(); ++i) {
    const glm::dvec3 x = ps.position(i);
    ASSERT_LE(g.lumenDistance(x), p.field.grid.spacingMm.x) << "particle " << i << " ends outside the lumen";
    const bool vortex = ps.classOf(i) == FlowClass::Vortex;
    if (g.sacDistance(x) < -1 && g.tubeDistance(x) > 1) ++sac, sacVortex += vortex;
    if (g.tubeDistance(x) < 0 && g.sacDistance(x) > 2 && g.branchDistance(x) > 1) ++tube, tubeVortex += vortex;
  }
  ASSERT_GT(sac, 100);
  ASSERT_GT(tube, 1000);
  EXPECT_GE(sacVortex, 0.9 * sac) << sacVortex << " of " << sac << " path lines in the aneurysm are vortex";
  EXPECT_LE(tubeVortex, 0.05 * tube) << tubeVortex << " of " << tube << " path lines in the tube are vortex";
}

TEST(FlowPhantom, ItsFilesReadBackTheSameInEveryForm) {
  const FlowPhantom& p = flowPhantom();
  const std::string dir = test::scratchDir("flow-phantom").string();
  writeFlowPhantom(dir, p);
  VelocitySources perPhase;
  for (int k = 0; k < 19; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/velocity_%02d.mha", k);
    perPhase.fields.push_back(dir + name);
  }
  perPhase.phaseMs = 50;
  VelocitySources fourD;
  fourD.fields = {dir + "/velocity.nii.gz"};
  VelocitySources components;
  components.vx = {dir + "/vx.nrrd"};
  components.vy = {dir + "/vy.nrrd"};
  components.vz = {dir + "/vz.nrrd"};
  for (const VelocitySources* s : {&perPhase, &fourD, &components}) {
    const VelocityField f = readVelocityField(*s);
    ASSERT_EQ(f.phases.size(), 19u);
    EXPECT_NEAR(f.phaseMs, 50, 1e-6);
    EXPECT_TRUE(f.grid.sameAs(p.field.grid));
    for (std::size_t k = 0; k < 19; k += 6)
      for (std::size_t i = 0; i < f.phases[k].size(); i += 97) ASSERT_NEAR(f.phases[k][i], p.field.phases[k][i], 1e-3) << "phase " << k << ", " << i;
  }
  VelocitySources vtk;
  vtk.fields = {dir + "/velocity.vtk"};
  const VelocityField v = readVelocityField(vtk);
  ASSERT_EQ(v.phases.size(), 1u);
  for (std::size_t i = 0; i < v.phases[0].size(); i += 97) ASSERT_NEAR(v.phases[0][i], p.field.phases[0][i], 1e-3) << i;
}

}  // namespace
}  // namespace tc
