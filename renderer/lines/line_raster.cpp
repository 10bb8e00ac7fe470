#include "renderer/lines/line_raster.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace tc {

void speedColour(double f, float rgb[3]) {
  static const float stops[5][3] = {{0.05f, 0.1f, 0.6f}, {0.0f, 0.6f, 1.0f}, {0.2f, 0.9f, 0.4f}, {1.0f, 0.9f, 0.1f}, {0.95f, 0.15f, 0.1f}};
  const double u = std::clamp(std::isnan(f) ? 0.0 : f, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(u));
  const float a = static_cast<float>(u - k);
  for (int c = 0; c < 3; ++c) rgb[c] = stops[k][c] + a * (stops[k + 1][c] - stops[k][c]);
}

void classColour(FlowClass c, float rgb[3]) {
  const float vortex[3] = {0.95f, 0.12f, 0.1f}, laminar[3] = {0.15f, 0.8f, 0.25f};
  std::copy_n(c == FlowClass::Vortex ? vortex : laminar, 3, rgb);
}

namespace {

// A segment on the screen: pixel coordinates and view depth (along the forward axis) of its
// ends, its world ends, and the colour at each end.
struct ScreenSegment {
  glm::dvec2 a, b;
  double za, zb;
  glm::dvec3 pa, pb;
  float ca[3], cb[3];
  int x0, y0, x1, y1;  // pixel box, inclusive
};

struct Projector {
  const RayGenerator& rays;
  double halfWidthPx;
  int width, height;

  double viewDepth(const glm::dvec3& p) const { return glm::dot(p - rays.eye(), rays.forward()); }
  // Clips [pa, pb] to the near plane; false if it lies wholly behind.
  bool clip(glm::dvec3& pa, glm::dvec3& pb, float* ca, float* cb) const {
    const double nearZ = rays.nearMm() * 1.0001, za = viewDepth(pa), zb = viewDepth(pb);
    if (za <= nearZ && zb <= nearZ) return false;
    if (za > nearZ && zb > nearZ) return true;
    const double s = (nearZ - za) / (zb - za);
    const glm::dvec3 p = pa + s * (pb - pa);
    float c[3];
    for (int k = 0; k < 3; ++k) c[k] = ca[k] + static_cast<float>(s) * (cb[k] - ca[k]);
    if (za <= nearZ) pa = p, std::copy_n(c, 3, ca);
    else pb = p, std::copy_n(c, 3, cb);
    return true;
  }
  bool project(glm::dvec3 pa, glm::dvec3 pb, float* ca, float* cb, ScreenSegment& s) const {
    if (!clip(pa, pb, ca, cb)) return false;
    const auto ua = rays.pixelOf(pa), ub = rays.pixelOf(pb);
    if (!ua || !ub) return false;
    s.a = glm::dvec2(ua->x, ua->y);
    s.b = glm::dvec2(ub->x, ub->y);
    s.za = viewDepth(pa);
    s.zb = viewDepth(pb);
    s.pa = pa;
    s.pb = pb;
    std::copy_n(ca, 3, s.ca);
    std::copy_n(cb, 3, s.cb);
    s.x0 = std::max(0, static_cast<int>(std::floor(std::min(s.a.x, s.b.x) - halfWidthPx)));
    s.y0 = std::max(0, static_cast<int>(std::floor(std::min(s.a.y, s.b.y) - halfWidthPx)));
    s.x1 = std::min(width - 1, static_cast<int>(std::floor(std::max(s.a.x, s.b.x) + halfWidthPx)));
    s.y1 = std::min(height - 1, static_cast<int>(std::floor(std::max(s.a.y, s.b.y) + halfWidthPx)));
    return s.x0 <= s.x1 && s.y0 <= s.y1;
  }
};

void colourOf(const FlowLines& lines, std::size_t line, std::uint32_t point, const LineStyle& style, double top, float rgb[3]) {
  if (style.colour == LineColour::Class) classColour(lines.lineClass[line], rgb);
  else speedColour(lines.speedMmS[point] / top, rgb);
}

// Into `out` (cleared; its capacity is kept from frame to frame: fresh pages cost a fault each).
void projectSegments(const FlowLines& lines, const Projector& pr, const LineStyle& style, std::vector<ScreenSegment>& out) {
  double top = style.speedTopMmS;
  if (std::isnan(top) && !lines.speedMmS.empty()) {  // the 98th percentile: a few fast points do not darken the rest
    std::vector<float> s = lines.speedMmS;
    std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(s.size() - 1)), s.end());
    top = s[static_cast<std::size_t>(0.98 * static_cast<double>(s.size() - 1))];
  }
  if (std::isnan(top)) top = 1.0;
  top = std::max(top, 1e-9);
  out.clear();
  out.reserve(lines.points.size());
  ScreenSegment s;
  for (std::size_t l = 0; l < lines.lineCount(); ++l)
    for (std::uint32_t i = lines.lineStart[l]; i + 1 < lines.lineStart[l + 1]; ++i) {
      float ca[3], cb[3];
      colourOf(lines, l, i, style, top, ca);
      colourOf(lines, l, i + 1, style, top, cb);
      if (pr.project(glm::dvec3(lines.points[i]), glm::dvec3(lines.points[i + 1]), ca, cb, s)) out.push_back(s);
    }
}

