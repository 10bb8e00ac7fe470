#include "reformat_layout.h"

#include <algorithm>
#include <cmath>

#include "model/input_error.h"

namespace tc {

const char* reformatViewName(ReformatView view) {
  switch (view) {
    case ReformatView::Cross: return "cross";
    case ReformatView::Straightened: return "straightened";
    case ReformatView::Stretched: return "stretched";
    case ReformatView::Projected: return "projected";
    case ReformatView::Axial: return "axial";
    case ReformatView::Coronal: return "coronal";
    case ReformatView::Sagittal: return "sagittal";
  }
  return "?";
}

namespace {

double defaultHalfWidth(const VesselPath& path, const ReformatSettings& s) {
  if (s.halfWidthMm > 0) return s.halfWidthMm;
  double r = 0;
  for (const PathSample& p : path.samples) r = std::max(r, p.radiusMm);
  return std::max(3.0 * r, 5.0);
}

// Rows of a plane through `centre` with image axes `right` and `down`.
void planeRows(ReformatLayout& l, const glm::dvec3& centre, const glm::dvec3& right, const glm::dvec3& down, double arcMm) {
  l.rightWorld = right, l.downWorld = down, l.planeNormal = glm::cross(right, down);
  l.rows.resize(static_cast<std::size_t>(l.height));
  for (int y = 0; y < l.height; ++y) {
    ReformatRow& r = l.rows[static_cast<std::size_t>(y)];
    r.originMm = centre + l.pixelMm * ((0.5 - 0.5 * l.width) * right + (y + 0.5 - 0.5 * l.height) * down);
    r.across = right, r.slabNormal = l.planeNormal, r.arcMm = arcMm, r.valid = true;
  }
}

void layoutCross(ReformatLayout& l, const VesselPath& path, double angle, double halfWidth) {
  const PathSample c = path.at(l.cursorArcMm);
  const glm::dvec3 right = std::cos(angle) * c.normal + std::sin(angle) * c.binormal;
  l.pixelMm = 2 * halfWidth / std::min(l.width, l.height);
  l.cursorMm = c.positionMm;
  planeRows(l, c.positionMm, right, glm::cross(c.tangent, right), l.cursorArcMm);
  for (const PathSample& p : path.samples) l.pathPixels.push_back(planePixel(l, p.positionMm));
}

// Axial, coronal and sagittal in radiological convention (the patient's right on the image's
// left; anterior up in axial, superior up in coronal and sagittal, anterior left in sagittal),
// fitted to the volume's box, through the cursor.
void layoutSlice(ReformatLayout& l, const VesselPath& path, const Volume& volume) {
  const PathSample c = path.at(l.cursorArcMm);
  glm::dvec3 right(1, 0, 0), down(0, 1, 0);
  if (l.view == ReformatView::Coronal) down = {0, 0, -1};
  if (l.view == ReformatView::Sagittal) right = {0, 1, 0}, down = {0, 0, -1};
  const glm::dvec3 normal = glm::cross(right, down);
  glm::dvec2 lo(1e300), hi(-1e300);
  glm::dvec3 boxCentre(0.0);
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner = volume.worldFromIndex(glm::dvec3(k & 1 ? volume.dims[0] - 0.5 : -0.5, k & 2 ? volume.dims[1] - 0.5 : -0.5,
                                                               k & 4 ? volume.dims[2] - 0.5 : -0.5));
    boxCentre += corner / 8.0;
    const glm::dvec2 q(glm::dot(corner, right), glm::dot(corner, down));
    lo = glm::min(lo, q), hi = glm::max(hi, q);
  }
  l.pixelMm = std::max((hi.x - lo.x) / l.width, (hi.y - lo.y) / l.height);
  const glm::dvec3 centre = boxCentre + glm::dot(c.positionMm - boxCentre, normal) * normal;
  l.cursorMm = c.positionMm;
  planeRows(l, centre, right, down, l.cursorArcMm);
  for (const PathSample& p : path.samples) l.pathPixels.push_back(planePixel(l, p.positionMm));
}

void layoutStraightened(ReformatLayout& l, const VesselPath& path, double angle, double halfWidth) {
  const double length = path.lengthMm();
  l.pixelMm = std::max(length / l.height, 2 * halfWidth / l.width);
  const auto arcOfRow = [&](double y) { return (y + 0.5 - 0.5 * l.height) * l.pixelMm + 0.5 * length; };
  l.rows.resize(static_cast<std::size_t>(l.height));
  for (int y = 0; y < l.height; ++y) {
    ReformatRow& r = l.rows[static_cast<std::size_t>(y)];
    r.arcMm = arcOfRow(y);
    r.valid = r.arcMm >= -0.5 * l.pixelMm && r.arcMm <= length + 0.5 * l.pixelMm;
    const PathSample p = path.at(r.arcMm);
    r.across = std::cos(angle) * p.normal + std::sin(angle) * p.binormal;
    r.originMm = p.positionMm + (0.5 - 0.5 * l.width) * l.pixelMm * r.across;
    r.slabNormal = glm::cross(p.tangent, r.across);
  }
  const PathSample mid = path.at(0.5 * length);
  l.rightWorld = std::cos(angle) * mid.normal + std::sin(angle) * mid.binormal, l.downWorld = mid.tangent;
  for (const PathSample& p : path.samples) l.pathPixels.push_back({0.5 * l.width - 0.5, (p.arcMm - 0.5 * length) / l.pixelMm + 0.5 * l.height - 0.5});
}

// The fixed direction across the path of the stretched and projected CPRs: the anterior made
// normal to the path's overall direction, rotated about it by the angle.
struct FixedAxes {
  glm::dvec3 along, across, view;
};

FixedAxes fixedAxes(const VesselPath& path, double angle) {
  glm::dvec3 d = path.samples.back().positionMm - path.samples.front().positionMm;
  d = glm::length(d) > 1e-6 ? glm::normalize(d) : path.samples.front().tangent;
  const glm::dvec3 ref = std::abs(d.y) < 0.9 ? glm::dvec3(0, -1, 0) : glm::dvec3(0, 0, 1);
  const glm::dvec3 v0 = glm::normalize(ref - glm::dot(ref, d) * d);
  const glm::dvec3 v = std::cos(angle) * v0 + std::sin(angle) * glm::cross(d, v0);
  return {d, v, glm::cross(v, d)};
}

// A CPR row at path parameter (segment i, fraction f) whose lateral coordinate along `v` is x.
ReformatRow cprRow(const VesselPath& path, std::size_t i, double f, const glm::dvec3& v, double xLeft, const std::vector<double>& x,
                   const glm::dvec3& slabNormal) {
  const PathSample &a = path.samples[i], &b = path.samples[std::min(i + 1, path.samples.size() - 1)];
  ReformatRow r;
  const glm::dvec3 p = a.positionMm + f * (b.positionMm - a.positionMm);
  const double xp = x[i] + f * (x[std::min(i + 1, x.size() - 1)] - x[i]);
  r.originMm = p + (xLeft - xp) * v;
  r.across = v, r.slabNormal = slabNormal, r.arcMm = a.arcMm + f * (b.arcMm - a.arcMm), r.valid = true;
  return r;
}

void layoutStretched(ReformatLayout& l, const VesselPath& path, double angle, double halfWidth) {
  const FixedAxes ax = fixedAxes(path, angle);
  const std::size_t n = path.samples.size();
  std::vector<double> x(n), y(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = glm::dot(path.samples[i].positionMm - path.samples[0].positionMm, ax.across);
    if (i == 0) continue;
    const glm::dvec3 d = path.samples[i].positionMm - path.samples[i - 1].positionMm;
    y[i] = y[i - 1] + std::sqrt(std::max(0.0, glm::dot(d, d) - glm::dot(d, ax.across) * glm::dot(d, ax.across)));
  }
  const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
  l.pixelMm = std::max(y.back() / l.height, (*xmax - *xmin + 2 * halfWidth) / l.width);
  const double xLeft = 0.5 * (*xmin + *xmax) - (0.5 * l.width - 0.5) * l.pixelMm;
  l.rows.resize(static_cast<std::size_t>(l.height));
  for (int row = 0; row < l.height; ++row) {
    const double Y = (row + 0.5 - 0.5 * l.height) * l.pixelMm + 0.5 * y.back();
    if (Y < 0 || Y > y.back() || n < 2) continue;
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(std::upper_bound(y.begin(), y.end(), Y) - y.begin()), n - 1) - 1;
    const double f = y[i + 1] > y[i] ? (Y - y[i]) / (y[i + 1] - y[i]) : 0.0;
    glm::dvec3 t = path.samples[i + 1].positionMm - path.samples[i].positionMm;
    t -= glm::dot(t, ax.across) * ax.across;
    const glm::dvec3 normal = glm::length(t) > 1e-9 ? glm::normalize(glm::cross(ax.across, t)) : ax.view;
    l.rows[static_cast<std::size_t>(row)] = cprRow(path, i, f, ax.across, xLeft, x, normal);
  }
  l.rightWorld = ax.across, l.downWorld = ax.along;
  for (std::size_t i = 0; i < n; ++i) l.pathPixels.push_back({(x[i] - xLeft) / l.pixelMm, (y[i] - 0.5 * y.back()) / l.pixelMm + 0.5 * l.height - 0.5});
}

