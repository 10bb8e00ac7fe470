// Case study 6.2 on the coronary phantom around the real clinical coronary tree: the phantom
// holds what it says where it says, the wall's densities come out of the intensity profile
// volumes, TF_2D and TF_3D show the wall and the hard plaque and hide blood and fat, and the
// designed stenoses are measured at their places.
#include <gtest/gtest.h>

#include "model/coronary_phantom.h"
#include "model/io/tree_io.h"
#include "model/transfer_presets.h"
#include "renderer/reformat/lumen_profile.h"
#include "renderer/reformat/wall_profile.h"
#include "test_paths.h"

namespace tc {
namespace {

const CoronaryPhantom& coronary() {
  static const CoronaryPhantom p = makeCoronaryPhantom(readTree(test::dataPath("coronary-centrelines-vtk/721A_Centreline.vtk")));
  return p;
}

double valueAt(const Volume& v, const glm::dvec3& p) { return v.sampleValue(v.indexFromWorld(p)); }

TEST(CoronaryPhantom, HoldsBloodWallAndPlaquesWhereItSays) {
  const CoronaryPhantom& ph = coronary();
  ASSERT_EQ(ph.plaques.size(), 3u);
  const VesselTree& t = ph.scene.tree;
  const TubePoint p = t.pointsOf(0)[10];
  EXPECT_NEAR(valueAt(ph.scene.volume, p.positionMm), ph.style.blood, 80) << "the lumen's centre";
  const glm::dvec3 side = glm::normalize(glm::cross(t.pointsOf(0)[11].positionMm - p.positionMm, glm::dvec3(0, 0, 1)));
  EXPECT_NEAR(valueAt(ph.scene.volume, p.positionMm + (p.radiusMm + 0.5 * ph.style.wallMm) * side), ph.style.wall, 80) << "the wall";
  EXPECT_NEAR(valueAt(ph.scene.volume, p.positionMm + (p.radiusMm + ph.style.wallMm + 2.0) * side), ph.style.fat, 80) << "the fat";
  EXPECT_GT(valueAt(ph.scene.volume, ph.plaques[2].centreMm), 600) << "the calcified spot";
}

TEST(PlaqueTransferFunctions, WallFromProfileVolumesAndWhatTheFunctionsShow) {
  const CoronaryPhantom& ph = coronary();
  const WallEstimate wall = estimateWall(ph.scene.volume, ph.scene.tree);
  ASSERT_TRUE(wall.ok);
  EXPECT_NEAR(wall.mu, ph.style.wall, 15);
  EXPECT_LT(wall.sigma, 60);
  EXPECT_GT(wall.rays, 200);
  const GaussianFit blood = fitGaussian(vesselHistogram(ph.scene.volume, ph.scene.tree, {}, 256));
  ASSERT_TRUE(blood.ok);
  EXPECT_NEAR(blood.mu, ph.style.blood, 30);
  const double t = blood.mu + 3 * blood.sigma;
  EXPECT_GT(t, ph.style.blood);
  EXPECT_LT(t, ph.style.calcium);
  const TransferFunction tf2 = coronaryTransferFunction(blood, wall.mu, wall.sigma, true), tf3 = coronaryTransferFunction(blood, wall.mu, wall.sigma, false);
  EXPECT_LT(tf2.classify(ph.style.fat).a, 0.01f);
  EXPECT_LT(tf2.classify(ph.style.blood).a, 0.01f);
  EXPECT_GT(tf2.classify(ph.style.wall).a, 0.7f);
  EXPECT_GT(tf2.classify(ph.style.softPlaque).a, 0.3f) << "soft plaque at the wall interval's low end";
  EXPECT_GT(tf2.classify(ph.style.wall).g, tf2.classify(ph.style.wall).r) << "the fibrous wall green";
  EXPECT_GT(tf2.classify(ph.style.softPlaque).b, tf2.classify(ph.style.wall).b) << "soft plaque towards blue and pink";
  EXPECT_GT(tf2.classify(ph.style.calcium).a, 0.85f);
  EXPECT_LT(tf3.classify(ph.style.wall).a, 0.2f) << "a faint wall in 3D";
  EXPECT_GT(tf3.classify(ph.style.calcium).a, 0.85f);
}

TEST(CoronaryPhantom, DesignedStenosesAreMeasuredAtTheirPlaces) {
  const CoronaryPhantom& ph = coronary();
  for (const PlaqueSite& site : ph.plaques) {
    if (site.degree == 0) continue;
    const VesselTree& t = ph.scene.tree;
    const VesselPath path = pathAlongTree(t, {t.vessels()[static_cast<std::size_t>(site.vesselIndex)].id, -1}, nullptr, {0.1, 0});
    const double at = path.samples[path.nearestSample(site.centreMm)].arcMm;
    const LumenProfile profile = measureLumen(ph.scene.volume, path);
    const auto it = std::find_if(profile.stenoses.begin(), profile.stenoses.end(), [&](const Stenosis& s) { return std::abs(s.arcMm - at) < 2; });
    ASSERT_NE(it, profile.stenoses.end()) << "no lesion at " << at << " mm";
    EXPECT_NEAR(it->percent, 100 * site.degree, 10) << "at " << at << " mm";
  }
}

}  // namespace
}  // namespace tc
