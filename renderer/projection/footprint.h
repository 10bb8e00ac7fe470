#pragma once
// The projection pass, the paper's modified z-buffer: per pixel, the nearest visible vessel
// whose solid the pixel's ray meets, the interval [tIn, tOut] of that vessel along the ray
// (its overlapping primitives merged), and the point nearest the entry.
//
// Resolution per pixel, from all hits (vessel, tIn, tOut, point) of the pixel:
//  - per vessel, start from its nearest entry and merge the hits that overlap, in entry order,
//    into one interval (a vessel that curves back into the ray later is not merged);
//  - the vessel with the nearest entry wins; on a tie, the smaller vessel index. The point is
//    that of the hit that starts the interval (on a tie, the smaller point index).
// The result depends only on a pixel's hits, so it is the same for any tiling and thread count.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "renderer/camera.h"
#include "renderer/clean_tiles.h"
#include "model/vessel_tree.h"
#include "renderer/projection/screen_primitive.h"
#include "renderer/tile_pool.h"

namespace tc {

// One vessel's stretch of a pixel's ray: where the ray is inside that vessel's solid (its
// overlapping hits merged), and the vessel's point nearest the entry.
struct RayInterval {
  float tIn, tOut;  // mm along the ray from the eye
  std::int32_t vessel, point;
};

struct Footprint {
  int width = 0, height = 0;
  std::vector<float> tIn, tOut;      // mm along the ray from the eye; NaN where not covered
  std::vector<std::int32_t> vessel;  // vessel index, -1 where not covered
  std::vector<std::int32_t> point;   // point index within that vessel, -1 where not covered
  // The tiles the last projection left uncovered (TubeProjector clears only the others, and the
  // casts skip tiles uncovered in both frames). resize forgets it.
  CleanTiles uncoveredTiles;

  // With intervals on (FootprintOptions::intervals): every vessel's intervals along each ray (a
  // vessel the ray meets twice has two), by entry (on a tie, the smaller vessel index), at most
  // kMaxIntervals per pixel (further ones are dropped and counted). The first is the nearest
  // interval above. MIP through every vessel and the compositing modes cast through them. They
  // are kept per thread of the pass that resolved them, so a frame's tiles write without sharing
  // and memory follows the covered pixels, not the window.
  static constexpr int kMaxIntervals = 32;
  static constexpr int kMaxStores = 65536;
  bool hasIntervals() const { return intervalsOn_; }
  void setIntervals(bool on);
  std::span<const RayInterval> intervals(std::size_t i) const {
    if (intervalCount_[i] == 0) return {};
    return {stores_[intervalStore_[i]].data() + intervalFirst_[i], intervalCount_[i]};
  }
  // Filling: beginIntervals once per frame, then per pixel its intervals from one thread's store.
  void beginIntervals(int threads);
  std::vector<RayInterval>& store(int thread) { return stores_[static_cast<std::size_t>(thread)]; }
  void setIntervalsOf(std::size_t i, int thread, std::size_t first, std::size_t count) {
    intervalStore_[i] = static_cast<std::uint16_t>(thread);
    intervalFirst_[i] = static_cast<std::uint32_t>(first);
    intervalCount_[i] = static_cast<std::uint8_t>(count);
  }
  void clearIntervalsOf(std::size_t i) { intervalCount_[i] = 0; }

  void resize(int w, int h);
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); }
  std::uint64_t coveredCount() const;

 private:
  bool intervalsOn_ = false;
  std::vector<std::uint32_t> intervalFirst_;
  std::vector<std::uint8_t> intervalCount_;
  std::vector<std::uint16_t> intervalStore_;
  std::vector<std::vector<RayInterval>> stores_;
};