// Writes pixel (x, y) if it lies within the band about s and its point on s is the nearest yet.
inline bool drawPixel(const ScreenSegment& s, int x, int y, const RayGenerator& rays, double halfWidthPx, LineImage& out) {
  const glm::dvec2 d = s.b - s.a, c(x + 0.5, y + 0.5);
  const double len2 = glm::dot(d, d);
  const double u = len2 > 0 ? std::clamp(glm::dot(c - s.a, d) / len2, 0.0, 1.0) : 0.0;
  const glm::dvec2 off = c - (s.a + u * d);
  if (glm::dot(off, off) > halfWidthPx * halfWidthPx) return false;
  // The screen parameter u to the segment's own: perspective divides by view depth.
  const double w = rays.parallel() ? u : u / s.zb / ((1 - u) / s.za + u / s.zb);
  const glm::dvec3 p = s.pa + w * (s.pb - s.pa);
  const float t = static_cast<float>(rays.parallel() ? glm::dot(p - rays.eye(), rays.forward()) : glm::distance(p, rays.eye()));
  const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(out.width) + static_cast<std::size_t>(x);
  if (!(t < out.depthMm[i])) return false;
  out.depthMm[i] = t;
  for (int k = 0; k < 3; ++k) out.rgb[3 * i + static_cast<std::size_t>(k)] = s.ca[k] + static_cast<float>(w) * (s.cb[k] - s.ca[k]);
  return true;
}

// Draws segment s into the pixels of `tile`; returns the pixels written. Along its major axis,
// each column (or row) visits only the pixels the band can cover there.
std::uint64_t drawSegment(const ScreenSegment& s, const Tile& tile, const RayGenerator& rays, double halfWidthPx, LineImage& out) {
  const int x0 = std::max(s.x0, tile.x0), x1 = std::min(s.x1, tile.x1 - 1), y0 = std::max(s.y0, tile.y0), y1 = std::min(s.y1, tile.y1 - 1);
  if (x0 > x1 || y0 > y1) return 0;
  const glm::dvec2 d = s.b - s.a;
  const bool xMajor = std::abs(d.x) >= std::abs(d.y);
  const double slope = xMajor ? (d.x != 0 ? d.y / d.x : 0) : (d.y != 0 ? d.x / d.y : 0);
  const double reach = halfWidthPx * std::sqrt(1 + slope * slope) + 1;  // across the major axis, at most
  std::uint64_t written = 0;
  const int m0 = xMajor ? x0 : y0, m1 = xMajor ? x1 : y1;
  for (int m = m0; m <= m1; ++m) {
    const double along = m + 0.5 - (xMajor ? s.a.x : s.a.y);
    const double centre = (xMajor ? s.a.y : s.a.x) + std::clamp(along, std::min(0.0, xMajor ? d.x : d.y), std::max(0.0, xMajor ? d.x : d.y)) * slope;
    const int lo = std::max(xMajor ? y0 : x0, static_cast<int>(std::floor(centre - reach))), hi = std::min(xMajor ? y1 : x1, static_cast<int>(std::floor(centre + reach)));
    for (int n = lo; n <= hi; ++n) written += xMajor ? drawPixel(s, m, n, rays, halfWidthPx, out) : drawPixel(s, n, m, rays, halfWidthPx, out);
  }
  return written;
}

}  // namespace

LineStats rasterizeLines(const FlowLines& lines, const Camera& camera, const LineStyle& style, TilePool& pool, LineImage& out) {
  const auto start = std::chrono::steady_clock::now();
  out.reset(camera.width, camera.height);
  const RayGenerator rays(camera);
  const double half = 0.5 * std::max(style.widthPx, 0.5);
  const Projector pr{rays, half, camera.width, camera.height};
  // Kept per thread between frames (the render worker draws every frame on one thread).
  thread_local std::vector<ScreenSegment> mySegs;
  thread_local std::vector<std::vector<std::uint32_t>> myBins;
  std::vector<ScreenSegment>& segs = mySegs;  // the tiles' threads read this thread's
  std::vector<std::vector<std::uint32_t>>& bins = myBins;
  projectSegments(lines, pr, style, segs);
  // Bins: the segments whose box meets each tile, in line order (the nearest-first test then
  // breaks ties the same way in every tile).
  const int ts = pool.tileSize(), tilesX = (camera.width + ts - 1) / ts, tilesY = (camera.height + ts - 1) / ts;
  bins.resize(static_cast<std::size_t>(tilesX * tilesY));
  for (auto& b : bins) b.clear();
  for (std::size_t k = 0; k < segs.size(); ++k)
    for (int ty = segs[k].y0 / ts; ty <= segs[k].y1 / ts; ++ty)
      for (int tx = segs[k].x0 / ts; tx <= segs[k].x1 / ts; ++tx) bins[static_cast<std::size_t>(tx * tilesY + ty)].push_back(static_cast<std::uint32_t>(k));
  std::vector<std::uint64_t> written(static_cast<std::size_t>(pool.threads()), 0);
  pool.forEachTile(camera.width, camera.height, [&](const Tile& tile, int thread) {
    const auto& bin = bins[static_cast<std::size_t>((tile.x0 / ts) * tilesY + tile.y0 / ts)];
    for (std::uint32_t k : bin) written[static_cast<std::size_t>(thread)] += drawSegment(segs[k], tile, rays, half, out);
  });
  LineStats st;
  st.segments = segs.size();
  for (auto w : written) st.pixelsWritten += w;
  st.rasterMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return st;
}

}  // namespace tc
