#include "model/flow/velocity_field.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tc {

bool FieldGrid::sameAs(const FieldGrid& o) const {
  if (dims != o.dims) return false;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(spacingMm[a] - o.spacingMm[a]) > 1e-3 * spacingMm[a]) return false;
    if (std::abs(originMm[a] - o.originMm[a]) > 1e-3 * spacingMm[a]) return false;
    for (int b = 0; b < 3; ++b)
      if (std::abs(direction[a][b] - o.direction[a][b]) > 1e-6) return false;
  }
  return true;
}

std::string FieldGrid::describe() const {
  char s[128];
  std::snprintf(s, sizeof s, "%lldx%lldx%lld at %.3gx%.3gx%.3g mm", static_cast<long long>(dims[0]), static_cast<long long>(dims[1]),
                static_cast<long long>(dims[2]), spacingMm.x, spacingMm.y, spacingMm.z);
  return s;
}

double VelocityField::maxSpeedMmS() const {
  double m = 0;
  for (const auto& p : phases)
    for (std::size_t i = 0; i + 2 < p.size(); i += 3) m = std::max(m, std::sqrt(double(p[i]) * p[i] + double(p[i + 1]) * p[i + 1] + double(p[i + 2]) * p[i + 2]));
  return m;
}

std::vector<float> speedOf(const VelocityField& field, std::size_t phase) {
  const std::vector<float>& p = field.phases.at(phase);
  std::vector<float> s(p.size() / 3);
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = std::sqrt(p[3 * i] * p[3 * i] + p[3 * i + 1] * p[3 * i + 1] + p[3 * i + 2] * p[3 * i + 2]);
  return s;
}

VelocitySampler::VelocitySampler(const VelocityField& field) : field_(&field), indexFromWorld_(glm::inverse(field.grid.worldFromIndexLinear())) {}

namespace {

bool inBox(const glm::dvec3& index, const std::array<std::int64_t, 3>& dims) {
  for (int a = 0; a < 3; ++a)
    if (!(index[a] >= -0.5 && index[a] <= static_cast<double>(dims[static_cast<std::size_t>(a)]) - 0.5)) return false;
  return true;
}

}  // namespace

bool VelocitySampler::holds(const glm::dvec3& worldMm) const { return inBox(indexOf(worldMm), field_->grid.dims); }

// Trilinear, the edge voxels repeated over the half-voxel rim of the box.
glm::dvec3 VelocitySampler::phaseAt(std::size_t phase, const glm::dvec3& index) const {
  const auto& d = field_->grid.dims;
  const float* v = field_->phases[phase].data();
  std::int64_t i0[3], step[3];
  double f[3];
  const std::int64_t stride[3] = {1, d[0], d[0] * d[1]};
  for (int a = 0; a < 3; ++a) {
    const double c = std::clamp(index[a], 0.0, static_cast<double>(d[a] - 1));
    i0[a] = static_cast<std::int64_t>(c);
    step[a] = i0[a] + 1 < d[a] ? stride[a] : 0;
    f[a] = c - static_cast<double>(i0[a]);
  }
  const std::int64_t base = i0[0] + stride[1] * i0[1] + stride[2] * i0[2];
  glm::dvec3 out(0.0);
  for (int corner = 0; corner < 8; ++corner) {
    const int bx = corner & 1, by = (corner >> 1) & 1, bz = corner >> 2;
    const double w = (bx ? f[0] : 1 - f[0]) * (by ? f[1] : 1 - f[1]) * (bz ? f[2] : 1 - f[2]);
    if (w == 0) continue;
    const float* c = v + 3 * (base + bx * step[0] + by * step[1] + bz * step[2]);
    out += w * glm::dvec3(c[0], c[1], c[2]);
  }
  return out;
}

glm::dvec3 VelocitySampler::at(const glm::dvec3& worldMm, double timeMs, bool* inside) const {
  const glm::dvec3 index = indexOf(worldMm);
  const bool in = inBox(index, field_->grid.dims);
  if (inside) *inside = in;
  if (!in || field_->phases.empty()) return glm::dvec3(0.0);
  if (field_->steady()) return phaseAt(0, index);
  const double n = static_cast<double>(field_->phases.size());
  double u = std::fmod(timeMs / field_->phaseMs, n);
  if (u < 0) u += n;
  const std::size_t k = std::min(static_cast<std::size_t>(u), field_->phases.size() - 1);
  const double f = u - static_cast<double>(k);
  const glm::dvec3 a = phaseAt(k, index);
  if (f == 0) return a;
  return a + f * (phaseAt((k + 1) % field_->phases.size(), index) - a);
}

}  // namespace tc
