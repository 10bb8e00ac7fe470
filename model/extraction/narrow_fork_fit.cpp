#include "narrow_fork_fit.h"

#include <vnl/algo/vnl_amoeba.h>
#include <vnl/vnl_cost_function.h>

#include <algorithm>
#include <array>
#include <limits>

#include "branch_junctions.h"
#include "junction_model.h"

namespace tc {

namespace {

using junction_model::pointAlong;
using junction_model::Sample;

// A tube from a to b whose radius runs linearly from ra to rb (its axis and length squared kept,
// for the per-voxel test).
struct Tube {
  Tube() = default;
  Tube(const glm::dvec3& from, const glm::dvec3& to, double r0, double r1) : a(from), ab(to - from), len2(glm::dot(ab, ab)), ra(r0), rb(r1) {}
  glm::dvec3 a{0.0}, ab{0.0};
  double len2 = 0, ra = 0, rb = 0;
};

// Where p falls along the tube (0 at a, 1 at b; unclamped).
double along(const Tube& t, const glm::dvec3& p) { return t.len2 > 1e-12 ? glm::dot(p - t.a, t.ab) / t.len2 : 0.0; }

// How far p lies outside the tube (negative inside).
double outside(const Tube& t, const glm::dvec3& p) {
  const double u = std::clamp(along(t, p), 0.0, 1.0);
  return glm::distance(p, t.a + u * t.ab) - (t.ra + u * (t.rb - t.ra));
}

// The three arms (the parent upstream and downstream, the branch): their far ends, and their
// radii where they start.
struct Anchors {
  std::array<TubePoint, 3> end;
  std::array<double, 3> startRadiusMm;
};

// Parameters: the junction (3), the bend (3), the junction's radius. One arm (bentArm) runs from
// the junction to the bend and on to its far end; the others, and every arm when bentArm is -1
// (the bend then ignored), run straight from the junction.
class ForkCost : public vnl_cost_function {
 public:
  ForkCost(std::span<const Sample> samples, const Anchors& anchors, double maxRadiusMm, double sigmaMm, int bentArm)
      : vnl_cost_function(7), samples_(samples), anchors_(anchors), maxRadiusMm_(maxRadiusMm), sigmaMm_(sigmaMm), bentArm_(bentArm) {}

  double f(const vnl_vector<double>& x) override {
    const glm::dvec3 junction(x[0], x[1], x[2]), bend(x[3], x[4], x[5]);
    const double r = x[6];
    if (!(r > 0.2 * sigmaMm_ && r <= maxRadiusMm_)) return 1e300;
    std::array<Tube, 4> tubes{};
    std::size_t n = 0;
    for (int k = 0; k < 3; ++k) {
      const TubePoint& e = anchors_.end[static_cast<std::size_t>(k)];
      if (k != bentArm_) {  // the branch keeps its own radius at the junction
        tubes[n++] = Tube(junction, e.positionMm, k == 2 ? anchors_.startRadiusMm[2] : r, e.radiusMm);
        continue;
      }
      const double atBend = anchors_.startRadiusMm[static_cast<std::size_t>(k)];
      tubes[n++] = Tube(junction, bend, r, atBend);
      tubes[n++] = Tube(bend, e.positionMm, atBend, e.radiusMm);
    }
    const junction_model::Occupancy& occ = junction_model::occupancy();
    fit_ = junction_model::fitLinear(samples_, [&](const Sample& s) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t t = 0; t < n; ++t) nearest = std::min(nearest, outside(tubes[t], s.p));
      return occ(nearest / sigmaMm_);
    });
    return fit_.contrast > 0 ? fit_.residual : 1e299;  // a dark tube is no vessel
  }
  const junction_model::LinearFit& lastFit() const { return fit_; }

 private:
  std::span<const Sample> samples_;
  Anchors anchors_;
  double maxRadiusMm_, sigmaMm_;
  int bentArm_;
  junction_model::LinearFit fit_;
};

// Nelder-Mead from the given junction and bend, in two rounds (the second with a simplex half
// the size).
vnl_vector<double> minimise(ForkCost& cost, const glm::dvec3& junction, const glm::dvec3& bend, double radiusMm, double voxel, int evaluations) {
  vnl_vector<double> x(7), step(7, 0.6 * voxel);
  for (unsigned k = 0; k < 3; ++k) x[k] = junction[static_cast<int>(k)], x[k + 3] = bend[static_cast<int>(k)];
  x[6] = radiusMm;
  step[6] = 0.2 * voxel;
  for (const double scale : {1.0, 0.5}) {
    vnl_amoeba amoeba(cost);
    amoeba.set_max_iterations(evaluations);
    amoeba.set_x_tolerance(0.03 * voxel);
    amoeba.set_f_tolerance(1e-5 * std::max(1.0, cost.f(x)));
    amoeba.minimize(x, scale * step);
  }
  return x;
}

// The first point along `pts` from `from` (step +1 or -1) outside the lumen of `other`, within
// maxMm along; else the point `from`.
glm::dvec3 partingAlong(std::span<const TubePoint> pts, std::size_t from, int step, std::span<const TubePoint> other, double maxMm) {
  double arc = 0;
  for (auto k = static_cast<std::ptrdiff_t>(from); k + step >= 0 && k + step < static_cast<std::ptrdiff_t>(pts.size()); k += step) {
    const TubePoint& next = pts[static_cast<std::size_t>(k + step)];
    arc += glm::distance(next.positionMm, pts[static_cast<std::size_t>(k)].positionMm);
    if (arc > maxMm) break;
    const AxisFoot f = footOnAxis(other, next.positionMm);
    if (f.distanceMm > f.radiusMm) return next.positionMm;
  }
  return pts[from].positionMm;
}