// Calls f(a, b) for each stretch of the union of a pixel's intervals (where the ray is inside any
// of the vessels), nearest first, until f returns false; returns false if it was stopped.
template <class F>
bool forEachUnionStretch(std::span<const RayInterval> iv, F&& f) {
  if (iv.empty()) return true;
  double a = iv[0].tIn, b = iv[0].tOut;
  for (std::size_t k = 1; k < iv.size(); ++k) {
    if (iv[k].tIn <= b) {
      b = std::max<double>(b, iv[k].tOut);
      continue;
    }
    if (!f(a, b)) return false;
    a = iv[k].tIn;
    b = iv[k].tOut;
  }
  return f(a, b);
}

// The first (nearest) interval that holds depth t, else nullptr: whose vessel a sample belongs to.
const RayInterval* intervalHolding(std::span<const RayInterval> iv, double t);

// How the vessels' solids are made from the tree: the projection's part of the view settings.
struct TubeSettings {
  double margin = 1.0;         // radius multiplier (the paper's fuzzy margins: 1.0, 2.0, 2.5)
  double extraMarginMm = 0.0;  // added to every radius after the multiplier
  // Projection only: drop centreline points whose sphere lies within this fraction of its
  // radius of the simplified tube (tube_simplify.h); 0 projects the exact definition.
  double simplifyTolerance = 0.0;
  // Projection only: resolve the pixels of even x and y exactly, and each pixel between them
  // from those about it where they agree (coarse_to_fine.h); false resolves every pixel. The
  // footprint then always keeps every interval (the rule looks at them all).
  bool coarseToFine = false;
};

// Coarse to fine's blocks (coarse_to_fine.h): pixels square, fixed by the frame.
inline constexpr int kCoarseBlockPx = 16;

struct ProjectStats {
  std::uint64_t primitives = 0;    // round cones in front of the eye and in view
  std::uint64_t pixelTests = 0;    // pixel x primitive tests
  std::uint64_t pixelHits = 0;     // tests that met the primitive
  std::uint64_t covered = 0;       // pixels with a footprint
  std::uint64_t intervalsDropped = 0;  // beyond Footprint::kMaxIntervals (with intervals only)
  double projectMs = 0.0;
};

// The solids of the visible vessels: one round cone per pair of consecutive (kept) points (a
// sphere for a vessel of one point), radius margin * r + extraMm.
struct TubeSolids {
  std::vector<RoundCone> cones;
  std::vector<std::int32_t> vessel, point0, point1;  // per cone: vessel index, indices of its end points
};
TubeSolids buildTubeSolids(const VesselTree& tree, std::span<const std::uint8_t> visible, const TubeSettings& tubes);

// Resolves the hits of one pixel into its footprint, by the rule above; false if there is
// none. Each vessel's hits must be contiguous (primitives come in vessel order); their order
// within a vessel does not matter.
struct VesselHit {
  std::int32_t vessel;
  PixelHit hit;
};
bool resolvePixel(std::span<VesselHit> hits, std::int32_t& vessel, PixelHit& result);
// Every vessel's intervals of a pixel's hits (per vessel, its hits merged where they overlap),
// by entry (on a tie, the smaller vessel index), appended to `out`: at most
// Footprint::kMaxIntervals, the ones that did not fit added to `dropped`. The first is
// resolvePixel's answer. Returns how many were appended; reorders `hits`.
std::size_t resolveIntervals(std::span<VesselHit> hits, std::vector<RayInterval>& out, std::uint64_t& dropped);

// Writes pixel i of `out` from its hits: the nearest vessel's interval and point (resolvePixel)
// and, with intervals, every vessel's intervals into `thread`'s store (dropped ones counted).
// The fast projection and the brute-force reference share it. Reorders `hits`.
void writePixel(std::span<VesselHit> hits, std::size_t i, bool intervals, int thread, Footprint& out, std::uint64_t& dropped);

// Holds its buffers between frames, so that a frame allocates nothing once sizes settle.
// A frame: the solids (kept while the tree, visibility and margins stay), their screen
// primitives, the primitives binned to the pool's tiles, then each tile resolved on its own.
class TubeProjector {
 public:
  // `visible` is one flag per vessel index (empty: all visible). `intervals` also fills the
  // footprint's interval lists (MIP through every vessel and the compositing modes need them).
  ProjectStats project(const VesselTree& tree, std::span<const std::uint8_t> visible, const Camera& camera,
                       const TubeSettings& tubes, bool intervals, TilePool& pool, Footprint& out);

