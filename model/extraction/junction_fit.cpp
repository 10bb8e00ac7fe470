#include "junction_fit.h"

#include <vnl/algo/vnl_amoeba.h>
#include <vnl/vnl_cost_function.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tc {

namespace {

// The occupancy of a blurred solid whose surface is x sigmas away (negative inside), 0.5 erfc(x /
// sqrt 2), tabulated over [-6, 6] (beyond that it is 0 or 1 to 1e-9).
class Occupancy {
 public:
  Occupancy() {
    for (std::size_t i = 0; i < kSize; ++i) table_[i] = 0.5 * std::erfc((-kRange + kStep * static_cast<double>(i)) / std::sqrt(2.0));
  }
  double operator()(double x) const {
    const double u = (x + kRange) / kStep;
    if (!(u > 0)) return 1.0;
    if (u >= static_cast<double>(kSize - 1)) return 0.0;
    const auto i = static_cast<std::size_t>(u);
    const double f = u - static_cast<double>(i);
    return table_[i] + f * (table_[i + 1] - table_[i]);
  }

 private:
  static constexpr std::size_t kSize = 4097;
  static constexpr double kRange = 6.0, kStep = 2 * kRange / (kSize - 1);
  std::array<double, kSize> table_{};
};

const Occupancy& occupancy() {
  static const Occupancy table;
  return table;
}

struct Sample {
  glm::dvec3 p;
  double value;
};

// A tube of the model: it leaves the ball through `anchor` (moved across the tube by two offsets
// along u and w), radius `radiusMm` there.
struct Arm {
  glm::dvec3 anchor, u, w;
  double radiusMm;
};

// The point `distanceMm` along a polyline from point `from` (step +1 or -1), with its radius; none
// when the line ends before half that distance.
std::optional<TubePoint> pointAlong(std::span<const TubePoint> pts, std::size_t from, int step, double distanceMm) {
  double arc = 0;
  auto k = static_cast<std::ptrdiff_t>(from);
  while (k + step >= 0 && k + step < static_cast<std::ptrdiff_t>(pts.size())) {
    arc += glm::distance(pts[static_cast<std::size_t>(k + step)].positionMm, pts[static_cast<std::size_t>(k)].positionMm);
    k += step;
    if (arc >= distanceMm) return pts[static_cast<std::size_t>(k)];
  }
  if (arc < 0.5 * distanceMm) return std::nullopt;
  return pts[static_cast<std::size_t>(k)];
}

// The median radius of a polyline's points between fromMm and toMm along it from point `from`
// (0 when none lies there).
double medianRadiusAlong(std::span<const TubePoint> pts, std::size_t from, int step, double fromMm, double toMm) {
  std::vector<double> radii;
  double arc = 0;
  for (auto k = static_cast<std::ptrdiff_t>(from); k + step >= 0 && k + step < static_cast<std::ptrdiff_t>(pts.size()) && arc <= toMm; k += step) {
    arc += glm::distance(pts[static_cast<std::size_t>(k + step)].positionMm, pts[static_cast<std::size_t>(k)].positionMm);
    if (arc >= fromMm && arc <= toMm) radii.push_back(pts[static_cast<std::size_t>(k + step)].radiusMm);
  }
  if (radii.empty()) return 0;
  std::nth_element(radii.begin(), radii.begin() + static_cast<std::ptrdiff_t>(radii.size() / 2), radii.end());
  return radii[radii.size() / 2];
}

Arm armThrough(const TubePoint& anchor, const glm::dvec3& from) {
  const glm::dvec3 d = glm::normalize(anchor.positionMm - from);
  const glm::dvec3 helper = std::abs(d.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(d, helper));
  return {anchor.positionMm, u, glm::cross(d, u), anchor.radiusMm};
}

// The voxels within radiusMm of `centre` (every k-th, to at most maxVoxels), skipping excluded ones.
std::vector<Sample> samplesAbout(const Volume& v, std::span<const std::uint8_t> exclude, const glm::dvec3& centre, double radiusMm,
                                 std::size_t maxVoxels) {
  const glm::dvec3 c = v.indexFromWorld(centre);
  std::array<std::int64_t, 3> lo{}, hi{};
  for (int a = 0; a < 3; ++a) {
    const double reach = radiusMm / v.spacingMm[a];
    lo[static_cast<std::size_t>(a)] = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor(c[a] - reach)));
    hi[static_cast<std::size_t>(a)] = std::min<std::int64_t>(v.dims[static_cast<std::size_t>(a)] - 1, static_cast<std::int64_t>(std::ceil(c[a] + reach)));
  }
  std::vector<Sample> out;
  for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
      for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
        const auto i = static_cast<std::size_t>(x + v.dims[0] * (y + v.dims[1] * z));
        if (!exclude.empty() && exclude[i]) continue;
        const glm::dvec3 p = v.worldFromIndex(glm::dvec3(x, y, z));
        if (glm::distance(p, centre) <= radiusMm) out.push_back({p, static_cast<double>(v.voxels[i])});
      }
  if (out.size() > maxVoxels) {
    const std::size_t stride = (out.size() + maxVoxels - 1) / maxVoxels;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < out.size(); i += stride) out[kept++] = out[i];
    out.resize(kept);
  }
  return out;
}

