#pragma once
// What the two fits of branch points to the image share (junction_fit.cpp, narrow_fork_fit.cpp):
// the junction and the guards both apply, the voxels about it, the blurred walls' occupancy,
// points along a vessel's axis, and the closed-form fit of background + contrast x occupancy.
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "../vessel_tree.h"
#include "../volume.h"

namespace tc::junction_model {

// The occupancy of a blurred solid whose surface is x sigmas away (negative inside), 0.5 erfc(x /
// sqrt 2), tabulated over [-6, 6] (beyond that it is 0 or 1 to 1e-9).
class Occupancy {
 public:
  Occupancy();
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
const Occupancy& occupancy();

struct Sample {
  glm::dvec3 p;
  double value;
};

// The point `distanceMm` along a polyline from point `from` (step +1 or -1), with its radius; none
// when the line ends before `minShare` of that distance (then its last point).
std::optional<TubePoint> pointAlong(std::span<const TubePoint> pts, std::size_t from, int step, double distanceMm, double minShare = 0.5);

// The median radius of a polyline's points between fromMm and toMm along it from point `from`
// (0 when none lies there).
double medianRadiusAlong(std::span<const TubePoint> pts, std::size_t from, int step, double fromMm, double toMm);

// A branch's junction as both fits see it, with the vessels' widths away from it (median radii
// from one arm's length to farRadii arm lengths out), where a blob beside the junction does not
// widen them.
struct JunctionSite {
  double voxelMm;    // the smallest spacing
  glm::dvec3 start;  // the branch point
  double radiusMm;   // the parent's there
  double armMm;      // armRadii parent radii, at least minArmVoxels
  double upstream, downstream, own;
};
struct SiteRules {
  double maxParentVoxels, armRadii, minArmVoxels, farRadii, minBranchShare;
};
// None when the branch point lies outside the volume (or is NaN), the parent is thicker than
// maxParentVoxels, or the branch is thinner than minBranchShare of the parent's wider side.
std::optional<JunctionSite> junctionSite(const Volume& volume, std::span<const TubePoint> parent, std::span<const TubePoint> branch, std::size_t attach,
                                         const SiteRules& rules);

struct LinearFit {
  double residual = 0;   // sum of squares
  double contrast = 0;   // > 0: the tubes are brighter than about them
  double explained = 0;  // the share of the voxels' variance the model explains
};

// Background and contrast fitted in closed form to the voxels, given each one's occupancy
// (occupancyOf(sample)).
template <class OccupancyOf>
LinearFit fitLinear(std::span<const Sample> samples, OccupancyOf occupancyOf) {
  double sm = 0, smm = 0, smy = 0, sy = 0, syy = 0;
  for (const Sample& s : samples) {
    const double o = occupancyOf(s);
    sm += o;
    smm += o * o;
    smy += o * s.value;
    sy += s.value;
    syy += s.value * s.value;
  }
  const auto n = static_cast<double>(samples.size());
  const double var = smm - sm * sm / n, cov = smy - sm * sy / n, total = syy - sy * sy / n;
  LinearFit fit;
  fit.contrast = var > 1e-12 ? cov / var : 0.0;
  fit.residual = var > 1e-12 ? total - cov * cov / var : total;
  fit.explained = total > 0 ? 1.0 - fit.residual / total : 0.0;
  return fit;
}

// The voxels within radiusMm of `centre` that `keep` accepts (every k-th, to at most maxVoxels),
// skipping excluded ones.
template <class Keep>
std::vector<Sample> samplesIn(const Volume& v, std::span<const std::uint8_t> exclude, const glm::dvec3& centre, double radiusMm, std::size_t maxVoxels,
                              Keep keep) {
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
        if (glm::distance(p, centre) <= radiusMm && keep(p)) out.push_back({p, static_cast<double>(v.voxels[i])});
      }
  if (out.size() > maxVoxels) {
    const std::size_t stride = (out.size() + maxVoxels - 1) / maxVoxels;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < out.size(); i += stride) out[kept++] = out[i];
    out.resize(kept);
  }
  return out;
}

}  // namespace tc::junction_model
