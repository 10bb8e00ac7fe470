// The tile pool: every pixel of any image is in exactly one tile, each task runs once, and the
// pool's tile size cuts the image.
#include <atomic>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/tile_pool.h"

namespace tc {
namespace {

TEST(TilePool, EveryPixelInExactlyOneTile) {
  for (int threads : {1, 2, 3}) {
    TilePool pool(threads);
    for (int tile : {1, 7, 32, 100}) {
      pool.setTileSize(tile);
      for (auto [w, h] : {std::pair{1, 1}, {97, 83}, {64, 64}, {5, 200}}) {
        std::vector<std::atomic<int>> seen(static_cast<std::size_t>(w) * h);
        pool.forEachTile(w, h, [&](const Tile& t, int thread) {
          ASSERT_GE(thread, 0);
          ASSERT_LT(thread, pool.threads());
          ASSERT_LE(t.x1 - t.x0, tile);
          ASSERT_LE(t.y1 - t.y0, tile);
          for (int y = t.y0; y < t.y1; ++y)
            for (int x = t.x0; x < t.x1; ++x) ++seen[static_cast<std::size_t>(y) * w + x];
        });
        for (std::size_t i = 0; i < seen.size(); ++i)
          ASSERT_EQ(seen[i].load(), 1) << threads << " threads, tile " << tile << ", " << w << "x" << h << ", pixel " << i;
      }
    }
  }
}

TEST(TilePool, RunsEachTaskOnceAndTheCallerTakesPart) {
  TilePool pool(3);
  EXPECT_EQ(pool.threads(), 3);
  std::vector<std::atomic<int>> ran(1000);
  pool.run(1000, [&](int i, int) { ++ran[static_cast<std::size_t>(i)]; });
  for (const auto& r : ran) EXPECT_EQ(r.load(), 1);
  int calls = 0;
  TilePool one(1);
  one.run(5, [&](int, int thread) {
    EXPECT_EQ(thread, 0) << "one thread: the caller's";
    ++calls;
  });
  EXPECT_EQ(calls, 5);
}

TEST(TilePool, TileSizeIsClampedToOnePixel) {
  TilePool pool(1, 0);
  EXPECT_EQ(pool.tileSize(), 1);
  pool.setTileSize(-5);
  EXPECT_EQ(pool.tileSize(), 1);
  EXPECT_EQ(TilePool(1).tileSize(), TilePool::kDefaultTileSize);
}

}  // namespace
}  // namespace tc
