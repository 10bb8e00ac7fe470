#include "model/flow/flow_phantom.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "model/deterministic_random.h"
#include "model/flow/float_image_io.h"
#include "model/input_error.h"
#include "model/io/tree_io.h"

namespace tc {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

double FlowPhantomGeometry::tubeDistance(const glm::dvec3& p) const {
  const double r = std::hypot(p.x, p.y), phi = std::atan2(p.y, p.x);
  const double across = std::hypot(r - bendRadiusMm, p.z) - tubeRadiusMm;
  const double beyond = bendRadiusMm * std::max(arcFromDeg * kDeg - phi, phi - arcToDeg * kDeg);  // past an end, along the arc
  return std::max(across, beyond);
}

double FlowPhantomGeometry::sacDistance(const glm::dvec3& p) const { return glm::distance(p, sacCentreMm) - sacRadiusMm; }

glm::dvec3 FlowPhantomGeometry::branchStart() const {
  return bendRadiusMm * glm::dvec3(std::cos(branchAngleDeg * kDeg), std::sin(branchAngleDeg * kDeg), 0);
}

double FlowPhantomGeometry::branchDistance(const glm::dvec3& p) const {
  const glm::dvec3 d = p - branchStart();
  return std::max({std::hypot(d.x, d.y) - branchRadiusMm, -d.z, d.z - branchLengthMm});
}

double FlowPhantomGeometry::lumenDistance(const glm::dvec3& p) const { return std::min({tubeDistance(p), sacDistance(p), branchDistance(p)}); }

namespace {

// Poiseuille along the arc: azimuthal about the bend's axis, so divergence-free.
glm::dvec3 tubeFlow(const FlowPhantomGeometry& g, const glm::dvec3& p, double peak) {
  const double r = std::hypot(p.x, p.y);
  const double rho2 = ((r - g.bendRadiusMm) * (r - g.bendRadiusMm) + p.z * p.z) / (g.tubeRadiusMm * g.tubeRadiusMm);
  if (rho2 >= 1 || r == 0) return glm::dvec3(0.0);
  return peak * (1 - rho2) * glm::dvec3(-p.y / r, p.x / r, 0);
}

// A rotation about -z through the sac's centre (at its neck it runs with the tube), its rate
// falling to zero at the wall: h(|q|) w x q is divergence-free for any h.
glm::dvec3 sacVortex(const FlowPhantomGeometry& g, const glm::dvec3& p, double rate) {
  const glm::dvec3 q = p - g.sacCentreMm;
  const double u = glm::length(q) / g.sacRadiusMm;
  if (u >= 1) return glm::dvec3(0.0);
  const double h = rate * (1 - u * u * u * u);
  return h * glm::cross(glm::dvec3(0, 0, -1), q);
}

// The branch: curl(W(s) A(rho) theta) = W v(rho) z - W'(s) A(rho) rho_hat, the axial flow
// v = peak (1 - rho^2 / a^2) ramped in over the tube's radius, fed by a radial inflow.
glm::dvec3 branchFlow(const FlowPhantomGeometry& g, const glm::dvec3& p, double peak) {
  const glm::dvec3 d = p - g.branchStart();
  const double s = d.z / g.tubeRadiusMm;
  if (s <= 0) return glm::dvec3(0.0);
  const double w = s >= 1 ? 1 : s * s * (3 - 2 * s), dw = s >= 1 ? 0 : 6 * s * (1 - s) / g.tubeRadiusMm;
  const double rho = std::hypot(d.x, d.y), a = g.branchRadiusMm;
  const double axial = rho < a ? peak * (1 - rho * rho / (a * a)) : 0;
  const double potential = rho < a ? peak * (rho / 2 - rho * rho * rho / (4 * a * a)) : peak * a * a / (4 * rho);
  const glm::dvec3 out = rho > 0 ? glm::dvec3(d.x / rho, d.y / rho, 0) : glm::dvec3(0.0);
  return w * axial * glm::dvec3(0, 0, 1) - dw * potential * out;
}

}  // namespace

glm::dvec3 flowPhantomVelocity(const FlowPhantomGeometry& g, const glm::dvec3& p, double tubePeakMmS, double vortexRadS) {
  return tubeFlow(g, p, tubePeakMmS) + sacVortex(g, p, vortexRadS) + branchFlow(g, p, 0.6 * tubePeakMmS);
}

namespace {

FieldGrid phantomGrid(double h) {
  FieldGrid g;
  const glm::dvec3 lo(4, -23, -6), hi(33, 23, 16);
  for (int a = 0; a < 3; ++a) g.dims[static_cast<std::size_t>(a)] = static_cast<std::int64_t>(std::ceil((hi[a] - lo[a]) / h)) + 1;
  g.spacingMm = glm::dvec3(h);
  g.originMm = lo;
  return g;
}

double gaussian(DeterministicRandom& r) { return std::sqrt(-2 * std::log(std::max(r.uniform(), 1e-300))) * std::cos(2 * M_PI * r.uniform()); }

}  // namespace

FlowPhantom makeFlowPhantom(const FlowPhantomOptions& o) {
  if (o.inletMeanMS.empty()) throw InputError("the flow phantom needs an inlet waveform");
  FlowPhantom ph;
  const FlowPhantomGeometry& g = ph.geometry;
  ph.field.grid = phantomGrid(o.voxelMm);
  ph.field.phaseMs = o.inletMeanMS.size() > 1 ? o.phaseMs : 0;
  const FieldGrid& grid = ph.field.grid;
  const std::size_t n = grid.voxelCount(), phases = o.inletMeanMS.size();
  const double top = *std::max_element(o.inletMeanMS.begin(), o.inletMeanMS.end());
  std::vector<double> weight(n);
  ph.lumen.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = static_cast<std::int64_t>(i) % grid.dims[0], y = static_cast<std::int64_t>(i) / grid.dims[0] % grid.dims[1],
               z = static_cast<std::int64_t>(i) / (grid.dims[0] * grid.dims[1]);
    const double d = g.lumenDistance(grid.worldFromIndex(glm::dvec3(x, y, z)));
    weight[i] = std::clamp(0.5 - d / o.voxelMm, 0.0, 1.0);  // partial volume across the wall
    ph.lumen[i] = d <= 0;
  }
  DeterministicRandom noise(o.seed);
  for (std::size_t k = 0; k < phases; ++k) {
    const double peak = 2000.0 * o.inletMeanMS[k];  // Poiseuille: the peak is twice the mean
    const double late = o.inletMeanMS[(k + phases - 2) % phases] / std::max(top, 1e-9);
    const double rate = o.vortexRadS * (0.35 + 0.65 * late);
    std::vector<float> v(3 * n), m(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto x = static_cast<std::int64_t>(i) % grid.dims[0], y = static_cast<std::int64_t>(i) / grid.dims[0] % grid.dims[1],
                 z = static_cast<std::int64_t>(i) / (grid.dims[0] * grid.dims[1]);
      const glm::dvec3 u = flowPhantomVelocity(g, grid.worldFromIndex(glm::dvec3(x, y, z)), peak, rate);
      v[3 * i] = static_cast<float>(u.x), v[3 * i + 1] = static_cast<float>(u.y), v[3 * i + 2] = static_cast<float>(u.z);
      const double enhancement = std::min(1.0, glm::length(u) / (2000.0 * top));
      m[i] = static_cast<float>(100 + weight[i] * (500 + 400 * enhancement) + o.magnitudeNoise * gaussian(noise));
    }
    ph.field.phases.push_back(std::move(v));
    ph.magnitude.push_back(std::move(m));
  }
  return ph;
}

