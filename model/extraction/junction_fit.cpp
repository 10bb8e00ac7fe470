#include "junction_fit.h"

#include "junction_model.h"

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

using junction_model::Sample;
using junction_model::pointAlong;

// A tube of the model: it leaves the ball through `anchor` (moved across the tube by two offsets
// along u and w), radius `radiusMm` there.
struct Arm {
  glm::dvec3 anchor, u, w;
  double radiusMm;
};

Arm armThrough(const TubePoint& anchor, const glm::dvec3& from) {
  const glm::dvec3 d = glm::normalize(anchor.positionMm - from);
  const glm::dvec3 helper = std::abs(d.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(d, helper));
  return {anchor.positionMm, u, glm::cross(d, u), anchor.radiusMm};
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
    const junction_model::Occupancy& occ = junction_model::occupancy();
    const junction_model::LinearFit fit = junction_model::fitLinear(samples_, [&](const Sample& s) {
      const glm::dvec3 rel = s.p - m.meet;
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < arms_.size(); ++k) {
        const double t = std::clamp(glm::dot(rel, axis[k]) / len2[k], 0.0, 1.0);
        const double r = m.meetRadiusMm + (arms_[k].radiusMm - m.meetRadiusMm) * std::min(1.0, 2.0 * t);
        nearest = std::min(nearest, glm::length(rel - t * axis[k]) - r);
      }
      return occ(nearest / sigmaMm_);
    });
    contrast_ = fit.contrast;
    explained_ = fit.explained;
    return fit.residual;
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
  const auto site = junction_model::junctionSite(volume, parent, branch, attach,
                                                 {s.maxParentVoxels, s.armRadii, s.minArmVoxels, s.widthRadii, s.minBranchShare});
  if (!site) return std::nullopt;
  const double voxel = site->voxelMm, r = site->radiusMm, armMm = site->armMm;
  const glm::dvec3 start = site->start;
  std::vector<Arm> arms;
  for (const std::optional<TubePoint>& a : {pointAlong(parent, attach, -1, armMm), pointAlong(parent, attach, 1, armMm), pointAlong(branch, 0, 1, armMm)})
    if (a && glm::distance(a->positionMm, start) > 0.5 * voxel) arms.push_back(armThrough(*a, start));
  if (arms.size() < 2) return std::nullopt;
  double ballMm = 0;
  for (const Arm& a : arms) ballMm = std::max(ballMm, glm::distance(a.anchor, start));
  if (glm::distance(parent.front().positionMm, start) < ballMm + s.parentStartClearRadii * r) return std::nullopt;
  const std::vector<Sample> samples = junction_model::samplesIn(volume, exclude, start, ballMm + 0.5 * r, s.maxVoxels, [](const glm::dvec3&) { return true; });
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
  if (m.meetRadiusMm > s.maxMeetingRadius * std::max({site->upstream, site->downstream, site->own})) return std::nullopt;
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
  if (s.narrowForks)
    out = moveBranchPoints(out, [&](std::span<const TubePoint> parent, std::span<const TubePoint> branch, std::size_t attach, std::size_t) {
      return narrowForkPoint(volume, exclude, parent, branch, attach, s.narrowFork);
    });
  if (report) *report = branchPointMoves(tree, out);
  return out;
}

}  // namespace tc
