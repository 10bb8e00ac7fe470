// The lumen measured along a path against the stenosis phantom's known radii: areas within 2 %,
// the three stenoses within 5 points, where they are; a path in a volume's corner or off the
// vessel measures nothing rather than something wrong.
#include <gtest/gtest.h>

#include <cmath>

#include "model/stenosis_phantom.h"
#include "renderer/reformat/lumen_profile.h"

namespace tc {
namespace {

struct Measured {
  StenosisPhantomOptions options;
  Scene scene;
  VesselPath path;
  LumenProfile profile;
};

Measured measuredPhantom(const StenosisPhantomOptions& o) {
  Measured m{o, makeStenosisPhantom(o), {}, {}};
  m.path = pathAlongTree(m.scene.tree, {1, -1}, nullptr, {0.1, 0});
  m.profile = measureLumen(m.scene.volume, m.path);
  return m;
}

const Measured& straight() {
  static const Measured m = measuredPhantom({});
  return m;
}

TEST(LumenProfile, HealthyAreaWithinTwoPercent) {
  const Measured& m = straight();
  const double truth = M_PI * m.options.radiusMm * m.options.radiusMm;
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < m.path.samples.size(); ++i) {
    const double s = m.path.samples[i].arcMm;
    if (s < 8 || s > 72 || stenosisRadiusAt(m.options, s) < m.options.radiusMm) continue;  // healthy, away from the ends
    ASSERT_FALSE(std::isnan(m.profile.samples[i].areaMm2)) << "at " << s << " mm";
    sum += m.profile.samples[i].areaMm2, ++n;
    EXPECT_NEAR(m.profile.samples[i].areaMm2, truth, 0.04 * truth) << "at " << s << " mm";
  }
  ASSERT_GT(n, 100);
  EXPECT_NEAR(sum / n, truth, 0.02 * truth);
}

TEST(LumenProfile, DiametersFollowTheKnownRadii) {
  const Measured& m = straight();
  // Where the radius changes fast the round cones' cross-section is wider than the point's
  // radius (the cone's wall leans): judged where it is flat.
  double worst = 0, at = 0;
  for (std::size_t i = 0; i < m.path.samples.size(); ++i) {
    const double s = m.path.samples[i].arcMm;
    if (s < 8 || s > 72 || std::abs(stenosisRadiusAt(m.options, s + 0.5) - stenosisRadiusAt(m.options, s - 0.5)) > 0.05) continue;
    const double d = 2 * stenosisRadiusAt(m.options, s);
    const double e = std::max(std::abs(m.profile.samples[i].dMinMm - d), std::abs(m.profile.samples[i].dMaxMm - d));
    if (e > worst) worst = e, at = s;
  }
  EXPECT_LT(worst, 0.3) << "largest diameter error, mm (voxel 0.4 mm), at " << at << " mm";
}

void expectStenoses(const Measured& m) {
  ASSERT_EQ(m.profile.stenoses.size(), m.options.stenoses.size());
  for (const StenosisSite& site : m.options.stenoses) {
    const auto it = std::find_if(m.profile.stenoses.begin(), m.profile.stenoses.end(), [&](const Stenosis& s) { return std::abs(s.arcMm - site.arcMm) < 1.0; });
    ASSERT_NE(it, m.profile.stenoses.end()) << "no stenosis found at " << site.arcMm << " mm";
    EXPECT_NEAR(it->percent, 100 * site.degree, 5.0) << "at " << site.arcMm << " mm";
    EXPECT_NEAR(it->referenceMm, 2 * m.options.radiusMm, 0.2);
    EXPECT_LT(it->startMm, site.arcMm);
    EXPECT_GT(it->endMm, site.arcMm);
  }
}

TEST(LumenProfile, StenosesOf30_50_70PercentWithinFivePoints) { expectStenoses(straight()); }

TEST(LumenProfile, StenosesOnAnObliqueVesselWithMoreNoise) {
  StenosisPhantomOptions o;
  o.axis = {1, 2, 3};
  o.noiseScale = 3;
  o.radiusMm = 2.0;
  expectStenoses(measuredPhantom(o));
}

TEST(LumenProfile, StenosesOnAnisotropicFlippedVoxels) {
  StenosisPhantomOptions o;
  o.axis = {0, 1, 1};
  o.spacingMm = {0.35, 0.5, 0.8};
  o.gridDirection = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1));
  expectStenoses(measuredPhantom(o));
}

TEST(LumenProfile, NoStenosisOnAHealthyVessel) {
  StenosisPhantomOptions o;
  o.stenoses.clear();
  EXPECT_TRUE(measuredPhantom(o).profile.stenoses.empty());
}

TEST(LumenProfile, APathOffTheVesselMeasuresNothing) {
  const Measured& m = straight();
  std::vector<TubePoint> off;
  for (int i = 0; i <= 20; ++i) off.push_back({glm::dvec3(6.5, 6.5, 10 + i), 3.0});  // beside the vessel, in tissue
  const VesselPath path = pathThrough(off, {0.5, 0});
  const LumenProfile p = measureLumen(m.scene.volume, path);
  for (const LumenSample& s : p.samples) EXPECT_TRUE(std::isnan(s.dMinMm)) << s.dMinMm << " mm from " << s.hits << " hits";
}

}  // namespace
}  // namespace tc