std::vector<double> readInletWaveform(const std::string& dir) {
  std::vector<double> w;
  for (int k = 0;; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "meanProf_%02d.vtp", k);
    const std::string path = (std::filesystem::path(dir) / name).string();
    if (!std::filesystem::exists(path)) break;
    const VtpPointArray a = readVtpPointArray(path, "Velocity");
    if (a.components != 3 || a.values.empty()) throw InputError(path + ": Velocity: expected 3 components per point");
    double sum = 0;
    for (std::size_t i = 0; i + 2 < a.values.size(); i += 3) sum += std::sqrt(a.values[i] * a.values[i] + a.values[i + 1] * a.values[i + 1] + a.values[i + 2] * a.values[i + 2]);
    w.push_back(sum / static_cast<double>(a.values.size() / 3));
  }
  if (w.empty()) throw InputError(dir + ": no meanProf_00.vtp (the inlet waveform of flow4d-inlet-profiles)");
  return w;
}

double relativeDivergence(const VelocityField& f, std::size_t phase, const std::vector<std::uint8_t>& lumen) {
  const auto& d = f.grid.dims;
  const std::vector<float>& v = f.phases.at(phase);
  const std::int64_t stride[3] = {1, d[0], d[0] * d[1]};
  double divSum = 0, speedSum = 0;
  for (std::int64_t z = 2; z + 2 < d[2]; ++z)
    for (std::int64_t y = 2; y + 2 < d[1]; ++y)
      for (std::int64_t x = 2; x + 2 < d[0]; ++x) {
        const std::int64_t i = x + d[0] * (y + d[1] * z);
        bool interior = true;
        for (int a = 0; a < 3 && interior; ++a)
          for (int s : {-2, -1, 1, 2}) interior = interior && lumen[static_cast<std::size_t>(i + s * stride[a])];
        if (!interior) continue;
        double div = 0;
        for (int a = 0; a < 3; ++a)
          div += (v[static_cast<std::size_t>(3 * (i + stride[a]) + a)] - v[static_cast<std::size_t>(3 * (i - stride[a]) + a)]) / (2 * f.grid.spacingMm[a]);
        divSum += std::abs(div) * f.grid.spacingMm.x;
        speedSum += std::sqrt(double(v[3 * i]) * v[3 * i] + double(v[3 * i + 1]) * v[3 * i + 1] + double(v[3 * i + 2]) * v[3 * i + 2]);
      }
  return speedSum > 0 ? divSum / speedSum : 0;
}

}  // namespace tc
