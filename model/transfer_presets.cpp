#include "transfer_presets.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "embedded_presets.h"
#include "input_error.h"
#include "volume.h"

namespace tc {

namespace {
struct Preset {
  const char* name;
  const char* json;
};
constexpr Preset kPresets[] = {{"cta", kPresetCta}, {"tof-mra", kPresetTofMra}, {"bone", kPresetBone}};
}  // namespace

std::vector<std::string> transferPresetNames() {
  std::vector<std::string> names;
  for (const Preset& p : kPresets) names.emplace_back(p.name);
  return names;
}

TransferFunction transferPreset(const std::string& name) {
  std::string known;
  for (const Preset& p : kPresets) {
    if (name == p.name) return parseTransferFunction(p.json, std::string("preset ") + p.name);
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  }
  throw InputError("transfer function '" + name + "': not a file or a preset (" + known + ", auto)");
}

TransferFunction automaticTransferFunction(const GaussianFit& blood) {
  const double mu = blood.mu, s = std::max(blood.sigma, 1e-6), t = mu + 3 * s;
  TransferFunction tf;
  tf.kind = TransferFunction::Kind::OneD;
  const auto point = [&](double value, float r, float g, float b, float a) { tf.points.push_back({value, {r, g, b}, a}); };
  point(mu - 6 * s, 0.0f, 0.0f, 0.0f, 0.0f);     // surrounding tissue: transparent
  point(mu - 4 * s, 0.85f, 0.55f, 0.45f, 0.35f);  // the wall's partial-volume rim: visible
  point(mu - 2 * s, 0.8f, 0.2f, 0.15f, 0.03f);    // blood: faint
  point(mu + 2 * s, 0.8f, 0.2f, 0.15f, 0.03f);
  point(t, 1.0f, 0.95f, 0.85f, 0.9f);             // calcification threshold and above: opaque
  point(t + 6 * s, 1.0f, 1.0f, 1.0f, 1.0f);
  return tf;
}

TransferFunction coronaryTransferFunction(const GaussianFit& blood, double wallMu, double wallSigma, bool forSlices) {
  const double k = forSlices ? 2.0 : 1.0, s = std::max(wallSigma, 1e-6), sb = std::max(blood.sigma, 1e-6), t = blood.mu + 3 * sb;
  const float a = forSlices ? 0.8f : 0.15f;
  const double lo = wallMu - k * s, hi = std::min(wallMu + k * s, t - sb), edge = 0.25 * s;
  TransferFunction tf;
  const auto point = [&](double value, float r, float g, float b, float alpha) { tf.points.push_back({value, {r, g, b}, alpha}); };
  point(lo - edge, 0.2f, 0.3f, 1.0f, 0.0f);  // fat and tissue: transparent
  point(lo, 0.2f, 0.3f, 1.0f, a);                          // the wall's low end: blue
  point(std::min(wallMu - 0.5 * k * s, hi), 1.0f, 0.35f, 0.6f, a);  // soft plaque: pink to red
  point(std::min(wallMu, hi), 0.3f, 0.9f, 0.35f, a);       // the fibrous wall: green
  point(hi, 0.3f, 0.9f, 0.35f, a);
  point(hi + edge, 0.3f, 0.9f, 0.35f, 0.0f);  // blood: transparent up to the calcium threshold
  point(std::max(hi + 2 * edge, t - 0.5 * sb), 0.95f, 0.9f, 0.75f, 0.0f);
  point(t, 0.95f, 0.9f, 0.75f, 0.9f);         // hard plaque: beige ...
  point(t + 6 * sb, 1.0f, 1.0f, 1.0f, 1.0f);  // ... to white
  std::stable_sort(tf.points.begin(), tf.points.end(), [](const ControlPoint& x, const ControlPoint& y) { return x.value < y.value; });
  return tf;
}

TransferFunction defaultTransferFunction(const Volume& volume, const VesselTree& tree) {
  if (!tree.empty()) {
    const Histogram h = vesselHistogram(volume, tree, {}, 256);
    if (h.total >= 50) {
      const GaussianFit fit = fitGaussian(h);
      if (fit.ok) return automaticTransferFunction(fit);
    }
  }
  // From the median, or where the background's noise ends if that lies higher: six robust
  // standard deviations (1.4826 MAD) above the median, at most Otsu's split. A small bright
  // structure in a noisy background (a PC-MRI's TMIP) then leaves the noise transparent.
  const double p50 = volumePercentile(volume, 0.5);
  const double noiseTop = p50 + 6 * 1.4826 * volumeMedianAbsoluteDeviation(volume);
  const double start = std::max(p50, std::min(volumeOtsuThreshold(volume), noiseTop));
  const double p999 = std::max(volumePercentile(volume, 0.999), start + 1e-6);
  TransferFunction tf;
  tf.points.push_back({start, {0.6f, 0.15f, 0.1f}, 0.0f});
  tf.points.push_back({start + 0.5 * (p999 - start), {0.95f, 0.6f, 0.45f}, 0.2f});
  tf.points.push_back({p999, {1.0f, 1.0f, 1.0f}, 0.8f});
  return tf;
}

}  // namespace tc

namespace tc {

std::string presetUnitsWarning(const std::string& spec, const Volume& volume) {
  if (spec != "cta" && spec != "bone") return "";
  const double lo = volume.valueMin(), hi = volume.valueMax();
  if (lo <= -500.0) return "";
  char text[320];
  std::snprintf(text, sizeof text,
                "the %s preset is in Hounsfield units, but this volume's values run from %.0f to %.0f (a CT in HU has air near -1000): "
                "its opaque range may show soft tissue or nothing; 'auto' fits the function to the vessels",
                spec.c_str(), lo, hi);
  return text;
}

TransferFunction resolveTransferFunction(const std::string& spec, const Volume& volume, const VesselTree& tree) {
  if (spec == "auto") return defaultTransferFunction(volume, tree);
  if (std::filesystem::exists(spec)) return readTransferFunction(spec);
  return transferPreset(spec);
}

}  // namespace tc