// The model's parameters: the meeting point (3), its radius, two offsets per arm.
struct Model {
  glm::dvec3 meet;
  double meetRadiusMm;
  std::array<glm::dvec2, 3> offsets;
};

Model modelOf(const vnl_vector<double>& x, std::size_t arms) {
  Model m{{x[0], x[1], x[2]}, x[3], {}};
  for (std::size_t k = 0; k < arms; ++k) m.offsets[k] = {x[4 + 2 * k], x[5 + 2 * k]};
  return m;
}

// The sum of squared residuals of the voxels against background + contrast x occupancy, the
// two fitted in closed form; a huge value outside the parameters' bounds.
class JunctionCost : public vnl_cost_function {
 public:
  JunctionCost(std::span<const Sample> samples, std::span<const Arm> arms, const glm::dvec3& start, double reachMm, double maxMeetMm,
               double maxOffsetMm, double sigmaMm)
      : vnl_cost_function(static_cast<int>(4 + 2 * arms.size())), samples_(samples), arms_(arms), start_(start), reachMm_(reachMm),
        maxMeetMm_(maxMeetMm), maxOffsetMm_(maxOffsetMm), sigmaMm_(sigmaMm) {}

  double f(const vnl_vector<double>& x) override {
    constexpr double kOutside = 1e300;
    const Model m = modelOf(x, arms_.size());
    if (!(glm::distance(m.meet, start_) <= reachMm_) || !(m.meetRadiusMm > 0.2 * sigmaMm_ && m.meetRadiusMm <= maxMeetMm_)) return kOutside;
    std::array<glm::dvec3, 3> axis{};
    std::array<double, 3> len2{};
    for (std::size_t k = 0; k < arms_.size(); ++k) {
      if (!(std::abs(m.offsets[k].x) <= maxOffsetMm_ && std::abs(m.offsets[k].y) <= maxOffsetMm_)) return kOutside;
      const glm::dvec3 a = arms_[k].anchor + m.offsets[k].x * arms_[k].u + m.offsets[k].y * arms_[k].w;
      axis[k] = 2.0 * (a - m.meet);  // the tube runs on past its anchor to the ball's edge
      len2[k] = std::max(glm::dot(axis[k], axis[k]), 1e-12);
    }
    const Occupancy& occ = occupancy();
    double sm = 0, smm = 0, smy = 0, sy = 0, syy = 0;
    for (const Sample& s : samples_) {
      const glm::dvec3 rel = s.p - m.meet;
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < arms_.size(); ++k) {
        const double t = std::clamp(glm::dot(rel, axis[k]) / len2[k], 0.0, 1.0);
        const double r = m.meetRadiusMm + (arms_[k].radiusMm - m.meetRadiusMm) * std::min(1.0, 2.0 * t);
        nearest = std::min(nearest, glm::length(rel - t * axis[k]) - r);
      }
      const double o = occ(nearest / sigmaMm_);
      sm += o;
      smm += o * o;
      smy += o * s.value;
      sy += s.value;
      syy += s.value * s.value;
    }
    const auto n = static_cast<double>(samples_.size());
    const double var = smm - sm * sm / n, cov = smy - sm * sy / n, total = syy - sy * sy / n;
    contrast_ = var > 1e-12 ? cov / var : 0.0;
    const double residual = var > 1e-12 ? total - cov * cov / var : total;
    explained_ = total > 0 ? 1.0 - residual / total : 0.0;
    return residual;
  }
  double contrast() const { return contrast_; }
  double explained() const { return explained_; }  // the share of the voxels' variance the model explains

 private:
  std::span<const Sample> samples_;
  std::span<const Arm> arms_;
  glm::dvec3 start_;
  double reachMm_, maxMeetMm_, maxOffsetMm_, sigmaMm_;
  double contrast_ = 0, explained_ = 0;
};

}  // namespace

