// The compositing casts called directly: MIP through one vessel's interval is the selective MIP,
// the block cast keeps to its stride, jumping over bricks changes no bit of any block mode, and
// settings that cannot be rendered are refused.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "renderer/cast/composite_cast.h"
#include "renderer/cast/selective_mip.h"
#include "renderer/cast/min_max_bricks.h"
#include "model/transfer_presets.h"
#include <cstring>

namespace tc {
namespace {

struct OneVessel {
  Scene scene;
  Camera camera;
  OneVessel() {
    scene.volume = test::volumeOf({24, 24, 24}, glm::dvec3(1.0), glm::dvec3(-11.5), glm::dmat3(1.0), [](glm::dvec3 p) {
      return 1000.0 * std::exp(-(p.x * p.x + p.y * p.y) / 8.0) + 10.0 * (p.z + 12.0);
    });
    scene.tree = test::treeOf({test::straight(1, glm::dvec3(0, 0, -10), glm::dvec3(0, 0, 10), 6, 3.0)});
    camera = Camera::fitted(scene.tree.bounds(true), 30, 10, 1.0, 30, 40, 40);
  }
};

TEST(CompositeCast, MipThroughOneVesselIsTheSelectiveMip) {
  const OneVessel s;
  TilePool pool(2);
  TubeProjector projector;
  Footprint fp;
  projector.project(s.scene.tree, {}, s.camera, {}, true, pool, fp);
  const ModeSettings mip;
  const CompositeSetup setup{mip, deriveModeConstants(s.scene.volume, mip), nullptr};
  Frame composite, plain;
  castSelectiveComposite(s.scene.volume, s.scene.tree, fp, s.camera, setup, 0.5, pool, composite);
  castSelectiveMip(s.scene.volume, s.scene.tree, fp, s.camera, SampleSettings{0.5, false}, pool, plain);
  int compared = 0;
  for (std::size_t i = 0; i < plain.value.size(); ++i) {
    ASSERT_EQ(composite.vesselId[i], plain.vesselId[i]) << i;
    ASSERT_EQ(std::isnan(composite.value[i]), std::isnan(plain.value[i])) << i;
    if (std::isnan(plain.value[i])) continue;
    EXPECT_EQ(composite.value[i], plain.value[i]) << "pixel " << i;
    ++compared;
  }
  EXPECT_GT(compared, 100);
}

TEST(CompositeCast, BlockStrideCastsOnlyItsPixels) {
  const OneVessel s;
  TilePool pool(2);
  const ModeSettings mip;
  const CompositeSetup setup{mip, deriveModeConstants(s.scene.volume, mip), nullptr};
  Frame f;
  castBlockComposite(s.scene.volume, nullptr, s.camera, setup, 0.5, pool, f, 3);
  int cast = 0;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      const bool has = !std::isnan(f.value[f.index(x, y)]);
      if (x % 3 || y % 3) {
        EXPECT_FALSE(has) << x << "," << y;
      }
      cast += has;
    }
  EXPECT_GT(cast, 50);
}

// A bright curved tube in a dim, noisy background (a TMIP's look), seen obliquely.
struct NoisyTube {
  Scene scene;
  Camera camera;
  NoisyTube() {
    scene.volume = test::volumeOf({48, 40, 36}, glm::dvec3(0.75, 0.75, 1.0), glm::dvec3(-18, -15, -18), glm::dmat3(1.0), [](glm::dvec3 p) {
      const double d = std::hypot(std::hypot(p.x, p.z) - 10.0, p.y);
      const double noise = std::fmod(std::abs(std::sin(12.9898 * p.x + 78.233 * p.y + 37.719 * p.z) * 43758.5453), 1.0);
      return 100.0 + 40.0 * noise + (d < 4.0 ? 800.0 : 0.0);
    });
    Bounds box;
    box.add(glm::dvec3(-18)), box.add(glm::dvec3(18));
    camera = Camera::fitted(box, 35, 25, 1.0, 30, 64, 64);
  }
};

TEST(CompositeCast, BricksChangeNoBitOfTheBlockModes) {
  const NoisyTube s;
  TilePool pool(2);
  const MinMaxBricks bricks(s.scene.volume);
  const TransferFunction tf = defaultTransferFunction(s.scene.volume, s.scene.tree);
  const VolumeSampler sampler(s.scene.volume);
  for (auto [mode, loopback, shading] : {std::tuple{Compositing::Dvr, false, false}, {Compositing::Dvr, true, false}, {Compositing::Dvr, false, true},
                                         {Compositing::Mip, true, false}, {Compositing::Mida, false, false}}) {
    ModeSettings m;
    m.compositing = mode;
    m.loopback.enabled = loopback;
    m.loopback.thresholdValue = 500;  // the tube: bricks of background hold no structure
    m.shading = shading;
    const Classifier classifier(tf, s.scene.volume, stepMmFor(sampler, 0.5), sampler.minSpacingMm(), false);
    CompositeSetup plain{m, deriveModeConstants(s.scene.volume, m), &classifier};
    CompositeSetup skipping = plain;
    skipping.bricks = &bricks;
    Frame a, b;
    const CastStats all = castBlockComposite(s.scene.volume, nullptr, s.camera, plain, 0.5, pool, a);
    const CastStats fewer = castBlockComposite(s.scene.volume, nullptr, s.camera, skipping, 0.5, pool, b);
    const std::string what = std::string(compositingName(mode)) + (loopback ? " loopback" : "") + (shading ? " shaded" : "");
    ASSERT_EQ(std::memcmp(a.value.data(), b.value.data(), a.value.size() * sizeof(float)), 0) << what;
    ASSERT_EQ(std::memcmp(a.depthMm.data(), b.depthMm.data(), a.depthMm.size() * sizeof(float)), 0) << what;
    ASSERT_EQ(a.rgba.size(), b.rgba.size()) << what;
    if (!a.rgba.empty()) {
      ASSERT_EQ(std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(float)), 0) << what;
    }
    if (mode != Compositing::Mida) {
      EXPECT_LT(fewer.samples, all.samples) << what << ": nothing was skipped";
    } else {
      EXPECT_EQ(fewer.samples, all.samples) << what << ": MIDA has nothing to skip";
    }
  }
}