void layoutProjected(ReformatLayout& l, const VesselPath& path, double angle, double halfWidth) {
  const FixedAxes ax = fixedAxes(path, angle);
  const std::size_t n = path.samples.size();
  std::vector<double> x(n), y(n), depth(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 d = path.samples[i].positionMm - path.samples[0].positionMm;
    x[i] = glm::dot(d, ax.across), y[i] = glm::dot(d, ax.along), depth[i] = glm::dot(d, ax.view);
  }
  const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
  const auto [ymin, ymax] = std::minmax_element(y.begin(), y.end());
  l.pixelMm = std::max((*ymax - *ymin) / l.height, (*xmax - *xmin + 2 * halfWidth) / l.width);
  const double xLeft = 0.5 * (*xmin + *xmax) - (0.5 * l.width - 0.5) * l.pixelMm, yMid = 0.5 * (*ymin + *ymax);
  l.rows.resize(static_cast<std::size_t>(l.height));
  for (int row = 0; row < l.height; ++row) {
    const double Y = (row + 0.5 - 0.5 * l.height) * l.pixelMm + yMid;
    double nearest = 1e300;
    for (std::size_t i = 0; i + 1 < n; ++i) {  // where the path doubles back, the part nearer the viewer
      const double lo = std::min(y[i], y[i + 1]), hi = std::max(y[i], y[i + 1]);
      if (Y < lo || Y > hi) continue;
      const double f = hi > lo ? (Y - y[i]) / (y[i + 1] - y[i]) : 0.0;
      const double dep = depth[i] + f * (depth[i + 1] - depth[i]);
      if (dep >= nearest) continue;
      nearest = dep;
      l.rows[static_cast<std::size_t>(row)] = cprRow(path, i, f, ax.across, xLeft, x, ax.view);
    }
  }
  l.rightWorld = ax.across, l.downWorld = ax.along, l.planeNormal = ax.view;
  for (std::size_t i = 0; i < n; ++i) l.pathPixels.push_back({(x[i] - xLeft) / l.pixelMm, (y[i] - yMid) / l.pixelMm + 0.5 * l.height - 0.5});
}

