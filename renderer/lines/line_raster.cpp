#include "renderer/lines/line_raster.h"

#include "renderer/lines/segment_tile.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace tc {

namespace {

// One point of the lines as the camera sees it, in float (the segments are drawn in float):
// relative to the eye (mm), its view depth along the forward axis, where it appears (pixels;
// meaningful only in front of the near plane).
struct ViewPoint {
  glm::vec3 rel;
  float z;
  glm::vec2 px;
};

struct Projector {
  float halfWidthPx, simplifyPx;
  int width, height;
  float nearPlane, nearZ;  // the camera's near plane, and the depth just in front of it where segments are cut
  float mmPerPxAtUnitDepth;  // the pixel's size in mm is this times the view depth (perspective)
  bool parallel;
  // RayGenerator::pixelOf's mapping in float, one division a point: pixel x = cx + kx * right / z.
  glm::vec3 eye, forward, right, up;
  float cx, cy, kx, ky;

  Projector(const RayGenerator& r, double half, double simplify, int w, int h)
      : halfWidthPx(static_cast<float>(half)), simplifyPx(static_cast<float>(simplify)), width(w), height(h),
        nearPlane(static_cast<float>(r.nearMm())), nearZ(static_cast<float>(r.nearMm() * 1.0001)), mmPerPxAtUnitDepth(static_cast<float>(2 * r.halfHeight() / h)),
        parallel(r.parallel()), eye(r.eye()), forward(r.forward()), right(r.right()), up(r.up()),
        cx(0.5f * static_cast<float>(w)), cy(0.5f * static_cast<float>(h)), kx(static_cast<float>(0.5 * w / r.halfWidth())),
        ky(static_cast<float>(0.5 * h / r.halfHeight())) {}

  ViewPoint fromEye(const glm::vec3& rel) const {
    ViewPoint v;
    v.rel = rel;
    v.z = glm::dot(rel, forward);
    const float inv = parallel ? 1.0f : 1.0f / v.z;  // behind the eye: unused (not in front)
    v.px = glm::vec2(cx + kx * glm::dot(rel, right) * inv, cy - ky * glm::dot(rel, up) * inv);
    return v;
  }
  ViewPoint view(const glm::vec3& p) const { return fromEye(p - eye); }
  bool inFront(const ViewPoint& v) const { return v.z > nearZ; }
  float pixelMm(float z) const { return parallel ? mmPerPxAtUnitDepth : z * mmPerPxAtUnitDepth; }

  // Whether points (i, k] of `v` may be drawn as one segment from i to k: a chord of at most
  // 1.5 pixels from which no point between strays more than simplifyPx, on the screen or in
  // depth (simplifyPx of a pixel's size in mm, in 3D), so the band and its depths move by at
  // most that.
  bool mergeable(const ViewPoint* v, std::size_t i, std::size_t k) const {
    if (!inFront(v[k])) return false;
    const glm::vec2 d = v[k].px - v[i].px;
    const float len2 = glm::dot(d, d);
    if (len2 > 1.5f * 1.5f) return false;
    const glm::vec3 e = v[k].rel - v[i].rel;
    const float e2 = glm::dot(e, e);
    const float invLen2 = len2 > 0 ? 1 / len2 : 0.0f, invE2 = e2 > 0 ? 1 / e2 : 0.0f;  // one division a test, not two a point
    for (std::size_t m = i + 1; m < k; ++m) {
      if (!inFront(v[m])) return false;
      const float u = std::clamp(glm::dot(v[m].px - v[i].px, d) * invLen2, 0.0f, 1.0f);
      const glm::vec2 off = v[m].px - (v[i].px + u * d);
      if (glm::dot(off, off) > simplifyPx * simplifyPx) return false;
      const float w = std::clamp(glm::dot(v[m].rel - v[i].rel, e) * invE2, 0.0f, 1.0f);
      const glm::vec3 gap = v[m].rel - (v[i].rel + w * e);
      const float tolerance = simplifyPx * pixelMm(v[m].z);
      if (glm::dot(gap, gap) > tolerance * tolerance) return false;
    }
    return true;
  }

