#include "renderer/projection/footprint.h"

#include "renderer/projection/piece_merge_x4.h"
#include "renderer/projection/round_cone_x4.h"
#include "renderer/projection/tube_simplify.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tc {

void Footprint::resize(int w, int h) {
  width = w;
  height = h;
  const auto n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  tIn.assign(n, std::numeric_limits<float>::quiet_NaN());
  tOut.assign(n, std::numeric_limits<float>::quiet_NaN());
  vessel.assign(n, -1);
  point.assign(n, -1);
  uncoveredTiles.forget();
  if (intervalsOn_) setIntervals(true);
}

void Footprint::setIntervals(bool on) {
  intervalsOn_ = on;
  const auto n = on ? static_cast<std::size_t>(width) * static_cast<std::size_t>(height) : 0;
  if (!on) {
    std::vector<std::uint32_t>().swap(intervalFirst_);
    std::vector<std::uint8_t>().swap(intervalCount_);
    std::vector<std::uint16_t>().swap(intervalStore_);
    std::vector<std::vector<RayInterval>>().swap(stores_);
    return;
  }
  intervalFirst_.assign(n, 0);
  intervalCount_.assign(n, 0);
  intervalStore_.assign(n, 0);
}

void Footprint::beginIntervals(int threads) {
  if (threads > kMaxStores) throw std::invalid_argument("Footprint: at most 65536 stores hold the intervals");
  stores_.resize(static_cast<std::size_t>(threads));
  for (auto& s : stores_) s.clear();
}

const RayInterval* intervalHolding(std::span<const RayInterval> iv, double t) {
  for (const RayInterval& r : iv)
    if (r.tIn <= t && t <= r.tOut) return &r;
  return nullptr;
}

std::uint64_t Footprint::coveredCount() const {
  return static_cast<std::uint64_t>(std::count_if(vessel.begin(), vessel.end(), [](std::int32_t v) { return v >= 0; }));
}

TubeSolids buildTubeSolids(const VesselTree& tree, std::span<const std::uint8_t> visible, const TubeSettings& o) {
  TubeSolids s;
  std::vector<double> radii;
  const auto radius = [&](const TubePoint& p) { return std::max(0.0, o.margin * p.radiusMm + o.extraMarginMm); };
  for (int v = 0; v < static_cast<int>(tree.vesselCount()); ++v) {
    if (!visible.empty() && !visible[static_cast<std::size_t>(v)]) continue;
    const auto pts = tree.pointsOf(v);
    radii.resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) radii[i] = radius(pts[i]);
    const auto add = [&](std::size_t i, std::size_t j) {
      s.cones.push_back(RoundCone::make(pts[i].positionMm, radii[i], pts[j].positionMm, radii[j]));
      s.vessel.push_back(v);
      s.point0.push_back(static_cast<std::int32_t>(i));
      s.point1.push_back(static_cast<std::int32_t>(j));
    };
    if (pts.size() == 1) add(0, 0);
    const std::vector<std::size_t> kept = simplifiedPoints(pts, radii, o.simplifyTolerance);
    for (std::size_t k = 0; k + 1 < kept.size(); ++k) add(kept[k], kept[k + 1]);
  }
  return s;
}

namespace {
constexpr std::uint32_t kNoPrimitive = ~std::uint32_t{0};
// Set bits of a four-lane mask (without the popcnt instruction, a library call).
constexpr std::uint8_t kLaneCount[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};

// Lexicographic (tIn, point): the hit that starts a vessel's interval (and names its point).
bool startsBefore(const PixelHit& a, const PixelHit& b) {
  if (a.tIn != b.tIn) return a.tIn < b.tIn;
  return a.point < b.point;
}
}  // namespace

