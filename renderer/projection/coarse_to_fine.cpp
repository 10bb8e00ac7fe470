#include "renderer/projection/coarse_to_fine.h"

#include <algorithm>
#include <cmath>

namespace tc {

int coarseLines(int x, int y, int width, int height, std::size_t (&lines)[2][4]) {
  const int dirs[3][2] = {{1, 0}, {0, 1}, {1, 1}};
  // An even row: along it; an even column: down it; else both diagonals.
  const int first = (y & 1) == 0 ? 0 : (x & 1) == 0 ? 1 : 2;
  const int count = first == 2 ? 2 : 1;
  for (int l = 0; l < count; ++l) {
    const int dx = dirs[first][0] * (l == 1 ? -1 : 1), dy = dirs[first][1];
    for (int j = 0; j < 4; ++j) {
      const int step = 2 * j - 3, u = x + step * dx, v = y + step * dy;
      if (u < 0 || v < 0 || u >= width || v >= height) return 0;
      lines[l][j] = static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u);
    }
  }
  return count;
}

namespace {

struct Stretch {
  float tIn, tOut;
  std::int32_t point;
};

// The linear interpolation's error at a line's middle, from its four samples' second differences.
double midError(float a, float b, float c, float d) {
  return std::max(std::abs(a - 2.0 * b + c), std::abs(b - 2.0 * c + d)) / 8.0;
}

// One vessel's stretch between the lines' middle samples, if the lines say that interpolating
// it errs by under the limit (and the points agree); `get(l, j)` gives sample j of line l.
template <class Get>
bool interpolateStretch(int lines, const CoarseErrorLimit& limit, Get get, Stretch& out) {
  double tIn = 0, tOut = 0, worst = 0;
  std::int32_t pLo = get(0, 1).point, pHi = pLo;
  Stretch nearest = get(0, 1);
  for (int l = 0; l < lines; ++l) {
    const Stretch s0 = get(l, 0), s1 = get(l, 1), s2 = get(l, 2), s3 = get(l, 3);
    worst = std::max({worst, midError(s0.tIn, s1.tIn, s2.tIn, s3.tIn), midError(s0.tOut, s1.tOut, s2.tOut, s3.tOut)});
    tIn += s1.tIn + s2.tIn;
    tOut += s1.tOut + s2.tOut;
    for (const Stretch& s : {s1, s2}) {
      pLo = std::min(pLo, s.point), pHi = std::max(pHi, s.point);
      if (s.tIn < nearest.tIn || (s.tIn == nearest.tIn && s.point < nearest.point)) nearest = s;
    }
  }
  // (written so that a NaN fails)
  if (!(worst <= limit.at(nearest.tIn) && pHi - pLo <= kCoarsePointSpread)) return false;
  out = {static_cast<float>(tIn / (2 * lines)), static_cast<float>(tOut / (2 * lines)), nearest.point};
  return true;
}

}  // namespace