std::optional<Anchors> anchorsOf(std::span<const TubePoint> parent, std::span<const TubePoint> branch, std::size_t attach, double armMm) {
  const auto up = pointAlong(parent, attach, -1, armMm, 1.0), down = pointAlong(parent, attach, 1, armMm, 1.0);
  const auto own = pointAlong(branch, 0, 1, armMm, 1.0);
  if (!up || !down || !own) return std::nullopt;
  return Anchors{{*up, *down, *own}, {parent[attach].radiusMm, parent[attach].radiusMm, branch[0].radiusMm}};
}

// The voxels along the arms as the tree has them, up to their far ends: within `pad` of a tube
// of each far end's radius.
std::vector<Sample> samplesAlongArms(const Volume& volume, std::span<const std::uint8_t> exclude, const glm::dvec3& start, const Anchors& anchors,
                                     double pad, std::size_t maxVoxels) {
  double ballMm = 0;
  std::array<Tube, 3> tubes{};
  for (std::size_t k = 0; k < 3; ++k) {
    const TubePoint& e = anchors.end[k];
    ballMm = std::max(ballMm, glm::distance(e.positionMm, start) + e.radiusMm + pad);
    tubes[k] = Tube(start, e.positionMm, e.radiusMm, e.radiusMm);
  }
  return junction_model::samplesIn(volume, exclude, start, ballMm, maxVoxels, [&](const glm::dvec3& p) {
    for (const Tube& t : tubes)
      if (along(t, p) <= 1.0 && outside(t, p) < pad) return true;
    return false;
  });
}

struct BentFit {
  vnl_vector<double> x;
  double residual = 1e300, runnerUp = 1e300;  // the best bent arm's, and the next best's
  double explained = 0;
};

// The bend on each arm in turn, each from its own start.
BentFit bestBend(std::span<const Sample> samples, const Anchors& anchors, const std::array<glm::dvec3, 3>& bendStart, const glm::dvec3& start,
                 double radiusMm, double voxel, double sigma, double maxRadius, int evaluations) {
  BentFit best;
  for (int arm = 2; arm >= 0; --arm) {
    ForkCost bent(samples, anchors, maxRadius, sigma, arm);
    const vnl_vector<double> y = minimise(bent, start, bendStart[static_cast<std::size_t>(arm)], radiusMm, voxel, evaluations);
    const double f = bent.f(y);
    if (f < best.residual) {
      best.runnerUp = best.residual;
      best.x = y, best.residual = f, best.explained = bent.lastFit().explained;
    } else {
      best.runnerUp = std::min(best.runnerUp, f);
    }
  }
  return best;
}

}  // namespace

std::optional<glm::dvec3> narrowForkPoint(const Volume& volume, std::span<const std::uint8_t> exclude, std::span<const TubePoint> parent,
                                          std::span<const TubePoint> branch, std::size_t attach, const NarrowForkSettings& s) {
  const auto site = junction_model::junctionSite(volume, parent, branch, attach,
                                                 {s.maxParentVoxels, s.armRadii, s.minArmVoxels, s.widthRadii, s.minBranchShare});
  if (!site) return std::nullopt;
  const double voxel = site->voxelMm, r = site->radiusMm, armMm = site->armMm;
  const glm::dvec3 start = site->start;
  const std::optional<Anchors> anchors = anchorsOf(parent, branch, attach, armMm);
  if (!anchors) return std::nullopt;
  const std::vector<Sample> samples = samplesAlongArms(volume, exclude, start, *anchors, s.padVoxels * voxel, s.maxVoxels);
  if (samples.size() < 16) return std::nullopt;
  const double sigma = s.blurVoxels * voxel, maxRadius = 3 * r + 2 * voxel;
  ForkCost straight(samples, *anchors, maxRadius, sigma, -1);
  const double straightResidual = straight.f(minimise(straight, start, start, r, voxel, s.evaluations));
  // Each arm's bend starts where it leaves the other vessel's lumen (the skeleton's parting).
  const std::array<glm::dvec3, 3> bendStart{partingAlong(parent, attach, -1, branch, armMm), partingAlong(parent, attach, 1, branch, armMm),
                                            partingAlong(branch, 0, 1, parent, armMm)};
  const BentFit fit = bestBend(samples, *anchors, bendStart, start, r, voxel, sigma, maxRadius, s.evaluations);
  if (!(fit.residual < 1e299) || !(fit.residual * s.minMargin < fit.runnerUp)) return std::nullopt;  // the best must stand out
  if (!(fit.residual * s.minGain < straightResidual) || !(fit.explained >= s.minExplained)) return std::nullopt;
  const glm::dvec3 junction(fit.x[0], fit.x[1], fit.x[2]);
  const double offAxis = std::min(footOnAxis(parent, junction).distanceMm, footOnAxis(branch, junction).distanceMm);
  if (!(glm::distance(junction, start) <= s.reachRadii * r + voxel) || offAxis > s.offAxisRadii * r) return std::nullopt;
  return junction;
}

}  // namespace tc
