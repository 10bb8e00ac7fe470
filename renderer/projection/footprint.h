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
#include <cstdint>
#include <span>
#include <vector>

#include "renderer/camera.h"
#include "model/vessel_tree.h"
#include "renderer/projection/screen_primitive.h"
#include "renderer/tile_pool.h"

namespace tc {

struct Footprint {
  int width = 0, height = 0;
  std::vector<float> tIn, tOut;      // mm along the ray from the eye; NaN where not covered
  std::vector<std::int32_t> vessel;  // vessel index, -1 where not covered
  std::vector<std::int32_t> point;   // point index within that vessel, -1 where not covered
  // With FootprintOptions::layers: every interval where the ray is inside any visible solid (all
  // vessels' hits merged where they overlap), nearest first, at most kMaxLayers per pixel
  // (further ones are dropped and counted). Compositing modes cast through all of them.
  static constexpr int kMaxLayers = 8;
  std::vector<std::uint8_t> layerCount;
  std::vector<float> layerIn, layerOut;  // kMaxLayers per pixel
  bool hasLayers() const { return !layerCount.empty(); }
  void setLayers(bool on);

  void resize(int w, int h);
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); }
  std::uint64_t coveredCount() const;
};

// How the vessels' solids are made from the tree: the projection's part of the view settings.
struct TubeSettings {
  double margin = 1.0;         // radius multiplier (the paper's fuzzy margins: 1.0, 2.0, 2.5)
  double extraMarginMm = 0.0;  // added to every radius after the multiplier
  // Projection only: drop centreline points whose sphere lies within this fraction of its
  // radius of the simplified tube (tube_simplify.h); 0 projects the exact definition.
  double simplifyTolerance = 0.0;
};

struct ProjectStats {
  std::uint64_t primitives = 0;    // round cones in front of the eye and in view
  std::uint64_t pixelTests = 0;    // pixel x primitive tests
  std::uint64_t pixelHits = 0;     // tests that met the primitive
  std::uint64_t covered = 0;       // pixels with a footprint
  std::uint64_t layersDropped = 0; // intervals beyond Footprint::kMaxLayers (layers only)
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
// The union of a pixel's hits (any vessel) as disjoint intervals, nearest first, into
// in/out[0, kMaxLayers); returns how many, and adds the ones that did not fit to `dropped`.
// Reorders `hits`.
int resolveLayers(std::span<VesselHit> hits, float* in, float* out, std::uint64_t& dropped);

// Holds its buffers between frames, so that a frame allocates nothing once sizes settle.
// A frame: the solids (kept while the tree, visibility and margins stay), their screen
// primitives, the primitives binned to the pool's tiles, then each tile resolved on its own.
class TubeProjector {
 public:
  // `visible` is one flag per vessel index (empty: all visible). `layers` also fills the
  // footprint's layer lists (the compositing modes need them).
  ProjectStats project(const VesselTree& tree, std::span<const std::uint8_t> visible, const Camera& camera,
                       const TubeSettings& tubes, bool layers, TilePool& pool, Footprint& out);

 private:
  // One thread's buffers for the tile in work.
  struct alignas(64) Scratch {
    std::vector<Ray> rays;
    std::vector<double> tNear;
    std::vector<double> dx, dy, dz;  // the rays' directions by component, padded (round_cone_x4.h)
    std::vector<std::uint32_t> pixelOf;    // per piece, its pixel within the tile
    std::vector<std::uint32_t> entryPrim;  // per piece, the primitive that names its point (none: named)
    std::vector<VesselHit> hits, grouped;
    std::vector<std::uint32_t> order, start;
    std::vector<std::int32_t> last;  // per tile pixel: its latest piece in hits, -1 none
    std::uint64_t tests = 0, hitCount = 0, dropped = 0;
  };
  struct TileView {
    Tile tile;
    int width;  // pixels of the tile's row
    std::size_t pixel(int x, int y) const { return static_cast<std::size_t>(y - tile.y0) * width + (x - tile.x0); }
  };

  void updateSolids(const VesselTree& tree, std::span<const std::uint8_t> visible, const TubeSettings& tubes);
  void projectPrimitives(const RayGenerator& rays, TilePool& pool);
  std::uint64_t binPrimitives(int tilesX, int tilesY, int tileSize);
  void resolveTile(const TileView& t, std::uint32_t binBegin, std::uint32_t binEnd, const RayGenerator& rays, bool layers,
                   Scratch& s, Footprint& out);
  static void clearTile(const Tile& tile, bool layers, Footprint& out);
  static void setUpRays(const TileView& t, const RayGenerator& rays, Scratch& s);
  void testPrimitive(const TileView& t, std::uint32_t primIndex, bool wide, Scratch& s, std::uint64_t& tests, std::uint64_t& met);
  void addHit(const ScreenPrimitive& p, std::uint32_t primIndex, std::size_t k, PixelHit h, bool solid, Scratch& s);
  void nameEntryPoint(Scratch& s, std::size_t piece, std::size_t pixel) const;
  static void writeTile(const TileView& t, bool layers, Scratch& s, Footprint& out);

  TubeSolids solids_;
  // What solids_ was built from.
  std::uint64_t solidsRevision_ = ~std::uint64_t{0};
  TubeSettings solidsTubes_{-1.0, -1.0, -1.0};
  std::vector<std::uint8_t> solidsVisible_;
  std::vector<ScreenPrimitive> prims_;
  std::vector<std::uint32_t> binStart_, binItems_, binFill_;
  std::vector<Scratch> scratch_;
};

}  // namespace tc
