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

using junction_model::Sample;

// A tube from a to b whose radius runs linearly from ra to rb.
struct Tube {
  glm::dvec3 a, b;
  double ra, rb;
};

// How far p lies outside the tube (negative inside).
double outside(const Tube& t, const glm::dvec3& p) {
  const glm::dvec3 ab = t.b - t.a;
  const double len2 = glm::dot(ab, ab);
  const double u = len2 > 1e-12 ? std::clamp(glm::dot(p - t.a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::distance(p, t.a + u * ab) - (t.ra + u * (t.rb - t.ra));
}

// The three arms' far ends (the parent upstream and downstream, the branch) and the branch's
// radius where it starts.
struct Anchors {
  std::array<TubePoint, 3> end;
  double branchStartRadiusMm;
};

// Parameters: the junction (3), the branch's bend (3), the junction's radius. Unbent, the bend is
// ignored and the branch runs straight from the junction.
class ForkCost : public vnl_cost_function {
 public:
  ForkCost(std::span<const Sample> samples, const Anchors& anchors, double maxRadiusMm, double sigmaMm, bool bent)
      : vnl_cost_function(7), samples_(samples), anchors_(anchors), maxRadiusMm_(maxRadiusMm), sigmaMm_(sigmaMm), bent_(bent) {}

  double f(const vnl_vector<double>& x) override {
    const glm::dvec3 junction(x[0], x[1], x[2]), bend = bent_ ? glm::dvec3(x[3], x[4], x[5]) : junction;
    const double r = x[6];
    if (!(r > 0.2 * sigmaMm_ && r <= maxRadiusMm_)) return 1e300;
    const auto& e = anchors_.end;
    const std::array<Tube, 4> tubes{Tube{junction, e[0].positionMm, r, e[0].radiusMm}, Tube{junction, e[1].positionMm, r, e[1].radiusMm},
                                    Tube{junction, bend, r, anchors_.branchStartRadiusMm},
                                    Tube{bend, e[2].positionMm, anchors_.branchStartRadiusMm, e[2].radiusMm}};
    const junction_model::Occupancy& occ = junction_model::occupancy();
    fit_ = junction_model::fitLinear(samples_, [&](const Sample& s) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Tube& t : tubes) nearest = std::min(nearest, outside(t, s.p));
      return occ(nearest / sigmaMm_);
    });
    return fit_.contrast > 0 ? fit_.residual : 1e299;  // a dark tube is no vessel
  }
  const junction_model::LinearFit& lastFit() const { return fit_; }

 private:
  std::span<const Sample> samples_;
  Anchors anchors_;
  double maxRadiusMm_, sigmaMm_;
  bool bent_;
  junction_model::LinearFit fit_;
};

// Nelder-Mead from the branch point, in two rounds (the second with a simplex half the size).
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

std::optional<Anchors> anchorsOf(std::span<const TubePoint> parent, std::span<const TubePoint> branch, std::size_t attach, double armMm) {
  const auto up = junction_model::pointAlong(parent, attach, -1, armMm, 1.0), down = junction_model::pointAlong(parent, attach, 1, armMm, 1.0);
  const auto own = junction_model::pointAlong(branch, 0, 1, armMm, 1.0);
  if (!up || !down || !own) return std::nullopt;
  return Anchors{{*up, *down, *own}, branch[0].radiusMm};
}

}  // namespace

std::optional<glm::dvec3> narrowForkPoint(const Volume& volume, std::span<const std::uint8_t> exclude, std::span<const TubePoint> parent,
                                          std::span<const TubePoint> branch, std::size_t attach, const NarrowForkSettings& s) {
  const double voxel = std::min({volume.spacingMm.x, volume.spacingMm.y, volume.spacingMm.z});
  const glm::dvec3 start = branch[0].positionMm;
  if (!volume.containsIndex(volume.indexFromWorld(start))) return std::nullopt;  // also NaN
  const double r = std::max(parent[attach].radiusMm, 1e-3);
  if (r > s.maxParentVoxels * voxel) return std::nullopt;
  const double armMm = std::max(s.armRadii * r, s.minArmVoxels * voxel);
  const double widest = std::max(junction_model::medianRadiusAlong(parent, attach, -1, armMm, 4 * armMm), junction_model::medianRadiusAlong(parent, attach, 1, armMm, 4 * armMm));
  if (junction_model::medianRadiusAlong(branch, 0, 1, armMm, 4 * armMm) < s.minBranchShare * widest) return std::nullopt;
  const std::optional<Anchors> anchors = anchorsOf(parent, branch, attach, armMm);
  if (!anchors) return std::nullopt;
  // The voxels along the arms as the tree has them, up to their far ends.
  const double pad = s.padVoxels * voxel;
  double ballMm = 0;
  for (const TubePoint& e : anchors->end) ballMm = std::max(ballMm, glm::distance(e.positionMm, start) + e.radiusMm + pad);
  const std::vector<Sample> samples = junction_model::samplesIn(volume, exclude, start, ballMm, s.maxVoxels, [&](const glm::dvec3& p) {
    for (const TubePoint& e : anchors->end) {
      const Tube t{start, e.positionMm, e.radiusMm, e.radiusMm};
      const glm::dvec3 ab = t.b - t.a;
      if (glm::dot(p - t.a, ab) <= glm::dot(ab, ab) && outside(t, p) < pad) return true;
    }
    return false;
  });
  if (samples.size() < 16) return std::nullopt;
  const double sigma = s.blurVoxels * voxel, maxRadius = 3 * r + 2 * voxel;
  ForkCost straight(samples, *anchors, maxRadius, sigma, false), bent(samples, *anchors, maxRadius, sigma, true);
  const double straightResidual = straight.f(minimise(straight, start, start, r, voxel, s.evaluations));
  // The bend starts where the branch leaves the parent's lumen (the skeleton's parting).
  const std::size_t exit = exitFromParent(parent, branch);
  const glm::dvec3 bendStart = exit < branch.size() && glm::distance(branch[exit].positionMm, start) < armMm ? branch[exit].positionMm : start;
  const vnl_vector<double> x = minimise(bent, start, bendStart, r, voxel, s.evaluations);
  const double bentResidual = bent.f(x);  // and lastFit() is this one's
  const glm::dvec3 junction(x[0], x[1], x[2]);
  if (!(bentResidual < 1e299) || !(bentResidual * s.minGain < straightResidual) || !(bent.lastFit().explained >= s.minExplained)) return std::nullopt;
  if (!(glm::distance(junction, start) <= s.reachRadii * r + voxel) || footOnAxis(parent, junction).distanceMm > s.offAxisRadii * r) return std::nullopt;
  return junction;
}

}  // namespace tc