glm::dvec2 pathPixelAt(const ReformatLayout& l, const VesselPath& path, double arc) {
  if (l.pathPixels.empty()) return glm::dvec2(0.0);
  const double u = std::clamp(arc / path.stepMm, 0.0, static_cast<double>(l.pathPixels.size() - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(u), l.pathPixels.size() - 1), j = std::min(i + 1, l.pathPixels.size() - 1);
  return l.pathPixels[i] + (u - static_cast<double>(i)) * (l.pathPixels[j] - l.pathPixels[i]);
}

void checkSettings(const VesselPath& path, const ReformatSettings& s) {
  if (path.samples.empty()) throw InputError("reformat: the path is empty");
  if (s.width < 1 || s.width > 8192 || s.height < 1 || s.height > 8192)
    throw InputError("reformat: size " + std::to_string(s.width) + "x" + std::to_string(s.height) + ", expected 1..8192 each");
  if (!(s.slabMm >= 0) || !std::isfinite(s.slabMm)) throw InputError("reformat: slab " + std::to_string(s.slabMm) + " mm, expected >= 0");
  if (!std::isfinite(s.angleDeg)) throw InputError("reformat: the angle is not a finite number");
}

}  // namespace

glm::dvec2 planePixel(const ReformatLayout& l, const glm::dvec3& p) {
  const glm::dvec3 centre = l.rows.empty() ? glm::dvec3(0.0) : l.rows[0].originMm - l.pixelMm * ((0.5 - 0.5 * l.width) * l.rightWorld + (0.5 - 0.5 * l.height) * l.downWorld);
  const glm::dvec3 d = p - centre;
  return {glm::dot(d, l.rightWorld) / l.pixelMm + 0.5 * l.width - 0.5, glm::dot(d, l.downWorld) / l.pixelMm + 0.5 * l.height - 0.5};
}

ReformatLayout layoutReformat(const VesselPath& path, const Volume& volume, const ReformatSettings& s) {
  checkSettings(path, s);
  ReformatLayout l;
  l.view = s.view, l.width = s.width, l.height = s.height;
  l.cursorArcMm = std::isnan(s.cursorArcMm) ? path.lengthMm() : std::clamp(s.cursorArcMm, 0.0, path.lengthMm());
  const double angle = s.angleDeg * M_PI / 180.0, halfWidth = defaultHalfWidth(path, s);
  switch (s.view) {
    case ReformatView::Cross: layoutCross(l, path, angle, halfWidth); break;
    case ReformatView::Straightened: layoutStraightened(l, path, angle, halfWidth); break;
    case ReformatView::Stretched: layoutStretched(l, path, angle, halfWidth); break;
    case ReformatView::Projected: layoutProjected(l, path, angle, halfWidth); break;
    default: layoutSlice(l, path, volume); break;
  }
  const bool plane = s.view == ReformatView::Cross || s.view == ReformatView::Axial || s.view == ReformatView::Coronal || s.view == ReformatView::Sagittal;
  l.cursorMm = path.at(l.cursorArcMm).positionMm;
  l.cursorPixel = plane ? planePixel(l, l.cursorMm) : pathPixelAt(l, path, l.cursorArcMm);
  return l;
}

}  // namespace tc
