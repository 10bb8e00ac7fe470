#pragma once
// Runs a function over the tiles of an image on a fixed number of threads. Each tile is
// written by one thread only, so the image is the same for any thread count and tile size.
#include <functional>

namespace tc {

struct Tile {
  int x0, y0, x1, y1;  // half-open pixel rectangle
};

void forEachTile(int width, int height, int tileSize, int threads, const std::function<void(const Tile&, int thread)>& work);

int defaultThreadCount();

}  // namespace tc
