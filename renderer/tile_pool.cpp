#include "tile_pool.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace tc {

int defaultThreadCount() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

void forEachTile(int width, int height, int tileSize, int threads, const std::function<void(const Tile&, int)>& work) {
  tileSize = std::max(1, tileSize);
  const int tilesX = (width + tileSize - 1) / tileSize, tilesY = (height + tileSize - 1) / tileSize;
  const int total = tilesX * tilesY;
  std::atomic<int> next{0};
  const auto run = [&](int thread) {
    for (int t = next++; t < total; t = next++) {
      const int tx = t % tilesX, ty = t / tilesX;
      work({tx * tileSize, ty * tileSize, std::min(width, (tx + 1) * tileSize), std::min(height, (ty + 1) * tileSize)}, thread);
    }
  };
  threads = std::clamp(threads, 1, std::max(1, total));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(run, i);
  run(0);
  for (auto& t : pool) t.join();
}

}  // namespace tc
