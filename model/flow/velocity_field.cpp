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

namespace {
float lerp(float a, float b, float t) { return a + t * (b - a); }  // exactly a where b == a
}  // namespace

// Trilinear, the edge voxels repeated over the half-voxel rim of the box, in float (the field's
// own precision) and as lerps along x, y then z, so that a uniform field is returned exactly.
// Phases `a` and `b` share the weights and offsets; the blend between them by f is in double.
glm::dvec3 VelocitySampler::blendAt(const float* a, const float* b, double f, const glm::dvec3& index) const {
  const auto& d = field_->grid.dims;
  std::int64_t i0[3], step[3];
  float t[3];
  const std::int64_t stride[3] = {1, d[0], d[0] * d[1]};
  for (int k = 0; k < 3; ++k) {
    const double c = std::clamp(index[k], 0.0, static_cast<double>(d[k] - 1));
    i0[k] = static_cast<std::int64_t>(c);
    step[k] = 3 * (i0[k] + 1 < d[k] ? stride[k] : 0);
    t[k] = static_cast<float>(c - static_cast<double>(i0[k]));
  }
  const std::int64_t o = 3 * (i0[0] + stride[1] * i0[1] + stride[2] * i0[2]), x = step[0], y = step[1], z = step[2];
  const auto trilinear = [&](const float* v) {
    return lerp(lerp(lerp(v[0], v[x], t[0]), lerp(v[y], v[x + y], t[0]), t[1]), lerp(lerp(v[z], v[x + z], t[0]), lerp(v[y + z], v[x + y + z], t[0]), t[1]), t[2]);
  };
  glm::dvec3 out;
  for (int c = 0; c < 3; ++c) {
    const double va = trilinear(a + o + c), vb = b == a ? va : trilinear(b + o + c);
    out[c] = va + f * (vb - va);
  }
  return out;
}

glm::dvec3 VelocitySampler::at(const glm::dvec3& worldMm, double timeMs, bool* inside) const {
  const glm::dvec3 index = indexOf(worldMm);
  const bool in = inBox(index, field_->grid.dims);
  if (inside) *inside = in;
  if (!in || field_->phases.empty()) return glm::dvec3(0.0);
  const float* first = field_->phases[0].data();
  if (field_->steady()) return blendAt(first, first, 0, index);
  // The phase position within the cycle (floor, not fmod: this runs four times a particle step);
  // max(0, NaN) is 0, so a NaN time reads the first phase instead of indexing with garbage.
  const double n = static_cast<double>(field_->phases.size()), cycles = timeMs / field_->phaseMs / n;
  const double u = std::max(0.0, (cycles - std::floor(cycles)) * n);
  const std::size_t k = std::min(static_cast<std::size_t>(u), field_->phases.size() - 1);
  return blendAt(field_->phases[k].data(), field_->phases[(k + 1) % field_->phases.size()].data(), u - static_cast<double>(k), index);
}

}  // namespace tc