std::optional<glm::dvec3> fittedBranchPoint(const Volume& volume, std::span<const std::uint8_t> exclude, std::span<const TubePoint> parent,
                                            std::span<const TubePoint> branch, std::size_t attach, const JunctionFitSettings& s) {
  const double voxel = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
  const glm::dvec3 start = branch[0].positionMm;
  if (!volume.containsIndex(volume.indexFromWorld(start))) return std::nullopt;  // also NaN
  const double r = std::max(parent[attach].radiusMm, 1e-3);
  if (r > s.maxParentVoxels * voxel) return std::nullopt;
  const double armMm = std::max(s.armRadii * r, s.minArmVoxels * voxel);
  // The vessels' widths away from the junction, where a blob beside it does not widen them.
  const double far = s.widthRadii * armMm;
  const double upstream = medianRadiusAlong(parent, attach, -1, armMm, far), downstream = medianRadiusAlong(parent, attach, 1, armMm, far);
  const double own = medianRadiusAlong(branch, 0, 1, armMm, far);
  if (own < s.minBranchShare * std::max(upstream, downstream)) return std::nullopt;
  std::vector<Arm> arms;
  for (const std::optional<TubePoint>& a : {pointAlong(parent, attach, -1, armMm), pointAlong(parent, attach, 1, armMm), pointAlong(branch, 0, 1, armMm)})
    if (a && glm::distance(a->positionMm, start) > 0.5 * voxel) arms.push_back(armThrough(*a, start));
  if (arms.size() < 2) return std::nullopt;
  double ballMm = 0;
  for (const Arm& a : arms) ballMm = std::max(ballMm, glm::distance(a.anchor, start));
  const std::vector<Sample> samples = samplesAbout(volume, exclude, start, ballMm + 0.5 * r, s.maxVoxels);
  if (samples.size() < 16) return std::nullopt;
  const double sigma = s.blurVoxels * voxel, reach = s.reachRadii * r + voxel;
  JunctionCost cost(samples, arms, start, reach, s.reachRadii * r + 2 * voxel, r + voxel, sigma);
  vnl_vector<double> x(static_cast<unsigned>(4 + 2 * arms.size()), 0.0), step(x.size(), 0.4 * voxel);
  x[0] = start.x, x[1] = start.y, x[2] = start.z, x[3] = r;
  for (unsigned k = 0; k < 3; ++k) step[k] = 0.6 * voxel;
  step[3] = 0.2 * voxel;
  // A second round from the first's answer with a simplex half the size: one round often stops
  // on a simplex collapsed across a valley.
  for (const double scale : {1.0, 0.5}) {
    vnl_amoeba amoeba(cost);
    amoeba.set_max_iterations(s.evaluations);
    amoeba.set_x_tolerance(0.03 * voxel);
    amoeba.set_f_tolerance(1e-5 * std::max(1.0, cost.f(x)));
    amoeba.minimize(x, scale * step);
  }
  const double fitted = cost.f(x);
  const Model m = modelOf(x, arms.size());
  if (!(fitted < 1e299) || !(cost.contrast() > 0) || !(cost.explained() >= s.minExplained) || footOnAxis(parent, m.meet).distanceMm > s.offAxisRadii * r)
    return std::nullopt;
  if (m.meetRadiusMm > s.maxMeetingRadius * std::max({upstream, downstream, own})) return std::nullopt;
  return m.meet;
}

VesselTree fitJunctions(const VesselTree& tree, const Volume& volume, std::span<const std::uint8_t> exclude, const JunctionFitSettings& s,
                        JunctionReport* report) {
  if (!exclude.empty() && exclude.size() != volume.voxelCount())
    throw std::invalid_argument("fitJunctions: " + std::to_string(exclude.size()) + " exclusion flags for " + std::to_string(volume.voxelCount()) + " voxels");
  const BranchPointRule fit = [&](std::span<const TubePoint> parent, std::span<const TubePoint> branch, std::size_t attach, std::size_t) {
    return fittedBranchPoint(volume, exclude, parent, branch, attach, s);
  };
  VesselTree out = tree;
  for (int pass = 0; pass < s.passes; ++pass) out = moveBranchPoints(out, fit);
  if (report) *report = branchPointMoves(tree, out);
  return out;
}

}  // namespace tc