bool interpolateFromNeighbours(Footprint& f, std::size_t i, const std::size_t (&lines)[2][4], int n, const CoarseErrorLimit& limit,
                               int store, bool& covered) {
  // Each grid pixel's intervals, fetched once: they lie in the first pass's stores, which the
  // pixel's own (store `store`, the second pass's) cannot move.
  std::span<const RayInterval> iv[2][4];
  const std::int32_t v = f.vessel[lines[0][0]];
  const std::size_t count = f.intervals(lines[0][0]).size();
  for (int l = 0; l < n; ++l)
    for (int j = 0; j < 4; ++j) {
      iv[l][j] = f.intervals(lines[l][j]);
      if (f.vessel[lines[l][j]] != v || iv[l][j].size() != count) return false;
    }
  if (v < 0) return true;  // all uncovered, and so is the pixel (it was cleared)
  Stretch nearest;
  const auto getNearest = [&](int l, int j) { return Stretch{f.tIn[lines[l][j]], f.tOut[lines[l][j]], f.point[lines[l][j]]}; };
  if (!interpolateStretch(n, limit, getNearest, nearest)) return false;
  std::vector<RayInterval>& out = f.store(store);
  const std::size_t start = out.size();
  for (std::size_t k = 0; k < count; ++k) {
    const std::int32_t vk = iv[0][0][k].vessel;
    bool same = true;
    for (int l = 0; l < n; ++l)
      for (int j = 0; j < 4; ++j) same = same && iv[l][j][k].vessel == vk;
    const auto get = [&](int l, int j) { return Stretch{iv[l][j][k].tIn, iv[l][j][k].tOut, iv[l][j][k].point}; };
    Stretch s;
    if (!same || !interpolateStretch(n, limit, get, s)) {
      out.resize(start);
      return false;
    }
    out.push_back({s.tIn, s.tOut, vk, s.point});
  }
  f.setIntervalsOf(i, store, start, count);
  f.vessel[i] = v;
  f.point[i] = nearest.point;
  f.tIn[i] = nearest.tIn;
  f.tOut[i] = nearest.tOut;
  covered = true;
  return true;
}

// The blocks that a thick primitive's bound touches: only there is a pixel interpolated.
void TubeProjector::markThickBlocks(int width, int height) {
  blocksX_ = (width + kCoarseBlockPx - 1) / kCoarseBlockPx;
  thickBlocks_.assign(static_cast<std::size_t>(blocksX_) * static_cast<std::size_t>((height + kCoarseBlockPx - 1) / kCoarseBlockPx), 0);
  for (const ScreenPrimitive& p : prims_) {
    if (p.culled() || p.pxRadius < kCoarseThickRadiusPx) continue;
    for (int by = p.y0 / kCoarseBlockPx; by <= p.y1 / kCoarseBlockPx; ++by)
      std::fill_n(thickBlocks_.begin() + by * blocksX_ + p.x0 / kCoarseBlockPx, p.x1 / kCoarseBlockPx - p.x0 / kCoarseBlockPx + 1, 1);
  }
}

// A listed view of the tile's pixels for which keep(x, y) holds, in the scratch's lists.
template <class Keep>
TubeProjector::TileView TubeProjector::listPixels(const Tile& tile, Scratch& s, Keep keep) {
  const int tw = tile.x1 - tile.x0;
  s.listX.clear();
  s.before.resize(static_cast<std::size_t>(tile.y1 - tile.y0) * static_cast<std::size_t>(tw + 1));
  for (int y = tile.y0; y < tile.y1; ++y) {
    std::uint32_t* before = &s.before[static_cast<std::size_t>(y - tile.y0) * static_cast<std::size_t>(tw + 1)];
    for (int x = tile.x0; x < tile.x1; ++x) {
      before[x - tile.x0] = static_cast<std::uint32_t>(s.listX.size());
      if (keep(x, y)) s.listX.push_back(x);
    }
    before[tw] = static_cast<std::uint32_t>(s.listX.size());
  }
  TileView t = TileView::all(tile);
  t.listed = s.listX.size();
  s.listX.resize(s.listX.size() + 3, tile.x0);  // the four-pixel test's padding
  t.listX = s.listX.data();
  t.before = s.before.data();
  return t;
}

