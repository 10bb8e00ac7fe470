#include "vessel_path.h"

#include <algorithm>
#include <cmath>

#include "model/input_error.h"

namespace tc {

namespace {

struct TreeStep {
  int vesselIndex, point;
  bool operator==(const TreeStep&) const = default;
};

// Every tree point from the root down to `place`, a branch's first point (a copy of its parent's)
// left out.
std::vector<TreeStep> stepsFromRoot(const VesselTree& tree, const TreePlace& place, const char* what) {
  const int vi = tree.indexOfId(place.vesselId);
  if (vi < 0) throw InputError(std::string(what) + ": vessel " + std::to_string(place.vesselId) + " is not in the tree");
  const int count = static_cast<int>(tree.pointsOf(vi).size());
  const int k = place.point < 0 ? count - 1 : place.point;
  if (k >= count)
    throw InputError(std::string(what) + ": point " + std::to_string(k) + " of vessel " + std::to_string(place.vesselId) + ", which has " +
                     std::to_string(count) + " points (0.." + std::to_string(count - 1) + ")");
  std::vector<std::vector<TreeStep>> pieces;  // target first, root last
  for (int v = vi, last = k;;) {
    const int parent = tree.parentIndex(v);
    std::vector<TreeStep> piece;
    for (int p = parent >= 0 ? 1 : 0; p <= last; ++p) piece.push_back({v, p});
    pieces.push_back(std::move(piece));
    if (parent < 0) break;
    const int attach = tree.vessels()[static_cast<std::size_t>(v)].parentPoint;
    last = attach >= 0 ? attach : static_cast<int>(tree.pointsOf(parent).size()) - 1;
    v = parent;
  }
  std::vector<TreeStep> out;
  for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) out.insert(out.end(), it->begin(), it->end());
  return out;
}

// The tree points from `from` to `to`: up from `from` to where the two ways from the root part,
// then down to `to`.
std::vector<TreeStep> stepsBetween(const VesselTree& tree, const TreePlace& to, const TreePlace* from) {
  const std::vector<TreeStep> b = stepsFromRoot(tree, to, "--vessel");
  if (!from) return b;
  const std::vector<TreeStep> a = stepsFromRoot(tree, *from, "--to-vessel");
  std::size_t m = 0;
  while (m < a.size() && m < b.size() && a[m] == b[m]) ++m;
  if (m == 0) throw InputError("the two vessels " + std::to_string(from->vesselId) + " and " + std::to_string(to.vesselId) + " lie in different trees");
  std::vector<TreeStep> out(a.rbegin(), a.rend() - static_cast<std::ptrdiff_t>(m));
  out.push_back(a[m - 1]);
  out.insert(out.end(), b.begin() + static_cast<std::ptrdiff_t>(m), b.end());
  return out;
}

// A polyline with its arc length at every point, for interpolation.
struct Polyline {
  std::vector<TubePoint> points;
  std::vector<double> arc;
  std::vector<TreeStep> steps;

  glm::dvec3 positionAt(double s) const {
    const std::size_t i = segmentAt(s);
    if (i + 1 >= points.size()) return points.back().positionMm;
    const double f = (s - arc[i]) / (arc[i + 1] - arc[i]);
    return points[i].positionMm + f * (points[i + 1].positionMm - points[i].positionMm);
  }
  std::size_t segmentAt(double s) const {
    const auto it = std::upper_bound(arc.begin(), arc.end(), s);
    return it == arc.begin() ? 0 : std::min<std::size_t>(static_cast<std::size_t>(it - arc.begin()) - 1, points.size() - 1);
  }
};

Polyline polylineOf(const std::vector<TubePoint>& points, const std::vector<TreeStep>& steps) {
  Polyline line;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = line.points.empty() ? 0.0 : glm::distance(points[i].positionMm, line.points.back().positionMm);
    if (!line.points.empty() && d < 1e-9) continue;  // a repeated point (a branch joint)
    line.arc.push_back(line.arc.empty() ? 0.0 : line.arc.back() + d);
    line.points.push_back(points[i]);
    line.steps.push_back(steps.empty() ? TreeStep{0, static_cast<int>(i)} : steps[i]);
  }
  return line;
}

// A first normal the same for similar paths: the patient's anterior (-y in LPS) made normal to
// the tangent, or superior where the path runs front to back.
glm::dvec3 firstNormal(const glm::dvec3& t) {
  const glm::dvec3 ref = std::abs(t.y) < 0.9 ? glm::dvec3(0, -1, 0) : glm::dvec3(0, 0, 1);
  return glm::normalize(ref - glm::dot(ref, t) * t);
}

// The double reflection of Wang et al.: the frame at `a` carried to `b` with the least rotation.
glm::dvec3 transported(const PathSample& a, const PathSample& b) {
  const glm::dvec3 v1 = b.positionMm - a.positionMm;
  const double c1 = glm::dot(v1, v1);
  if (c1 < 1e-18) return a.normal;
  const glm::dvec3 rL = a.normal - (2.0 / c1) * glm::dot(v1, a.normal) * v1;
  const glm::dvec3 tL = a.tangent - (2.0 / c1) * glm::dot(v1, a.tangent) * v1;
  const glm::dvec3 v2 = b.tangent - tL;
  const double c2 = glm::dot(v2, v2);
  const glm::dvec3 r = c2 < 1e-18 ? rL : rL - (2.0 / c2) * glm::dot(v2, rL) * v2;
  return glm::normalize(r - glm::dot(r, b.tangent) * b.tangent);
}

