#include "renderer/modes/classification.h"

#include <algorithm>
#include <limits>
#include <cmath>

namespace tc {

namespace {
constexpr int kLutEntries = 4096;
constexpr int kSegmentBins = 256;
constexpr int kMaxSubsteps = 128;

float corrected(double a, double exponent) { return static_cast<float>(1.0 - std::pow(std::max(0.0, 1.0 - a), exponent)); }
}  // namespace

Classifier::Classifier(const TransferFunction& tf, const Volume& volume, double stepMm, double referenceMm, bool preIntegrated)
    : twoD_(tf.kind == TransferFunction::Kind::TwoD),
      valueOffset_(volume.valueOffset),
      valueScale_(volume.valueScale),
      stepMm_(stepMm),
      referenceMm_(referenceMm),
      exponent_(stepMm / referenceMm) {
  if (twoD_) {
    tf_ = tf;
    return;
  }
  // The table spans the stored range (at least one unit, so the map stays finite).
  lo_ = static_cast<float>(volume.storedMin);
  const double span = std::max(1.0, static_cast<double>(volume.storedMax) - volume.storedMin);
  lutSize_ = kLutEntries;
  toEntry_ = static_cast<float>((lutSize_ - 1) / span);
  lut_.resize(static_cast<std::size_t>(lutSize_));
  for (int j = 0; j < lutSize_; ++j) {
    const double stored = lo_ + span * j / (lutSize_ - 1);
    const Rgba c = tf.classify(volume.toValue(stored));
    lut_[static_cast<std::size_t>(j)] = {c.r, c.g, c.b, c.a, corrected(c.a, exponent_)};
  }
  opaqueBefore_.assign(static_cast<std::size_t>(lutSize_) + 1, 0);
  for (int j = 0; j < lutSize_; ++j)
    opaqueBefore_[static_cast<std::size_t>(j) + 1] = opaqueBefore_[static_cast<std::size_t>(j)] + (lut_[static_cast<std::size_t>(j)].aStep != 0.0f);
  // at() reads entries j and j + 1 for x in [j, j + 1): below x = first - 1 both are clear. A
  // thousandth of an entry to spare covers the float rounding of x (under 1e-3 at 4096 entries).
  int first = 0;
  while (first < lutSize_ && lut_[static_cast<std::size_t>(first)].aStep == 0.0f) ++first;
  if (first == lutSize_) transparentBelow_ = std::numeric_limits<float>::infinity();
  else if (first >= 2) transparentBelow_ = static_cast<float>(lo_ + (first - 1 - 1e-3) / toEntry_);
  if (!preIntegrated) return;
  // Each segment runs linearly from front to back over one step: composite kSub sub-samples of
  // length step / kSub front to back. kSub grows with the value change (capped).
  bins_ = kSegmentBins;
  toBin_ = static_cast<float>((bins_ - 1) / span);
  segments_.resize(static_cast<std::size_t>(bins_) * bins_);
  for (int f = 0; f < bins_; ++f)
    for (int b = 0; b < bins_; ++b) {
      const int sub = std::clamp(2 * std::abs(b - f) + 2, 2, kMaxSubsteps);
      const double e = exponent_ / sub;
      double r = 0, g = 0, bl = 0, a = 0;
      for (int k = 0; k < sub; ++k) {
        const double u = (k + 0.5) / sub;
        const double stored = lo_ + span * ((1 - u) * f + u * b) / (bins_ - 1);
        const double x = std::clamp((stored - lo_) * toEntry_, 0.0, static_cast<double>(lutSize_ - 1));
        const int j = std::min(static_cast<int>(x), lutSize_ - 2);
        const double w = x - j;
        const Entry& e0 = lut_[static_cast<std::size_t>(j)];
        const Entry& e1 = lut_[static_cast<std::size_t>(j) + 1];
        const double as = 1.0 - std::pow(std::max(0.0, 1.0 - (e0.a + w * (e1.a - e0.a))), e);
        const double t = (1 - a) * as;
        r += t * (e0.r + w * (e1.r - e0.r));
        g += t * (e0.g + w * (e1.g - e0.g));
        bl += t * (e0.b + w * (e1.b - e0.b));
        a += t;
      }
      segments_[static_cast<std::size_t>(f) * bins_ + b] = {static_cast<float>(r), static_cast<float>(g), static_cast<float>(bl),
                                                            static_cast<float>(a)};
    }
}

SampleColour Classifier::at(float stored, float gradient, float* raw) const {
  if (!twoD_) {
    if (raw) *raw = rawOpacity(stored);
    return at(stored);
  }
  const Rgba c = tf_.classify(valueOffset_ + valueScale_ * stored, gradient);
  if (raw) *raw = c.a;
  return {c.r, c.g, c.b, corrected(c.a, exponent_)};
}

SampleColour Classifier::segment(float front, float back) const {
  const float x = std::clamp((front - lo_) * toBin_, 0.0f, static_cast<float>(bins_ - 1));
  const float y = std::clamp((back - lo_) * toBin_, 0.0f, static_cast<float>(bins_ - 1));
  const int i = std::min(static_cast<int>(x), bins_ - 2), j = std::min(static_cast<int>(y), bins_ - 2);
  const float fx = x - static_cast<float>(i), fy = y - static_cast<float>(j);
  const SampleColour* row0 = &segments_[static_cast<std::size_t>(i) * bins_];
  const SampleColour* row1 = row0 + bins_;
  const auto mix = [&](float SampleColour::*m) {
    const float a = row0[j].*m + fy * (row0[j + 1].*m - row0[j].*m);
    const float b = row1[j].*m + fy * (row1[j + 1].*m - row1[j].*m);
    return a + fx * (b - a);
  };
  return {mix(&SampleColour::r), mix(&SampleColour::g), mix(&SampleColour::b), mix(&SampleColour::a)};
}

float Classifier::correctFor(float aStep, double lengthMm) const {
  return static_cast<float>(1.0 - std::pow(std::max(0.0, 1.0 - static_cast<double>(aStep)), lengthMm / stepMm_));
}

}  // namespace tc