bool resolvePixel(std::span<VesselHit> hits, std::int32_t& vessel, PixelHit& result) {
  bool found = false;
  for (std::size_t i = 0; i < hits.size();) {
    const std::int32_t v = hits[i].vessel;
    std::size_t j = i + 1;
    while (j < hits.size() && hits[j].vessel == v) ++j;
    // This vessel's hits are [i, j). Start from its first entry, then grow the interval by
    // every hit that overlaps it until nothing changes (the connected set of intervals).
    PixelHit merged = hits[i].hit;
    for (std::size_t k = i + 1; k < j; ++k)
      if (startsBefore(hits[k].hit, merged)) merged = hits[k].hit;
    for (bool grew = true; grew;) {
      grew = false;
      for (std::size_t k = i; k < j; ++k)
        if (hits[k].hit.tIn <= merged.tOut && hits[k].hit.tOut > merged.tOut) {
          merged.tOut = hits[k].hit.tOut;
          grew = true;
        }
    }
    if (!found || merged.tIn < result.tIn || (merged.tIn == result.tIn && v < vessel)) {
      found = true;
      vessel = v;
      result = merged;
    }
    i = j;
  }
  return found;
}

std::size_t resolveIntervals(std::span<VesselHit> hits, std::vector<RayInterval>& out, std::uint64_t& dropped) {
  std::sort(hits.begin(), hits.end(), [](const VesselHit& a, const VesselHit& b) {
    if (a.vessel != b.vessel) return a.vessel < b.vessel;
    return startsBefore(a.hit, b.hit);
  });
  const std::size_t first = out.size();
  for (std::size_t i = 0; i < hits.size();) {
    // Within a vessel, by entry: a hit that starts before the current interval ends joins it.
    RayInterval cur{static_cast<float>(hits[i].hit.tIn), static_cast<float>(hits[i].hit.tOut), hits[i].vessel, hits[i].hit.point};
    double curOut = hits[i].hit.tOut;
    std::size_t j = i + 1;
    for (; j < hits.size() && hits[j].vessel == hits[i].vessel; ++j) {
      if (hits[j].hit.tIn <= curOut) {
        curOut = std::max(curOut, hits[j].hit.tOut);
        continue;
      }
      cur.tOut = static_cast<float>(curOut);
      out.push_back(cur);
      cur = {static_cast<float>(hits[j].hit.tIn), 0.0f, hits[j].vessel, hits[j].hit.point};
      curOut = hits[j].hit.tOut;
    }
    cur.tOut = static_cast<float>(curOut);
    out.push_back(cur);
    i = j;
  }
  const auto begin = out.begin() + static_cast<std::ptrdiff_t>(first);
  std::sort(begin, out.end(), [](const RayInterval& a, const RayInterval& b) {
    if (a.tIn != b.tIn) return a.tIn < b.tIn;
    return a.vessel < b.vessel;
  });
  const std::size_t n = out.size() - first;
  if (n > static_cast<std::size_t>(Footprint::kMaxIntervals)) {
    dropped += n - Footprint::kMaxIntervals;
    out.resize(first + Footprint::kMaxIntervals);
    return Footprint::kMaxIntervals;
  }
  return n;
}

