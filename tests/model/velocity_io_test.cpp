// Every input form of a velocity field, the real fields of ../shared/data, and the refusals:
// grids that differ, a missing phase, several phases with no interval; NaN counted and zeroed.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "model/flow/float_image_io.h"
#include "model/flow/tmip.h"
#include "model/flow/velocity_io.h"
#include "model/input_error.h"
#include "model/io/volume_io.h"
#include "test_paths.h"

namespace tc {
namespace {

// A 6x5x4 grid, components (x, y + 10 k, phase k) in m/s at voxel (x, y, z), `frames` phases.
FloatImage testImage(int components, int frames, double spacing = 1.5) {
  FloatImage img;
  img.grid.dims = {6, 5, 4};
  img.grid.spacingMm = glm::dvec3(spacing, spacing, 2.0);
  img.grid.originMm = glm::dvec3(-3, 4, 10);
  img.components = components;
  img.frames = frames;
  img.frameSpacing = frames > 1 ? 40 : 0;
  for (int k = 0; k < frames; ++k)
    for (int z = 0; z < 4; ++z)
      for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 6; ++x) {
          const float v[3] = {static_cast<float>(x), static_cast<float>(y + 10 * k), static_cast<float>(k)};
          for (int c = 0; c < components; ++c) img.values.push_back(components == 3 ? v[c] : v[0] + 0.5f * static_cast<float>(z));
        }
  return img;
}

std::string errorOf(const VelocitySources& s) {
  try {
    readVelocityField(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(VelocityIo, ReadsThreeChannelImagesInEachFormat) {
  const auto dir = test::scratchDir("velocity-formats");
  for (const char* ext : {".mha", ".nii.gz", ".nrrd"}) {
    const std::string path = (dir / (std::string("v") + ext)).string();
    writeFloatImage(path, testImage(3, 1));
    VelocitySources s;
    s.fields = {path};
    const VelocityField f = readVelocityField(s);
    ASSERT_EQ(f.phases.size(), 1u) << ext;
    EXPECT_EQ(f.grid.dims, (std::array<std::int64_t, 3>{6, 5, 4})) << ext;
    EXPECT_NEAR(f.grid.spacingMm.z, 2.0, 1e-6) << ext;
    const std::size_t i = 3 + 6 * (2 + 5 * 1);  // voxel (3, 2, 1), m/s -> mm/s
    EXPECT_FLOAT_EQ(f.phases[0][3 * i], 3000.0f) << ext;
    EXPECT_FLOAT_EQ(f.phases[0][3 * i + 1], 2000.0f) << ext;
    EXPECT_TRUE(f.steady());
  }
}

TEST(VelocityIo, ReadsPhasesAsFilesAsA4dImageAndAsComponents) {
  const auto dir = test::scratchDir("velocity-phases");
  // One file per phase, numbered.
  FloatImage all = testImage(3, 3);
  VelocitySources perPhase;
  for (int k = 0; k < 3; ++k) {
    FloatImage one = testImage(3, 1);
    const std::size_t n = one.values.size();
    std::copy(all.values.begin() + static_cast<std::ptrdiff_t>(k * n), all.values.begin() + static_cast<std::ptrdiff_t>((k + 1) * n), one.values.begin());
    perPhase.fields.push_back((dir / ("phase_0" + std::to_string(k) + ".mha")).string());
    writeFloatImage(perPhase.fields.back(), one);
  }
  perPhase.phaseMs = 40;
  perPhase.unit = VelocityUnit::CentimetresPerSecond;
  const VelocityField a = readVelocityField(perPhase);
  ASSERT_EQ(a.phases.size(), 3u);
  EXPECT_DOUBLE_EQ(a.phaseMs, 40);
  EXPECT_FLOAT_EQ(a.phases[2][3 * 7 + 1], 10.0f * (1 + 10 * 2));  // voxel (1, 1, 0), phase 2, cm/s -> mm/s
  // The same as one 4D NIfTI; its 4th spacing is the interval.
  VelocitySources fourD;
  fourD.fields = {(dir / "all.nii.gz").string()};
  writeFloatImage(fourD.fields[0], all);
  fourD.unit = VelocityUnit::CentimetresPerSecond;
  const VelocityField b = readVelocityField(fourD);
  ASSERT_EQ(b.phases.size(), 3u);
  EXPECT_NEAR(b.phaseMs, 40, 1e-6);
  EXPECT_EQ(a.phases, b.phases);
  // Per component, each a 4D MetaImage.
  VelocitySources comps;
  for (int c = 0; c < 3; ++c) {
    FloatImage one = testImage(1, 3);
    for (std::size_t i = 0; i < one.values.size(); ++i) one.values[i] = all.values[3 * i + static_cast<std::size_t>(c)];
    const std::string path = (dir / ("v" + std::string(1, "xyz"[c]) + ".mha")).string();
    writeFloatImage(path, one);
    (c == 0 ? comps.vx : c == 1 ? comps.vy : comps.vz).push_back(path);
  }
  comps.unit = VelocityUnit::CentimetresPerSecond;
  const VelocityField c = readVelocityField(comps);
  EXPECT_EQ(c.phases, a.phases);
  EXPECT_NEAR(c.phaseMs, 40, 1e-6);
}

TEST(VelocityIo, RefusesGridsThatDifferAMissingPhaseAndNoInterval) {
  const auto dir = test::scratchDir("velocity-refusals");
  const std::string p0 = (dir / "v_00.mha").string(), p1 = (dir / "v_01.mha").string(), p3 = (dir / "v_03.mha").string();
  writeFloatImage(p0, testImage(3, 1));
  writeFloatImage(p1, testImage(3, 1, 1.25));
  writeFloatImage(p3, testImage(3, 1));
  VelocitySources s;
  s.phaseMs = 40;
  s.fields = {p0, p1};
  EXPECT_NE(errorOf(s).find("v_01.mha: grid 6x5x4 at 1.25x1.25x2 mm differs from"), std::string::npos) << errorOf(s);
  s.fields = {p0, p3};
  EXPECT_NE(errorOf(s).find("v_03.mha: phase 3 follows phase 0: phase 1 is missing"), std::string::npos) << errorOf(s);
  writeFloatImage(p1, testImage(3, 1));
  s.fields = {p0, p1};
  s.phaseMs = std::nan("");
  EXPECT_NE(errorOf(s).find("2 phases but no interval between them: give --phase-ms"), std::string::npos) << errorOf(s);
  s.fields = {(dir / "none.mha").string()};
  EXPECT_NE(errorOf(s).find("none.mha"), std::string::npos) << errorOf(s);
  const std::string scalar = (dir / "scalar.mha").string();
  writeFloatImage(scalar, testImage(1, 1));
  s.fields = {scalar};
  EXPECT_NE(errorOf(s).find("scalar.mha: 1 component per voxel, expected 3"), std::string::npos) << errorOf(s);
}

TEST(VelocityIo, CountsNonFiniteComponentsAndTreatsThemAsZero) {
  const auto dir = test::scratchDir("velocity-nan");
  FloatImage img = testImage(3, 1);
  img.values[3 * 10] = std::nanf("");
  img.values[3 * 11 + 2] = INFINITY;
  const std::string path = (dir / "v.mha").string();
  writeFloatImage(path, img);
  VelocitySources s;
  s.fields = {path};
  const VelocityField f = readVelocityField(s);
  EXPECT_EQ(f.nonFiniteCount, 2u);
  EXPECT_EQ(f.phases[0][3 * 10], 0.0f);
  EXPECT_EQ(f.phases[0][3 * 11 + 2], 0.0f);
  for (float v : f.phases[0]) ASSERT_TRUE(std::isfinite(v));
}

TEST(VelocityIo, ReadsTheRealAortaFlowAndTheCarotidVectors) {
  VelocitySources aorta;
  aorta.fields = {test::dataPath("4dflownet-aorta-flow/velocity.mha")};
  const VelocityField f = readVelocityField(aorta);
  EXPECT_EQ(f.grid.dims, (std::array<std::int64_t, 3>{42, 38, 36}));
  const Volume mask = readVolume(test::dataPath("4dflownet-aorta-flow/mask.mha"));
  const std::vector<float> speed = speedOf(f, 0);
  double sum = 0, top = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < speed.size(); ++i)
    if (mask.stored()[i] > mask.toStored(0.5)) sum += speed[i], ++n, top = std::max(top, double(speed[i]));
  // Its SOURCE.md: mean speed in the lumen 0.46 m/s, maximum 0.86.
  EXPECT_NEAR(sum / n, 460, 10);
  EXPECT_NEAR(top, 860, 10);
  VelocitySources carotid;
  carotid.fields = {test::dataPath("vtk-carotid-pcmra/carotid.vtk")};
  carotid.unit = VelocityUnit::MillimetresPerSecond;
  const VelocityField c = readVelocityField(carotid);
  EXPECT_EQ(c.grid.dims, (std::array<std::int64_t, 3>{76, 49, 45}));
  EXPECT_NEAR(c.maxSpeedMmS(), 22.7, 0.1);
}

TEST(VelocityIo, TheTmipIsTheLargestOverThePhases) {
  const auto dir = test::scratchDir("velocity-tmip");
  VelocitySources s;
  s.fields = {(dir / "all.mha").string()};
  writeFloatImage(s.fields[0], testImage(3, 3));
  s.unit = VelocityUnit::MillimetresPerSecond;
  const VelocityField f = readVelocityField(s);
  const Volume t = speedTmip(f);
  // Voxel (2, 1, 0): phase 2 is the fastest, (2, 21, 2).
  EXPECT_NEAR(t.sampleValue(glm::dvec3(2, 1, 0)), std::sqrt(4 + 441 + 4), 1e-2);
  const std::string mag = (dir / "mag.mha").string();
  writeFloatImage(mag, testImage(1, 3));
  const Volume m = magnitudeTmip({mag}, &f.grid);
  EXPECT_NEAR(m.sampleValue(glm::dvec3(4, 0, 3)), 4 + 1.5, 1e-3);
  FloatImage other = testImage(1, 1, 1.25);
  writeFloatImage(mag, other);
  EXPECT_THROW(magnitudeTmip({mag}, &f.grid), InputError);
}

TEST(VelocityIo, AFlippedAnisotropicGridTurnsItsComponentsIntoTheWorld) {
  const auto dir = test::scratchDir("velocity-flipped");
  FloatImage img = testImage(3, 1, 0.5);  // 0.5 x 0.5 x 2 mm voxels
  img.grid.direction = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));  // x runs to -x
  const std::string path = (dir / "flipped.nii.gz").string();
  writeFloatImage(path, img);
  VelocitySources s;
  s.fields = {path};
  s.unit = VelocityUnit::MillimetresPerSecond;
  const VelocityField f = readVelocityField(s);
  EXPECT_NEAR(f.grid.direction[0][0], -1.0, 1e-9);
  EXPECT_NEAR(f.grid.spacingMm.z, 2.0, 1e-6);
  // Voxel (3, 2, 1) holds (3, 2, 0) along the image's axes: (-3, 2, 0) in the world.
  const std::size_t i = 3 + 6 * (2 + 5 * 1);
  EXPECT_FLOAT_EQ(f.phases[0][3 * i], -3.0f);
  EXPECT_FLOAT_EQ(f.phases[0][3 * i + 1], 2.0f);
  // The sampler finds that voxel at its world position.
  const VelocitySampler sampler(f);
  const glm::dvec3 v = sampler.at(f.grid.worldFromIndex(glm::dvec3(3, 2, 1)), 0);
  EXPECT_NEAR(v.x, -3.0, 1e-5);
  EXPECT_NEAR(v.y, 2.0, 1e-5);
}

}  // namespace
}  // namespace tc