  // The segment A-B (coloured by values ca, cb) clipped at the near plane and projected,
  // appended to `out` if any of it lies in front of the near plane and on the image.
  void segment(ViewPoint a, ViewPoint b, float ca, float cb, std::vector<ScreenSegment>& out) const {
    if (!inFront(a) && !inFront(b)) return;
    if (!inFront(a) || !inFront(b)) {  // through the near plane: the part in front
      const float f = (nearZ - a.z) / (b.z - a.z);
      const ViewPoint c = fromEye(a.rel + f * (b.rel - a.rel));
      if (!(c.z > nearPlane)) return;  // rounding put the cut behind the plane
      (inFront(a) ? cb : ca) = ca + f * (cb - ca);
      (inFront(a) ? b : a) = c;
    }
    const ScreenSegment s{a.px, b.px, a.z, b.z, ca, cb};
    if (pixelBox(s, halfWidthPx, width, height).empty()) return;
    out.push_back(s);
  }
};

// The top of the speed scale: the style's, else the lines' 98th percentile (a few fast points
// do not darken the rest).
double speedTop(const FlowLines& lines, const LineStyle& style) {
  double top = style.speedTopMmS;
  if (std::isnan(top) && !lines.speedMmS.empty()) {
    thread_local std::vector<float> s;
    s.assign(lines.speedMmS.begin(), lines.speedMmS.end());
    const auto k = static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(s.size() - 1));
    std::nth_element(s.begin(), s.begin() + k, s.end());
    top = s[static_cast<std::size_t>(k)];
  }
  if (std::isnan(top)) top = 1.0;
  return std::max(top, 1e-9);
}

// The segments of lines [l0, l1), in line order, into `out` (cleared). Each point is projected
// once; with simplification, a run of points that stays within it of its chord becomes one
// segment: the longest of at most kMaxMergedPoints steps, tried longest first (on dense lines
// the first try holds, one pass over the points between, where growing the run a point at a
// time rechecked them at every step).
constexpr std::size_t kMaxMergedPoints = 12;

// The last point that may end a merged run from point i: a point m farther than 1.5 +
// simplifyPx pixels from point i lies more than simplifyPx from any chord from i of at most 1.5
// pixels, so no run through m can merge (nor through a point behind the near plane). Where
// points lie a pixel apart, this leaves one or two runs to try instead of kMaxMergedPoints.
std::size_t lastMergeCandidate(const Projector& pr, const ViewPoint* v, std::size_t i, std::size_t n) {
  const float reach = 1.5f + pr.simplifyPx, reach2 = reach * reach;
  const std::size_t last = std::min(n - 1, i + kMaxMergedPoints);
  for (std::size_t m = i + 1; m <= last; ++m) {
    const glm::vec2 d = v[m].px - v[i].px;
    if (!pr.inFront(v[m]) || glm::dot(d, d) > reach2) return m > i + 1 ? m - 1 : i + 1;
  }
  return last;
}

void projectLines(const FlowLines& lines, std::size_t l0, std::size_t l1, const Projector& pr, const LineColouring& colouring,
                  std::vector<ViewPoint>& v, std::vector<ScreenSegment>& out) {
  out.clear();
  for (std::size_t l = l0; l < l1; ++l) {
    const std::uint32_t p0 = lines.lineStart[l], n = lines.lineStart[l + 1] - p0;
    if (v.size() < n) v.resize(n);  // scratch: grown, never shrunk (resize would clear what it regrows)
    for (std::uint32_t i = 0; i < n; ++i) v[i] = pr.view(lines.points[p0 + i]);
    const auto colour = [&](std::size_t i) { return colouring.valueOf(lines, l, p0 + i); };
    for (std::size_t i = 0; i + 1 < n;) {
      std::size_t j = i + 1;
      if (pr.simplifyPx > 0 && pr.inFront(v[i]))
        for (std::size_t k = lastMergeCandidate(pr, v.data(), i, n); k > j; --k)
          if (pr.mergeable(v.data(), i, k)) {
            j = k;
            break;
          }
      pr.segment(v[i], v[j], colour(i), colour(j), out);
      i = j;
    }
  }
}

// The segments binned by tile, in line order within each (the nearest-first test then breaks
// ties the same way in every tile): tile t's are order[start[t], start[t + 1]). Each chunk
// counts and places its own segments, on every thread, at offsets laid out tile by tile and
// chunk by chunk within a tile; the chunks are read in place, not joined.
struct TileBins {
  int tileSize, tilesY;
  std::size_t tiles;
  float halfWidthPx;
  int width, height;

  template <class F>
  void forTiles(const ScreenSegment& s, F&& f) const {
    const PixelBox box = pixelBox(s, halfWidthPx, width, height);
    for (int tx = box.x0 / tileSize; tx <= box.x1 / tileSize; ++tx)
      for (int ty = box.y0 / tileSize; ty <= box.y1 / tileSize; ++ty) f(static_cast<std::size_t>(tx * tilesY + ty));
  }
  // counts[c * tiles + t]: chunk c's segments in tile t.
  void count(const std::vector<ScreenSegment>& chunk, std::uint32_t* counts) const {
    std::fill(counts, counts + tiles, 0u);
    for (const ScreenSegment& s : chunk) forTiles(s, [&](std::size_t t) { ++counts[t]; });
  }
  // The counts to each (chunk, tile)'s first slot, in place; start[t] is tile t's first.
  void layOut(std::vector<std::uint32_t>& counts, std::size_t chunks, std::vector<std::uint32_t>& start) const {
    start.assign(tiles + 1, 0);
    std::uint32_t at = 0;
    for (std::size_t t = 0; t < tiles; ++t) {
      start[t] = at;
      for (std::size_t c = 0; c < chunks; ++c) {
        const std::uint32_t n = counts[c * tiles + t];
        counts[c * tiles + t] = at;
        at += n;
      }
    }
    start[tiles] = at;
  }
  void place(const std::vector<ScreenSegment>& chunk, std::uint32_t* slots, const ScreenSegment** order) const {
    for (const ScreenSegment& s : chunk) forTiles(s, [&](std::size_t t) { order[slots[t]++] = &s; });
  }
};

