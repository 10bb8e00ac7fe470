#pragma once
// A transfer function made fast for one volume and one step: lookups per sample in stored units,
// no allocation, no branch on the function's kind in the 1D case.
//  - 1D: a table over the volume's stored range (linear between entries) of colour, opacity and
//    opacity corrected for the step: a_step = 1 - (1 - a)^(step / reference).
//  - 2D: the widgets evaluated per sample (value, gradient magnitude in value units per mm).
//  - Pre-integration (1D): for a segment of one step whose value runs linearly from front to
//    back, the composited colour and opacity of the segment, integrated at a fine sub-step
//    (the discrete form of equation 9 with self-attenuation), tabulated over front x back and
//    interpolated bilinearly.
// Opacities in a transfer function are those of a slab one reference length thick (the
// smallest voxel spacing), so a function looks the same at any step.
#include <algorithm>
#include <limits>
#include <vector>

#include "model/transfer_function.h"
#include "model/volume.h"

namespace tc {

struct SampleColour {
  float r = 0, g = 0, b = 0;  // not premultiplied
  float a = 0;                // opacity of one step (corrected)
};

class Classifier {
 public:
  Classifier() = default;
  // `preIntegrated` builds the segment table (1D only; ignored for 2D).
  Classifier(const TransferFunction& tf, const Volume& volume, double stepMm, double referenceMm, bool preIntegrated);

  bool twoD() const { return twoD_; }
  bool preIntegrated() const { return !segments_.empty(); }
  bool empty() const { return lut_.empty() && !twoD_; }

  // 1D, stored value: colour and step-corrected opacity.
  SampleColour at(float stored) const {
    const float x = std::clamp((stored - lo_) * toEntry_, 0.0f, static_cast<float>(lutSize_ - 1));
    const int j = std::min(static_cast<int>(x), lutSize_ - 2);
    const float f = x - static_cast<float>(j);
    const Entry& e0 = lut_[static_cast<std::size_t>(j)];
    const Entry& e1 = lut_[static_cast<std::size_t>(j) + 1];
    return {e0.r + f * (e1.r - e0.r), e0.g + f * (e1.g - e0.g), e0.b + f * (e1.b - e0.b), e0.aStep + f * (e1.aStep - e0.aStep)};
  }
  // 1D: the opacity before step correction (peeling's layer thresholds, MIDA's MIP colour).
  float rawOpacity(float stored) const {
    const float x = std::clamp((stored - lo_) * toEntry_, 0.0f, static_cast<float>(lutSize_ - 1));
    const int j = std::min(static_cast<int>(x), lutSize_ - 2);
    const float f = x - static_cast<float>(j);
    return lut_[static_cast<std::size_t>(j)].a + f * (lut_[static_cast<std::size_t>(j) + 1].a - lut_[static_cast<std::size_t>(j)].a);
  }
  // 1D: whether every stored value in [lo, hi] classifies wholly transparent (at() gives opacity
  // 0 exactly), so that samples there add nothing. False for 2D functions.
  bool transparentOver(float lo, float hi) const {
    if (lut_.empty()) return false;
    const auto entry = [&](float v) { return std::min(static_cast<int>(std::clamp((v - lo_) * toEntry_, 0.0f, static_cast<float>(lutSize_ - 1))), lutSize_ - 2); };
    const int a = entry(lo), b = entry(hi) + 1;  // at() reads entries j and j + 1
    return opaqueBefore_[static_cast<std::size_t>(b) + 1] == opaqueBefore_[static_cast<std::size_t>(a)];
  }
  // 1D: every stored value below this classifies wholly transparent (-infinity: none is known to).
  float transparentBelow() const { return transparentBelow_; }
  // 2D (or 1D, ignoring the gradient): colour and step-corrected opacity; raw opacity in `raw`.
  SampleColour at(float stored, float gradientValuePerMm, float* raw = nullptr) const;

  // Pre-integrated segment of one step: premultiplied colour and opacity.
  SampleColour segment(float frontStored, float backStored) const;

  // Opacity of a slab of `lengthMm` whose one-step opacity is aStep.
  float correctFor(float aStep, double lengthMm) const;
  double stepMm() const { return stepMm_; }

 private:
  struct Entry {
    float r, g, b, a, aStep;
  };
  std::vector<Entry> lut_;
  std::vector<int> opaqueBefore_;  // entries j < i whose step opacity is not 0 (lutSize_ + 1 of them)
  int lutSize_ = 0;
  float lo_ = 0, toEntry_ = 0;
  float transparentBelow_ = -std::numeric_limits<float>::infinity();
  bool twoD_ = false;
  TransferFunction tf_;  // kept for 2D
  double valueOffset_ = 0, valueScale_ = 1;
  double stepMm_ = 1, referenceMm_ = 1, exponent_ = 1;  // exponent: step / reference
  // Pre-integration: bins x bins of premultiplied rgb + alpha.
  std::vector<SampleColour> segments_;
  int bins_ = 0;
  float toBin_ = 0;
};

}  // namespace tc