 private:
  // One thread's buffers for the tile in work.
  struct alignas(64) Scratch {
    std::vector<Ray> rays;
    std::vector<double> tNear;
    std::vector<double> dx, dy, dz;  // the rays' directions by component, padded (round_cone_x4.h)
    // Closed pieces (a pixel's hits of one vessel merged where they overlap), in order of opening.
    std::vector<VesselHit> hits, grouped;
    std::vector<std::uint32_t> pixelOf;    // per piece, its pixel within the tile
    std::vector<std::uint32_t> entryPrim;  // per piece, the primitive that names its point (none: named)
    std::vector<std::uint32_t> order, start;
    // Per tile pixel, its open piece: the latest, into which the next hits of its vessel merge
    // while they overlap. Kept by pixel rather than in hits, so that a merge touches memory next
    // to its neighbours'. Vessel -1: none.
    std::vector<double> openIn, openOut;
    std::vector<std::int32_t> openVessel, openPoint;
    std::vector<std::uint32_t> openEntry;
    // Coarse to fine: per tile pixel, whether its exact test is still to be made; those pixels as
    // a listed view's lists.
    std::vector<std::uint8_t> need;
    std::vector<std::int32_t> listX;
    std::vector<std::uint32_t> before;
    std::uint64_t tests = 0, hitCount = 0, dropped = 0;
    int thread = 0;  // also the interval store it fills
  };
  // The pixels of a tile that one pass resolves, which the scratch arrays hold row by row:
  //  - dense: all of them (shift 0), or those of even x and y (shift 1, the coarse grid, the
  //    same pixels for any tiling);
  //  - listed: only those in a list (by row, then x), whatever their places.
  struct TileView {
    Tile tile;
    int x0 = 0, y0 = 0;       // dense: the tile's first pixel on the grid
    int width = 0, rows = 0;  // dense: grid pixels per row, and rows
    int shift = 0;
    // Listed: pixel k is (listX[k], its row); before[(y - tile.y0) * (tile width + 1) + x - tile.x0]
    // counts the listed pixels before (x, y), rows first.
    const std::int32_t* listX = nullptr;
    const std::uint32_t* before = nullptr;
    std::size_t listed = 0;

    bool isListed() const { return listX != nullptr; }
    int step() const { return 1 << shift; }
    std::size_t count() const { return isListed() ? listed : static_cast<std::size_t>(width) * static_cast<std::size_t>(rows); }
    std::size_t pixel(int x, int y) const {
      return static_cast<std::size_t>((y - y0) >> shift) * width + static_cast<std::size_t>((x - x0) >> shift);
    }
    // Listed: the pixels of row y from x on (x within the tile or its end).
    std::size_t listedBefore(int x, int y) const {
      return before[static_cast<std::size_t>(y - tile.y0) * static_cast<std::size_t>(tile.x1 - tile.x0 + 1) + static_cast<std::size_t>(x - tile.x0)];
    }
    // The first pixel on the grid at or after x (x >= x0), and likewise for a row.
    int alignX(int x) const { return x + ((x - x0) & (step() - 1)); }
    int alignY(int y) const { return y + ((y - y0) & (step() - 1)); }
    // f(x, y, k) for every pixel of the view, rows first.
    template <class F>
    void forEachPixel(F&& f) const {
      if (isListed()) {
        for (int y = tile.y0; y < tile.y1; ++y)
          for (std::size_t k = listedBefore(tile.x0, y), e = listedBefore(tile.x1, y); k < e; ++k) f(listX[k], y, k);
        return;
      }
      for (int y = y0; y < tile.y1; y += step())
        for (int x = x0; x < tile.x1; x += step()) f(x, y, pixel(x, y));
    }
    static TileView all(const Tile& t) { return {t, t.x0, t.y0, t.x1 - t.x0, t.y1 - t.y0, 0}; }
    static TileView coarse(const Tile& t);
  };