ProjectStats TubeProjector::project(const VesselTree& tree, std::span<const std::uint8_t> visible, const Camera& camera,
                                    const TubeSettings& tubes, bool wantIntervals, TilePool& pool, Footprint& out) {
  const auto start = std::chrono::steady_clock::now();
  ProjectStats stats;
  // Coarse to fine decides from every interval, with or without the caller's asking, so that
  // the nearest interval of a pixel is the same whether or not the others are kept.
  const bool intervals = wantIntervals || tubes.coarseToFine;
  const int W = camera.width, H = camera.height;
  if (out.width != W || out.height != H) out.resize(W, H);
  if (out.hasIntervals() != intervals) out.setIntervals(intervals);
  if (intervals) out.beginIntervals(pool.threads());
  const RayGenerator rays(camera);
  updateSolids(tree, visible, tubes);
  projectPrimitives(rays, pool);
  const int ts = pool.tileSize();
  const int tilesX = (W + ts - 1) / ts, tilesY = (H + ts - 1) / ts;
  stats.primitives = binPrimitives(tilesX, tilesY, ts);
  out.uncoveredTiles.begin(W, H, ts);

  scratch_.resize(static_cast<std::size_t>(pool.threads()));
  for (std::size_t t = 0; t < scratch_.size(); ++t) {
    Scratch& s = scratch_[t];
    s.tests = s.hitCount = s.dropped = 0;
    s.thread = static_cast<int>(t);
  }
  if (tubes.coarseToFine) {
    projectCoarseToFine(rays, tilesX, pool, out);
  } else {
    pool.forEachTile(W, H, [&](const Tile& tile, int thread) {
      const std::size_t bin = binOf(tile, ts, tilesX);
      if (clearIfEmpty(bin, tile, intervals, out)) return;
      resolveTile(TileView::all(tile), binStart_[bin], binStart_[bin + 1], rays, intervals, scratch_[static_cast<std::size_t>(thread)], out);
    });
  }
  for (const Scratch& s : scratch_) {
    stats.pixelTests += s.tests;
    stats.pixelHits += s.hitCount;
    stats.intervalsDropped += s.dropped;
  }
  stats.covered = out.coveredCount();
  stats.projectMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

// The solids change only with the tree, the visibility or the margins, not with the camera.
void TubeProjector::updateSolids(const VesselTree& tree, std::span<const std::uint8_t> visible, const TubeSettings& tubes) {
  const bool same = solidsRevision_ == tree.revision() && solidsTubes_.margin == tubes.margin &&
                    solidsTubes_.extraMarginMm == tubes.extraMarginMm && solidsTubes_.simplifyTolerance == tubes.simplifyTolerance &&
                    std::equal(visible.begin(), visible.end(), solidsVisible_.begin(), solidsVisible_.end());
  if (same) return;
  solids_ = buildTubeSolids(tree, visible, tubes);
  solidsRevision_ = tree.revision();
  solidsTubes_ = tubes;
  solidsVisible_.assign(visible.begin(), visible.end());
}

// This frame's screen primitives, in parallel chunks.
void TubeProjector::projectPrimitives(const RayGenerator& rays, TilePool& pool) {
  const std::size_t n = solids_.cones.size();
  prims_.resize(n);
  constexpr std::size_t kChunk = 1024;
  pool.run(static_cast<int>((n + kChunk - 1) / kChunk), [&](int chunk, int) {
    for (std::size_t i = static_cast<std::size_t>(chunk) * kChunk; i < std::min(n, (static_cast<std::size_t>(chunk) + 1) * kChunk); ++i) {
      ScreenPrimitive& p = prims_[i];
      p = projectPrimitive(solids_.cones[i], rays);
      p.vessel = solids_.vessel[i];
      p.point0 = solids_.point0[i];
      p.point1 = solids_.point1[i];
    }
  });
}

// Bins the primitives to tiles (CSR: count, prefix sum, fill), in primitive order; culled ones
// are left out. Returns how many were binned.
std::uint64_t TubeProjector::binPrimitives(int tilesX, int tilesY, int ts) {
  std::uint64_t binned = 0;
  binStart_.assign(static_cast<std::size_t>(tilesX) * tilesY + 1, 0);
  for (const ScreenPrimitive& p : prims_) {
    if (p.culled()) continue;
    ++binned;
    for (int ty = p.y0 / ts; ty <= p.y1 / ts; ++ty)
      for (int tx = p.x0 / ts; tx <= p.x1 / ts; ++tx) ++binStart_[static_cast<std::size_t>(ty) * tilesX + tx + 1];
  }
  for (std::size_t i = 1; i < binStart_.size(); ++i) binStart_[i] += binStart_[i - 1];
  binItems_.resize(binStart_.back());
  binFill_.assign(binStart_.begin(), binStart_.end() - 1);
  for (std::uint32_t i = 0; i < prims_.size(); ++i) {
    const ScreenPrimitive& p = prims_[i];
    if (p.culled()) continue;
    for (int ty = p.y0 / ts; ty <= p.y1 / ts; ++ty)
      for (int tx = p.x0 / ts; tx <= p.x1 / ts; ++tx) binItems_[binFill_[static_cast<std::size_t>(ty) * tilesX + tx]++] = i;
  }
  return binned;
}

void TubeProjector::clearTile(const Tile& tile, bool intervals, Footprint& out) {
  const int tw = tile.x1 - tile.x0;
  for (int y = tile.y0; y < tile.y1; ++y) {
    const auto i = static_cast<std::ptrdiff_t>(out.index(tile.x0, y));
    std::fill_n(out.vessel.begin() + i, tw, -1);
    std::fill_n(out.point.begin() + i, tw, -1);
    std::fill_n(out.tIn.begin() + i, tw, std::numeric_limits<float>::quiet_NaN());
    std::fill_n(out.tOut.begin() + i, tw, std::numeric_limits<float>::quiet_NaN());
    if (intervals)
      for (int k = 0; k < tw; ++k) out.clearIntervalsOf(static_cast<std::size_t>(i + k));
  }
}

bool TubeProjector::clearIfEmpty(std::size_t bin, const Tile& tile, bool intervals, Footprint& out) const {
  if (binStart_[bin] != binStart_[bin + 1]) return false;
  if (!out.uncoveredTiles.clean(tile)) clearTile(tile, intervals, out);
  out.uncoveredTiles.set(tile, true);
  return true;
}

TubeProjector::TileView TubeProjector::TileView::coarse(const Tile& t) {
  const int x0 = t.x0 + (t.x0 & 1), y0 = t.y0 + (t.y0 & 1);
  return {t, x0, y0, std::max(0, (t.x1 - x0 + 1) / 2), std::max(0, (t.y1 - y0 + 1) / 2), 1};
}

// The per-pixel arrays for `count` pixels, padded by three lanes for the four-ray test and the
// four-pixel merge at a row's end; no pixel has a ray or an open piece yet.
void TubeProjector::resetPixels(std::size_t count, Scratch& s) {
  s.rays.resize(count);
  s.tNear.assign(count + 3, 0.0);
  for (std::vector<double>* d : {&s.dx, &s.dy, &s.dz}) d->assign(count + 3, 0.0);
  for (std::size_t k = count; k < count + 3; ++k) s.dz[k] = 1.0;
  s.hits.clear();
  s.pixelOf.clear();
  s.entryPrim.clear();
  s.openIn.assign(count + 3, 0.0);
  s.openOut.assign(count + 3, 0.0);
  s.openPoint.assign(count + 3, -1);
  s.openEntry.assign(count + 3, kNoPrimitive);
  s.openVessel.assign(count + 3, -1);
}

// The rays of the view's pixels, once per tile; their directions also as three arrays, for the
// four-ray test.
void TubeProjector::setUpRays(const TileView& t, const RayGenerator& rays, Scratch& s) {
  resetPixels(t.count(), s);
  t.forEachPixel([&](int x, int y, std::size_t k) {
    s.rays[k] = rays.ray(x, y);
    s.tNear[k] = rays.nearT(s.rays[k]);
    s.dx[k] = s.rays[k].direction.x;
    s.dy[k] = s.rays[k].direction.y;
    s.dz[k] = s.rays[k].direction.z;
  });
}

void TubeProjector::resolveTile(const TileView& t, std::uint32_t binBegin, std::uint32_t binEnd, const RayGenerator& rays,
                                bool intervals, Scratch& s, Footprint& out) {
  setUpRays(t, rays, s);
  testTilePrimitives(t, binBegin, binEnd, s);
  writeTile(t, intervals, true, s, out);
  out.uncoveredTiles.set(t.tile, s.hits.empty());
}

// Every primitive of the tile's bin on the view's pixels, then the pieces closed and named.
void TubeProjector::testTilePrimitives(const TileView& t, std::uint32_t binBegin, std::uint32_t binEnd, Scratch& s) {
  std::uint64_t tests = 0, met = 0;  // counted locally: the scratch of another thread may share a cache line
  const bool wide = haveWideConeTest();
  for (std::uint32_t b = binBegin; b < binEnd; ++b) {
    if (t.isListed()) testListed(t, binItems_[b], wide, s, tests, met);
    else testPrimitive(t, binItems_[b], wide, s, tests, met);
  }
  for (std::size_t k = 0; k < s.rays.size(); ++k) closePiece(s, k);
  for (std::size_t li = 0; li < s.hits.size(); ++li) nameEntryPoint(s, li, s.pixelOf[li]);
  s.tests += tests;
  s.hitCount += met;
}

// Four pixels of the view, k0 to k0 + 3, at xs in row y, against one primitive; the same answers
// as testPixelInterval, lane by lane. Hits that merge into their pixel's open piece are merged
// four at once; the rest one by one.
[[gnu::always_inline]] inline void TubeProjector::testFour(const ScreenPrimitive& p, std::uint32_t primIndex, std::size_t k0, unsigned lanes, const int (&xs)[4], int y,
                             Scratch& s, std::uint64_t& met) {
  double t0[4], t1[4];
  const unsigned metMask = intersect4(*p.cone, p.fromEye, &s.dx[k0], &s.dy[k0], &s.dz[k0], t0, t1);
  const OpenPieces4 open{&s.openIn[k0], &s.openOut[k0], &s.openVessel[k0], &s.openPoint[k0], &s.openEntry[k0]};
  const MergeResult4 merged = mergeSolidHits4(t0, t1, metMask, &s.tNear[k0], lanes, p.vessel, primIndex, open);
  met += static_cast<std::uint64_t>(kLaneCount[merged.solid]);
  for (unsigned rest = (p.mayBeThin ? lanes : merged.solid) & ~merged.merged; rest; rest &= rest - 1) {
    const int j = __builtin_ctz(rest);
    const std::size_t k = k0 + static_cast<std::size_t>(j);
    PixelHit h;
    if (merged.solid >> j & 1u) {
      h.tIn = std::max(t0[j], s.tNear[k]);
      h.tOut = t1[j];
      h.point = -1;
      addHit(p, primIndex, k, h, true, s);
    } else if (thinRuleHit(p, s.rays[k], s.tNear[k], xs[j], y, h)) {
      ++met;
      addHit(p, primIndex, k, h, false, s);
    }
  }
}

// Tests one primitive on every pixel of a dense view within its bound, a row at a time.
void TubeProjector::testPrimitive(const TileView& t, std::uint32_t primIndex, bool wide, Scratch& s, std::uint64_t& tests,
                                  std::uint64_t& met) {
  const ScreenPrimitive& p = prims_[primIndex];
  const Tile& tile = t.tile;
  const int step = t.step();
  const int x0 = t.alignX(std::max(p.x0, tile.x0)), x1 = std::min(p.x1, tile.x1 - 1);
  const int y0 = t.alignY(std::max(p.y0, tile.y0)), y1 = std::min(p.y1, tile.y1 - 1);
  if (x0 > x1 || y0 > y1) return;
  const int columns = ((x1 - x0) >> t.shift) + 1;
  tests += static_cast<std::uint64_t>(columns) * static_cast<std::uint64_t>(((y1 - y0) >> t.shift) + 1);
  // The four-ray test costs about three scalar ones: worth it from three pixels a row.
  if (wide && p.perspective && !p.cone->sphereOnly && columns >= 3) {
    for (int y = y0; y <= y1; y += step)
      for (int x = x0; x <= x1; x += 4 * step) {
        const unsigned lanes = (1u << std::min(4, ((x1 - x) >> t.shift) + 1)) - 1u;
        const int xs[4] = {x, x + step, x + 2 * step, x + 3 * step};
        testFour(p, primIndex, t.pixel(x, y), lanes, xs, y, s, met);
      }
    return;
  }
  for (int y = y0; y <= y1; y += step)
    for (int x = x0; x <= x1; x += step) {
      const std::size_t k = t.pixel(x, y);
      PixelHit h;
      bool solid;
      if (!testPixelInterval(p, s.rays[k], s.tNear[k], x, y, p.mayBeThin, h, solid)) continue;
      ++met;
      addHit(p, primIndex, k, h, solid, s);
    }
}

// The same on a listed view: each row's listed pixels within the bound, four at a time.
void TubeProjector::testListed(const TileView& t, std::uint32_t primIndex, bool wide, Scratch& s, std::uint64_t& tests,
                               std::uint64_t& met) {
  const ScreenPrimitive& p = prims_[primIndex];
  const Tile& tile = t.tile;
  const int x0 = std::max(p.x0, tile.x0), x1 = std::min(p.x1, tile.x1 - 1);
  if (x0 > x1) return;
  const bool wideOk = wide && p.perspective && !p.cone->sphereOnly;
  for (int y = std::max(p.y0, tile.y0); y <= std::min(p.y1, tile.y1 - 1); ++y) {
    const std::size_t kb = t.listedBefore(x0, y), ke = t.listedBefore(x1 + 1, y);
    tests += ke - kb;
    if (wideOk && ke - kb >= 3) {
      for (std::size_t k0 = kb; k0 < ke; k0 += 4) {
        const unsigned lanes = (1u << std::min<std::size_t>(4, ke - k0)) - 1u;
        const int xs[4] = {t.listX[k0], t.listX[k0 + 1], t.listX[k0 + 2], t.listX[k0 + 3]};  // (padded)
        testFour(p, primIndex, k0, lanes, xs, y, s, met);
      }
      continue;
    }
    for (std::size_t k = kb; k < ke; ++k) {
      PixelHit h;
      bool solid;
      if (!testPixelInterval(p, s.rays[k], s.tNear[k], t.listX[k], y, p.mayBeThin, h, solid)) continue;
      ++met;
      addHit(p, primIndex, k, h, solid, s);
    }
  }
}

// Consecutive cones of a vessel overlap along most rays: a hit merges into the pixel's open piece
// when it is the same vessel and overlaps (the union, and so the resolved interval, is
// unchanged), which keeps about one piece per vessel and pixel. A piece names its point only at
// the end (one division per piece, not per hit), except on a tie of entries, where the smaller
// point wins.
void TubeProjector::addHit(const ScreenPrimitive& p, std::uint32_t primIndex, std::size_t k, PixelHit h, bool solid, Scratch& s) {
  const std::uint32_t entry = solid ? primIndex : kNoPrimitive;  // whose entry names the point, if still unnamed
  if (s.openVessel[k] == p.vessel && h.tIn <= s.openOut[k] && h.tOut >= s.openIn[k]) {
    if (h.tIn == s.openIn[k]) [[unlikely]] {
      nameOpenPoint(s, k);
      if (solid) h.point = entryPoint(p, s.rays[k], h.tIn);
      if (h.point < s.openPoint[k]) s.openPoint[k] = h.point;
    }
    // Which of the two entries is nearer is a coin toss along a tube: selects, not a branch
    // the CPU would mispredict half the time.
    const bool earlier = h.tIn < s.openIn[k];
    s.openIn[k] = earlier ? h.tIn : s.openIn[k];
    s.openPoint[k] = earlier ? h.point : s.openPoint[k];
    s.openEntry[k] = earlier ? entry : s.openEntry[k];
    s.openOut[k] = std::max(s.openOut[k], h.tOut);
    return;
  }
  closePiece(s, k);
  s.openIn[k] = h.tIn;
  s.openOut[k] = h.tOut;
  s.openVessel[k] = p.vessel;
  s.openPoint[k] = h.point;
  s.openEntry[k] = entry;
}

void TubeProjector::nameOpenPoint(Scratch& s, std::size_t k) const {
  std::uint32_t& prim = s.openEntry[k];
  if (prim == kNoPrimitive) return;
  s.openPoint[k] = entryPoint(prims_[prim], s.rays[k], s.openIn[k]);
  prim = kNoPrimitive;
}

// Moves pixel k's open piece (if any) to the closed ones.
void TubeProjector::closePiece(Scratch& s, std::size_t k) {
  if (s.openVessel[k] < 0) return;
  s.hits.push_back({s.openVessel[k], {s.openIn[k], s.openOut[k], s.openPoint[k]}});
  s.pixelOf.push_back(static_cast<std::uint32_t>(k));
  s.entryPrim.push_back(s.openEntry[k]);
  s.openVessel[k] = -1;
}

// Names a piece's point from the primitive whose entry starts it (once).
void TubeProjector::nameEntryPoint(Scratch& s, std::size_t piece, std::size_t pixel) const {
  std::uint32_t& prim = s.entryPrim[piece];
  if (prim == kNoPrimitive) return;
  PixelHit& m = s.hits[piece].hit;
  m.point = entryPoint(prims_[prim], s.rays[pixel], m.tIn);
  prim = kNoPrimitive;
}

// Groups the tile's hits by pixel (counting sort), then resolves each pixel into the footprint.
// With clearFirst the tile is cleared whole (most of its pixels have no hit) before the pixels
// with hits are written; without, only those are written.
void TubeProjector::writeTile(const TileView& t, bool intervals, bool clearFirst, Scratch& s, Footprint& out) {
  const std::size_t tilePixels = s.rays.size();
  s.start.assign(tilePixels + 1, 0);
  for (std::uint32_t k : s.pixelOf) ++s.start[k + 1];
  for (std::size_t k = 1; k <= tilePixels; ++k) s.start[k] += s.start[k - 1];
  s.order.assign(s.start.begin(), s.start.end() - 1);
  std::vector<VesselHit>& sorted = s.grouped;
  sorted.resize(s.hits.size());
  for (std::size_t h = 0; h < s.hits.size(); ++h) sorted[s.order[s.pixelOf[h]]++] = s.hits[h];
  if (clearFirst) clearTile(t.tile, intervals, out);
  t.forEachPixel([&](int x, int y, std::size_t k) {
    if (s.start[k + 1] == s.start[k]) return;
    const std::span<VesselHit> pixelHits(sorted.data() + s.start[k], s.start[k + 1] - s.start[k]);
    writePixel(pixelHits, out.index(x, y), intervals, s.thread, out, s.dropped);
  });
}

void writePixel(std::span<VesselHit> hits, std::size_t i, bool intervals, int thread, Footprint& out, std::uint64_t& dropped) {
  if (hits.empty()) {
    if (intervals) out.clearIntervalsOf(i);
    out.vessel[i] = -1;
    out.point[i] = -1;
    out.tIn[i] = out.tOut[i] = std::numeric_limits<float>::quiet_NaN();
    return;
  }
  if (intervals) {
    std::vector<RayInterval>& store = out.store(thread);
    const std::size_t first = store.size();
    out.setIntervalsOf(i, thread, first, resolveIntervals(hits, store, dropped));  // leaves each vessel's hits together
  }
  std::int32_t v;
  PixelHit r;
  resolvePixel(hits, v, r);
  out.vessel[i] = v;
  out.point[i] = r.point;
  out.tIn[i] = static_cast<float>(r.tIn);
  out.tOut[i] = static_cast<float>(r.tOut);
}

}  // namespace tc
