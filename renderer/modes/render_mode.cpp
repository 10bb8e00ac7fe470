#include "renderer/modes/render_mode.h"

#include <glm/glm.hpp>

namespace tc {

namespace {
constexpr struct {
  Compositing mode;
  const char* name;
} kModes[] = {{Compositing::Mip, "mip"}, {Compositing::Cvp, "cvp"}, {Compositing::Dvr, "dvr"}, {Compositing::Mida, "mida"}, {Compositing::Peel, "peel"}};
}  // namespace

const char* compositingName(Compositing c) {
  for (const auto& m : kModes)
    if (m.mode == c) return m.name;
  return "?";
}

bool parseCompositing(const std::string& name, Compositing& out) {
  for (const auto& m : kModes)
    if (name == m.name) {
      out = m.mode;
      return true;
    }
  return false;
}

ModeConstants deriveModeConstants(const Volume& volume, const ModeSettings& m, double volumeMedian) {
  ModeConstants c;
  const double cvp = std::isnan(m.cvpThreshold) ? volume.valueMin() + m.cvpFraction * (volume.valueMax() - volume.valueMin()) : m.cvpThreshold;
  c.cvpThresholdStored = static_cast<float>(volume.toStored(cvp));
  if (m.loopback.enabled && !m.loopback.mask) {
    double thr = m.loopback.thresholdValue;
    if (std::isnan(thr)) thr = std::isnan(volumeMedian) ? volumePercentile(volume, 0.5) : volumeMedian;
    c.loopbackThresholdStored = static_cast<float>(volume.toStored(thr));
  }
  c.loopbackDistanceMm = std::isnan(m.loopback.distanceMm) ? glm::length(volume.spacingMm) : m.loopback.distanceMm;
  return c;
}

}  // namespace tc