  void updateSolids(const VesselTree& tree, std::span<const std::uint8_t> visible, const TubeSettings& tubes);
  void projectPrimitives(const RayGenerator& rays, TilePool& pool);
  std::uint64_t binPrimitives(int tilesX, int tilesY, int tileSize);
  void resolveTile(const TileView& t, std::uint32_t binBegin, std::uint32_t binEnd, const RayGenerator& rays, bool intervals,
                   Scratch& s, Footprint& out);
  static void clearTile(const Tile& tile, bool intervals, Footprint& out);
  // A tile's bin: its index among the frame's tiles of `tileSize`, `tilesX` to a row.
  static std::size_t binOf(const Tile& tile, int tileSize, int tilesX) {
    return static_cast<std::size_t>(tile.y0 / tileSize) * static_cast<std::size_t>(tilesX) + static_cast<std::size_t>(tile.x0 / tileSize);
  }
  // Whether no primitive reaches the tile of `bin`; if so it is cleared (unless it is still
  // clean from the last frame) and marked uncovered.
  bool clearIfEmpty(std::size_t bin, const Tile& tile, bool intervals, Footprint& out) const;
  static void setUpRays(const TileView& t, const RayGenerator& rays, Scratch& s);
  static void resetPixels(std::size_t count, Scratch& s);
  void testPrimitive(const TileView& t, std::uint32_t primIndex, bool wide, Scratch& s, std::uint64_t& tests, std::uint64_t& met);
  void testListed(const TileView& t, std::uint32_t primIndex, bool wide, Scratch& s, std::uint64_t& tests, std::uint64_t& met);
  void testFour(const ScreenPrimitive& p, std::uint32_t primIndex, std::size_t k0, unsigned lanes, const int (&xs)[4], int y, Scratch& s,
                std::uint64_t& met);
  void addHit(const ScreenPrimitive& p, std::uint32_t primIndex, std::size_t k, PixelHit h, bool solid, Scratch& s);
  void nameOpenPoint(Scratch& s, std::size_t pixel) const;
  static void closePiece(Scratch& s, std::size_t pixel);
  void nameEntryPoint(Scratch& s, std::size_t piece, std::size_t pixel) const;
  static void writeTile(const TileView& t, bool intervals, bool clearFirst, Scratch& s, Footprint& out);
  // Coarse to fine (coarse_to_fine.cpp): the grid's pixels of every tile, then the rest.
  void projectCoarseToFine(const RayGenerator& rays, int tilesX, TilePool& pool, Footprint& out);
  void refineTile(const Tile& tile, std::uint32_t binBegin, std::uint32_t binEnd, const RayGenerator& rays, bool intervals,
                  Scratch& s, Footprint& out);
  void markThickBlocks(int width, int height);
  bool thickBlock(int x, int y) const { return thickBlocks_[static_cast<std::size_t>(y / kCoarseBlockPx * blocksX_ + x / kCoarseBlockPx)] != 0; }
  template <class Keep>
  static TileView listPixels(const Tile& tile, Scratch& s, Keep keep);
  void testTilePrimitives(const TileView& t, std::uint32_t binBegin, std::uint32_t binEnd, Scratch& s);

  TubeSolids solids_;
  // What solids_ was built from.
  std::uint64_t solidsRevision_ = ~std::uint64_t{0};
  TubeSettings solidsTubes_{-1.0, -1.0, -1.0};
  std::vector<std::uint8_t> solidsVisible_;
  std::vector<ScreenPrimitive> prims_;
  std::vector<std::uint32_t> binStart_, binItems_, binFill_;
  // Coarse to fine: per tile, whether the first pass resolved it whole; per block of the frame,
  // whether a thick primitive reaches it.
  std::vector<std::uint8_t> resolvedWhole_, thickBlocks_;
  int blocksX_ = 0;
  std::vector<Scratch> scratch_;
};

}  // namespace tc