void TubeProjector::projectCoarseToFine(const RayGenerator& rays, int tilesX, TilePool& pool, Footprint& out) {
  const int ts = pool.tileSize(), threads = pool.threads();
  // Every interval is kept (project forces them on). The second pass writes its intervals to
  // stores of its own: it reads the first pass's.
  const bool intervals = true;
  out.beginIntervals(2 * threads);
  markThickBlocks(out.width, out.height);
  resolvedWhole_.assign(binStart_.size() - 1, 0);
  // First the grid's pixels in the thick blocks, and every pixel of the others.
  pool.forEachTile(out.width, out.height, [&](const Tile& tile, int thread) {
    const std::size_t bin = binOf(tile, ts, tilesX);
    if (clearIfEmpty(bin, tile, intervals, out)) return;
    Scratch& s = scratch_[static_cast<std::size_t>(thread)];
    s.thread = thread;
    int thick = 0, blocks = 0;
    for (int by = tile.y0 / kCoarseBlockPx; by <= (tile.y1 - 1) / kCoarseBlockPx; ++by)
      for (int bx = tile.x0 / kCoarseBlockPx; bx <= (tile.x1 - 1) / kCoarseBlockPx; ++bx, ++blocks) thick += thickBlocks_[by * blocksX_ + bx];
    resolvedWhole_[bin] = thick == 0;
    const TileView view = thick == 0 ? TileView::all(tile)
                        : thick == blocks ? TileView::coarse(tile)
                                          : listPixels(tile, s, [&](int x, int y) { return ((x | y) & 1) == 0 || !thickBlock(x, y); });
    resolveTile(view, binStart_[bin], binStart_[bin + 1], rays, intervals, s, out);
  });
  // Then the rest.
  pool.forEachTile(out.width, out.height, [&](const Tile& tile, int thread) {
    const std::size_t bin = binOf(tile, ts, tilesX);
    if (binStart_[bin] == binStart_[bin + 1] || resolvedWhole_[bin]) return;
    Scratch& s = scratch_[static_cast<std::size_t>(thread)];
    s.thread = threads + thread;
    refineTile(tile, binStart_[bin], binStart_[bin + 1], rays, intervals, s, out);
  });
}

// The pixels of a tile's thick blocks off the grid: interpolated where the grid's pixels agree,
// else tested against every primitive of the tile, as the fine projection would.
void TubeProjector::refineTile(const Tile& tile, std::uint32_t binBegin, std::uint32_t binEnd, const RayGenerator& rays,
                               bool intervals, Scratch& s, Footprint& out) {
  const TileView t = TileView::all(tile);
  // Per pixel: 1 within some primitive's bound (else it stays uncovered, as cleared), 2 within
  // a thin one's, which may fall between the grid's pixels: those are resolved exactly.
  s.need.assign(t.count(), 0);
  for (std::uint32_t b = binBegin; b < binEnd; ++b) {
    const ScreenPrimitive& p = prims_[binItems_[b]];
    const std::uint8_t mark = p.pxRadius >= kCoarseMinRadiusPx ? 1 : 2;
    const int x0 = std::max(p.x0, tile.x0), x1 = std::min(p.x1, tile.x1 - 1);
    if (x0 > x1) continue;
    for (int y = std::max(p.y0, tile.y0); y <= std::min(p.y1, tile.y1 - 1); ++y) {
      std::uint8_t* row = &s.need[t.pixel(x0, y)];
      for (int x = 0; x <= x1 - x0; ++x) row[x] = std::max(row[x], mark);
    }
  }
  const CoarseErrorLimit limit(rays);
  bool covered = false;
  const TileView listed = listPixels(tile, s, [&](int x, int y) {
    const std::uint8_t mark = s.need[t.pixel(x, y)];
    if (mark == 0 || ((x | y) & 1) == 0 || !thickBlock(x, y)) return false;  // uncovered, or resolved
    if (mark == 2) return true;
    std::size_t lines[2][4];
    const int n = coarseLines(x, y, out.width, out.height, lines);
    return n == 0 || !interpolateFromNeighbours(out, out.index(x, y), lines, n, limit, s.thread, covered);
  });
  if (covered) out.uncoveredTiles.set(tile, false);
  if (listed.listed == 0) return;
  setUpRays(listed, rays, s);
  testTilePrimitives(listed, binBegin, binEnd, s);
  writeTile(listed, intervals, false, s, out);
  if (!s.hits.empty()) out.uncoveredTiles.set(tile, false);
}

}  // namespace tc