TEST(CompositeCast, RefusesWhatCannotBeRendered) {
  const OneVessel s;
  TilePool pool(1);
  ModeSettings dvr;
  dvr.compositing = Compositing::Dvr;
  const CompositeSetup noClassifier{dvr, deriveModeConstants(s.scene.volume, dvr), nullptr};
  Frame f;
  EXPECT_THROW(castBlockComposite(s.scene.volume, nullptr, s.camera, noClassifier, 0.5, pool, f), std::invalid_argument);
  TubeProjector projector;
  Footprint noLayers;
  projector.project(s.scene.tree, {}, s.camera, {}, false, pool, noLayers);
  const ModeSettings mip;
  const CompositeSetup setup{mip, deriveModeConstants(s.scene.volume, mip), nullptr};
  EXPECT_THROW(castSelectiveComposite(s.scene.volume, s.scene.tree, noLayers, s.camera, setup, 0.5, pool, f), std::invalid_argument);
}

TEST(CompositeCast, ModeConstantsFollowTheVolume) {
  const OneVessel s;
  ModeSettings m;
  m.cvpFraction = 0.5;
  m.loopback.enabled = true;
  const ModeConstants c = deriveModeConstants(s.scene.volume, m, 123.0);
  const double mid = 0.5 * (s.scene.volume.valueMin() + s.scene.volume.valueMax());
  EXPECT_NEAR(c.cvpThresholdStored, s.scene.volume.toStored(mid), 1.0);
  EXPECT_NEAR(c.loopbackThresholdStored, s.scene.volume.toStored(123.0), 1.0) << "the median given";
  EXPECT_NEAR(c.loopbackDistanceMm, std::sqrt(3.0), 1e-12) << "one voxel diagonal";
}

}  // namespace
}  // namespace tc
