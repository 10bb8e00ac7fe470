// The classifier: its 1D table follows the transfer function, opacities are corrected for the
// step (a slab of the reference length keeps its opacity at any step), and a constant segment
// pre-integrates to the post-classified sample.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "render_fixtures.h"
#include "renderer/modes/classification.h"

namespace tc {
namespace {

TransferFunction ramp() {
  TransferFunction tf;
  tf.points = {{0, {0, 0, 0}, 0.0f}, {1000, {1, 0.5f, 0.25f}, 0.8f}};
  return tf;
}

Volume rampVolume() {
  return test::volumeOf({8, 2, 2}, glm::dvec3(0.5), glm::dvec3(0), glm::dmat3(1.0),
                        [](glm::dvec3 p) { return p.x * 2000.0 / 3.5; });
}

TEST(Classification, TableFollowsTheTransferFunction) {
  const Volume v = rampVolume();
  const TransferFunction tf = ramp();
  const Classifier c(tf, v, 0.5, 0.5, false);  // step = reference: no correction
  for (double value : {0.0, 125.0, 500.0, 999.0, 1500.0}) {
    const float stored = static_cast<float>(v.toStored(value));
    const Rgba want = tf.classify(value);
    const SampleColour got = c.at(stored);
    EXPECT_NEAR(got.r, want.r, 2e-3) << "value " << value;
    EXPECT_NEAR(got.g, want.g, 2e-3) << "value " << value;
    EXPECT_NEAR(got.a, want.a, 2e-3) << "value " << value;
    EXPECT_NEAR(c.rawOpacity(stored), want.a, 2e-3) << "value " << value;
  }
}

// Samples below transparentBelow() are skipped without a lookup: each must classify wholly
// transparent, and the bound must sit within two entries of the first visible value.
TEST(Classification, EverySampleBelowTheTransparentBoundIsTransparent) {
  const Volume v = rampVolume();
  TransferFunction tf;
  tf.points = {{0, {0, 0, 0}, 0.0f}, {600, {1, 1, 1}, 0.0f}, {601, {1, 1, 1}, 0.5f}, {2000, {1, 1, 1}, 0.5f}};
  const Classifier c(tf, v, 0.5, 0.5, false);
  const float bound = c.transparentBelow(), firstVisible = static_cast<float>(v.toStored(600));
  EXPECT_LE(bound, firstVisible);
  const float entry = static_cast<float>((v.storedMax - v.storedMin) / 4095.0);
  EXPECT_GE(bound, firstVisible - 2 * entry);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> near(bound - 4 * entry, bound);
  for (int k = 0; k < 100000; ++k) {
    const float s = k % 2 ? near(rng) : std::nextafter(bound, -1e30f) - static_cast<float>(k % 100) * 1e-3f;
    if (s < bound) {
      ASSERT_EQ(c.at(s).a, 0.0f) << "stored " << s;
    }
  }
  EXPECT_EQ(Classifier(ramp(), v, 0.5, 0.5, false).transparentBelow(), -std::numeric_limits<float>::infinity())
      << "opaque from the first entry on: no bound";
}

TEST(Classification, OpacityIsCorrectedForTheStep) {
  const Volume v = rampVolume();
  const float stored = static_cast<float>(v.toStored(500.0));
  const float a = ramp().classify(500.0).a;
  for (double step : {0.125, 0.25, 1.0}) {
    const Classifier c(ramp(), v, step, 0.5, false);
    const float aStep = c.at(stored).a;
    EXPECT_NEAR(aStep, 1.0 - std::pow(1.0 - a, step / 0.5), 1e-4) << "step " << step;
    // Composited over one reference length, the slab keeps the function's opacity.
    const double steps = 0.5 / step;
    EXPECT_NEAR(1.0 - std::pow(1.0 - aStep, steps), a, 1e-4) << "step " << step;
    EXPECT_NEAR(c.correctFor(aStep, 0.5), a, 1e-4) << "step " << step;
  }
}

TEST(Classification, ConstantSegmentPreIntegratesToThePostClassifiedSample) {
  const Volume v = rampVolume();
  const Classifier c(ramp(), v, 0.5, 0.5, true);
  ASSERT_TRUE(c.preIntegrated());
  for (double value : {200.0, 600.0}) {
    const float stored = static_cast<float>(v.toStored(value));
    const SampleColour seg = c.segment(stored, stored), post = c.at(stored);
    EXPECT_NEAR(seg.a, post.a, 0.02) << "value " << value;
    EXPECT_NEAR(seg.r, post.r * post.a, 0.02) << "premultiplied, value " << value;
  }
}

TEST(Classification, TwoDFunctionsAreEvaluatedPerSample) {
  const Volume v = rampVolume();
  TransferFunction tf;
  tf.kind = TransferFunction::Kind::TwoD;
  Widget2D w;
  w.valueLo = 100;
  w.valueHi = 900;
  w.gradientLo = 0;
  w.gradientHi = 10;
  w.opacity = 0.5f;
  tf.widgets = {w};
  const Classifier c(tf, v, 0.5, 0.5, false);
  ASSERT_TRUE(c.twoD());
  const float stored = static_cast<float>(v.toStored(500.0));
  EXPECT_NEAR(c.at(stored, 5.0f).a, 0.5f, 1e-4) << "inside the widget";
  EXPECT_EQ(c.at(stored, 50.0f).a, 0.0f) << "gradient above the widget";
}

}  // namespace
}  // namespace tc
