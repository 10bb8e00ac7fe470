#pragma once
// The projection's determinism: the same footprint, to the bit, for any thread count and tile size.
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "renderer/projection/footprint.h"

namespace tc::test {

inline void expectSameFootprints(const Footprint& a, const Footprint& b, const std::string& what) {
  EXPECT_EQ(a.vessel, b.vessel) << what;
  EXPECT_EQ(a.point, b.point) << what;
  EXPECT_EQ(std::memcmp(a.tIn.data(), b.tIn.data(), a.tIn.size() * sizeof(float)), 0) << what;
  EXPECT_EQ(std::memcmp(a.tOut.data(), b.tOut.data(), a.tOut.size() * sizeof(float)), 0) << what;
  if (!a.hasIntervals() || !b.hasIntervals()) return;
  for (std::size_t i = 0; i < a.vessel.size(); ++i) {
    const auto x = a.intervals(i), y = b.intervals(i);
    ASSERT_EQ(x.size(), y.size()) << what << ", pixel " << i;
    for (std::size_t j = 0; j < x.size(); ++j) {
      EXPECT_EQ(x[j].vessel, y[j].vessel) << what << ", pixel " << i;
      EXPECT_EQ(x[j].point, y[j].point) << what << ", pixel " << i;
      EXPECT_EQ(std::memcmp(&x[j].tIn, &y[j].tIn, sizeof(float)), 0) << what << ", pixel " << i;
      EXPECT_EQ(std::memcmp(&x[j].tOut, &y[j].tOut, sizeof(float)), 0) << what << ", pixel " << i;
    }
  }
}

// Projects on 1 to 3 threads with tiles of 7 to 64 pixels; every footprint equals the first,
// which covers at least minCovered pixels.
inline void expectSameForAnyTiling(const VesselTree& tree, const Camera& camera, const TubeSettings& tubes, bool intervals,
                                   std::uint64_t minCovered) {
  Footprint first;
  bool haveFirst = false;
  for (int threads : {1, 2, 3}) {
    TilePool pool(threads);
    for (int tile : {7, 16, 32, 64}) {
      TubeProjector projector;
      pool.setTileSize(tile);
      Footprint f;
      projector.project(tree, {}, camera, tubes, intervals, pool, f);
      if (!haveFirst) {
        first = f;
        haveFirst = true;
        EXPECT_GT(first.coveredCount(), minCovered);
        continue;
      }
      expectSameFootprints(f, first, std::to_string(threads) + " threads, tile " + std::to_string(tile));
    }
  }
}

}  // namespace tc::test