// Per-frame buffers, kept per calling thread between frames (the render worker draws every
// frame on one thread): fresh pages cost a fault each.
struct RasterBuffers {
  std::vector<std::vector<ScreenSegment>> chunks;
  std::vector<std::vector<ViewPoint>> points;  // per pool thread
  std::vector<std::uint32_t> tileCounts, binStart;  // per chunk and tile; per tile
  std::vector<const ScreenSegment*> binned;
  std::vector<SegmentTile> tiles;  // per pool thread
};

}  // namespace

LineStats rasterizeLines(const FlowLines& lines, const Camera& camera, const LineStyle& style, TilePool& pool, LineImage& out) {
  const auto start = std::chrono::steady_clock::now();
  out.reset(camera.width, camera.height);
  const RayGenerator rays(camera);
  const double half = 0.5 * std::max(style.widthPx, 0.5);
  const Projector pr(rays, half, std::max(0.0, style.simplifyPx), camera.width, camera.height);
  thread_local RasterBuffers buffers;
  RasterBuffers& b = buffers;  // the pool's threads use this thread's
  // Projected in chunks of lines on every thread, then joined in line order.
  const LineColouring colouring{style.colour, speedTop(lines, style)};
  const std::size_t chunk = 256, chunks = (lines.lineCount() + chunk - 1) / chunk;
  b.chunks.resize(chunks);
  b.points.resize(static_cast<std::size_t>(pool.threads()));
  const int ts = pool.tileSize(), tilesX = (camera.width + ts - 1) / ts, tilesY = (camera.height + ts - 1) / ts;
  const TileBins bins{ts, tilesY, static_cast<std::size_t>(tilesX * tilesY), pr.halfWidthPx, camera.width, camera.height};
  b.tileCounts.resize(chunks * bins.tiles);
  pool.run(static_cast<int>(chunks), [&](int c, int thread) {
    const std::size_t l0 = static_cast<std::size_t>(c) * chunk;
    std::vector<ScreenSegment>& mine = b.chunks[static_cast<std::size_t>(c)];
    projectLines(lines, l0, std::min(lines.lineCount(), l0 + chunk), pr, colouring, b.points[static_cast<std::size_t>(thread)], mine);
    bins.count(mine, &b.tileCounts[static_cast<std::size_t>(c) * bins.tiles]);
  });
  bins.layOut(b.tileCounts, chunks, b.binStart);
  b.binned.resize(b.binStart[bins.tiles]);
  pool.run(static_cast<int>(chunks), [&](int c, int) {
    bins.place(b.chunks[static_cast<std::size_t>(c)], &b.tileCounts[static_cast<std::size_t>(c) * bins.tiles], b.binned.data());
  });
  b.tiles.resize(static_cast<std::size_t>(pool.threads()));
  for (SegmentTile& t : b.tiles) t.setStyle(static_cast<float>(half), rays.parallel(), colouring);
  std::vector<std::uint64_t> written(static_cast<std::size_t>(pool.threads()), 0);
  pool.forEachTile(camera.width, camera.height, [&](const Tile& tile, int thread) {
    const std::size_t t = static_cast<std::size_t>((tile.x0 / ts) * tilesY + tile.y0 / ts);
    if (b.binStart[t] == b.binStart[t + 1]) return;  // no line here
    SegmentTile& draw = b.tiles[static_cast<std::size_t>(thread)];
    draw.begin(tile);
    std::uint64_t n = 0;  // counted here: the threads' counters share a cache line
    for (std::uint32_t k = b.binStart[t], end = b.binStart[t + 1]; k < end; ++k) {
      if (k + 8 < end) __builtin_prefetch(b.binned[k + 8]);  // the segments lie scattered in the chunks
      n += draw.draw(*b.binned[k], k);
    }
    draw.resolve(b.binned.data(), rays, out);
    written[static_cast<std::size_t>(thread)] += n;
  });
  LineStats st;
  for (const auto& c : b.chunks) st.segments += c.size();
  for (auto w : written) st.pixelsWritten += w;
  st.rasterMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return st;
}

}  // namespace tc