// Each sample's tangent: the directions of the path's steps about it, Gaussian-weighted.
void smoothTangents(VesselPath& path, const PathSettings& s) {
  const std::size_t n = path.samples.size();
  std::vector<glm::dvec3> step(n > 1 ? n - 1 : 0);
  for (std::size_t i = 0; i + 1 < n; ++i) step[i] = path.samples[i + 1].positionMm - path.samples[i].positionMm;
  for (std::size_t k = 0; k < n; ++k) {
    PathSample& p = path.samples[k];
    const double sigma = s.tangentSigmaMm > 0 ? s.tangentSigmaMm : std::max(4.0, p.radiusMm);
    const auto reach = static_cast<std::ptrdiff_t>(std::ceil(3 * sigma / s.stepMm));
    glm::dvec3 sum(0.0);
    for (std::ptrdiff_t j = std::max<std::ptrdiff_t>(0, static_cast<std::ptrdiff_t>(k) - reach);
         j < std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(step.size()), static_cast<std::ptrdiff_t>(k) + reach); ++j) {
      const double d = (static_cast<double>(j) + 0.5 - static_cast<double>(k)) * s.stepMm;
      sum += std::exp(-0.5 * d * d / (sigma * sigma)) * step[static_cast<std::size_t>(j)];
    }
    p.tangent = glm::length(sum) > 1e-12 ? glm::normalize(sum) : (k > 0 ? path.samples[k - 1].tangent : glm::dvec3(0, 0, 1));
  }
}

VesselPath resampledPath(const Polyline& line, const PathSettings& s) {
  if (line.points.empty()) throw InputError("the path has no points");
  if (!(s.stepMm > 0)) throw InputError("the path step must be > 0 mm");
  VesselPath path;
  path.stepMm = s.stepMm;
  const double length = line.arc.back();
  const auto n = static_cast<std::size_t>(std::ceil(length / s.stepMm - 1e-9)) + 1;
  for (std::size_t k = 0; k < n; ++k) {
    PathSample p;
    p.arcMm = std::min(length, static_cast<double>(k) * s.stepMm);
    const std::size_t i = line.segmentAt(p.arcMm);
    const std::size_t j = std::min(i + 1, line.points.size() - 1);
    const double f = j > i ? (p.arcMm - line.arc[i]) / (line.arc[j] - line.arc[i]) : 0.0;
    p.positionMm = line.positionAt(p.arcMm);
    p.radiusMm = line.points[i].radiusMm + f * (line.points[j].radiusMm - line.points[i].radiusMm);
    const TreeStep near = f < 0.5 ? line.steps[i] : line.steps[j];
    p.vesselIndex = near.vesselIndex, p.point = near.point;
    path.samples.push_back(p);
  }
  smoothTangents(path, s);
  for (std::size_t k = 0; k < path.samples.size(); ++k) {
    PathSample& p = path.samples[k];
    p.normal = k == 0 ? firstNormal(p.tangent) : transported(path.samples[k - 1], p);
    p.binormal = glm::cross(p.tangent, p.normal);
  }
  return path;
}

}  // namespace

PathSample VesselPath::at(double arcMm) const {
  if (samples.size() < 2) return samples.front();
  const double u = std::clamp(arcMm / stepMm, 0.0, static_cast<double>(samples.size() - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(u), samples.size() - 2);
  const double f = std::min(1.0, u - static_cast<double>(i));
  const PathSample &a = samples[i], &b = samples[i + 1];
  PathSample p = f < 0.5 ? a : b;
  const double len = b.arcMm - a.arcMm;
  const double g = len > 0 ? std::clamp((std::clamp(arcMm, a.arcMm, b.arcMm) - a.arcMm) / len, 0.0, 1.0) : 0.0;
  p.arcMm = a.arcMm + g * len;
  p.positionMm = a.positionMm + g * (b.positionMm - a.positionMm);
  p.radiusMm = a.radiusMm + g * (b.radiusMm - a.radiusMm);
  p.tangent = glm::normalize(a.tangent + g * (b.tangent - a.tangent));
  const glm::dvec3 n = a.normal + g * (b.normal - a.normal);
  p.normal = glm::normalize(n - glm::dot(n, p.tangent) * p.tangent);
  p.binormal = glm::cross(p.tangent, p.normal);
  return p;
}

std::size_t VesselPath::nearestSample(const glm::dvec3& pointMm) const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < samples.size(); ++i)
    if (glm::distance(samples[i].positionMm, pointMm) < glm::distance(samples[best].positionMm, pointMm)) best = i;
  return best;
}

VesselPath pathAlongTree(const VesselTree& tree, const TreePlace& to, const TreePlace* from, const PathSettings& settings) {
  const std::vector<TreeStep> steps = stepsBetween(tree, to, from);
  std::vector<TubePoint> points;
  for (const TreeStep& s : steps) points.push_back(tree.pointsOf(s.vesselIndex)[static_cast<std::size_t>(s.point)]);
  return resampledPath(polylineOf(points, steps), settings);
}

VesselPath longestLeafPath(const VesselTree& tree, const PathSettings& settings) {
  VesselPath best;
  for (int v = 0; v < static_cast<int>(tree.vesselCount()); ++v) {
    if (!tree.children(v).empty()) continue;
    VesselPath p = pathAlongTree(tree, {tree.vessels()[static_cast<std::size_t>(v)].id, -1}, nullptr, settings);
    if (p.lengthMm() > best.lengthMm()) best = std::move(p);
  }
  return best;
}

VesselPath pathThrough(const std::vector<TubePoint>& points, const PathSettings& settings) {
  return resampledPath(polylineOf(points, {}), settings);
}

}  // namespace tc
